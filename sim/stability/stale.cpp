#include "sim/stability/stale.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "sim/plan.hpp"
#include "sim/simulation.hpp"
#include "sim/stability/stress.hpp"

namespace maniac::sim::stability {

namespace {
constexpr double kReportTime = 6.25;  // LA-1557's 100 cycles at our dt = 1/16
}

std::vector<StaleRow> stale_candidates(const Scene& scene, const std::vector<double>& dts, double time, int threads) {
  std::vector<StaleRow> rows(2 * dts.size());
  run_jobs(threads, static_cast<int>(rows.size()), [&](int k) {
    StaleRow& row = rows[static_cast<std::size_t>(k)];
    Scene s = scene;
    s.precision = Precision::Double;
    s.dt = dts[static_cast<std::size_t>(k / 2)];
    s.refresh = k % 2 == 0 ? Refresh::Never : Refresh::Moved;
    s.record = {Diagnostic::MinDistance, Diagnostic::CandidateMisses};
    row.dt = s.dt;
    row.refresh = k % 2 == 0 ? "never" : "moved";
    row.cycles = static_cast<int>(std::lround(time / s.dt));
    const int report_cycle = static_cast<int>(std::lround(kReportTime / s.dt));
    row.rmin = std::numeric_limits<double>::infinity();
    const RunSummary r = run_scene(s, row.cycles, [&](const Record& rec) {
      if (rec.candidate_misses > 0 && row.first_miss < 0) row.first_miss = rec.cycle;
      if (rec.min_distance < 0.1 * s.spacing && row.first_close < 0) row.first_close = rec.cycle;
      row.rmin = std::min(row.rmin, rec.min_distance);
      row.misses_end = rec.candidate_misses;
      if (rec.cycle == report_cycle) row.ratio_report = rec.ratio();
    });
    row.stopped = r.stopped;
  });
  return rows;
}

RefreshCost refresh_cost(const Scene& scene, int cycles) {
  RefreshCost out;
  out.cycles = cycles;
  const auto time = [&](Refresh refresh, int* refreshes) {
    Scene s = scene;
    s.precision = Precision::Double;
    s.refresh = refresh;
    s.record.clear();
    NeighbourPlan plan(s);
    const auto t0 = std::chrono::steady_clock::now();
    for (int c = 0; c < cycles; ++c) plan.step();
    const auto t1 = std::chrono::steady_clock::now();
    if (refreshes) *refreshes = plan.run().refreshes - 1;  // the first choice is not a re-choice
    return std::chrono::duration<double, std::micro>(t1 - t0).count() / cycles;
  };
  out.never_us = time(Refresh::Never, nullptr);
  out.moved_us = time(Refresh::Moved, &out.refreshes);
  return out;
}

}  // namespace maniac::sim::stability
