#include "sim/stability/stale.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "sim/plan.hpp"
#include "sim/simulation.hpp"
#include "sim/stability/stress.hpp"

namespace maniac::sim::stability {

namespace {
constexpr double kReportTime = 6.25;  // LA-1557's 100 cycles at our dt = 1/16
}

LatticeTriangles::LatticeTriangles(const State& initial, double spacing) {
  const auto n = static_cast<int>(initial.x.size());
  if (n == 0) return;
  const double x0 = *std::min_element(initial.x.begin(), initial.x.end());
  const double y0 = *std::min_element(initial.y.begin(), initial.y.end());
  std::map<std::pair<long, long>, int> at;  // lattice place -> point
  for (int i = 0; i < n; ++i)
    at[{std::lround((initial.x[i] - x0) / spacing), std::lround((initial.y[i] - y0) / spacing)}] = i;
  const auto point = [&](long c, long r) {
    const auto it = at.find({c, r});
    return it == at.end() ? -1 : it->second;
  };
  for (const auto& [place, p00] : at) {
    const auto [c, r] = place;
    const int p10 = point(c + 1, r), p01 = point(c, r + 1), p11 = point(c + 1, r + 1);
    // The square's four corner triangles, each counter-clockwise, where its three points exist.
    for (const std::array<int, 3> t : {std::array{p00, p10, p01}, std::array{p10, p11, p00}, std::array{p11, p01, p10},
                                       std::array{p01, p00, p11}})
      if (t[0] >= 0 && t[1] >= 0 && t[2] >= 0) corners_.push_back(t);
  }
}

int LatticeTriangles::inverted(const State& s) const {
  int count = 0;
  for (const auto& [a, b, c] : corners_) {
    const double area2 = (s.x[b] - s.x[a]) * (s.y[c] - s.y[a]) - (s.y[b] - s.y[a]) * (s.x[c] - s.x[a]);
    if (!(area2 > 0)) ++count;
  }
  return count;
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
    const auto sim = make_simulation(s);
    const LatticeTriangles triangles(sim->state(), s.spacing);
    row.triangles = static_cast<int>(triangles.size());
    RunSummary r;
    r.records.push_back(sim->record());
    continue_run(*sim, r, row.cycles, [&](const Record& rec) {
      if (rec.candidate_misses > 0 && row.first_miss < 0) row.first_miss = rec.cycle;
      if (rec.min_distance < 0.1 * s.spacing && row.first_close < 0) row.first_close = rec.cycle;
      row.rmin = std::min(row.rmin, rec.min_distance);
      row.misses_end = rec.candidate_misses;
      row.inverted_end = triangles.inverted(sim->state());
      if (row.inverted_end > 0 && row.first_inverted < 0) row.first_inverted = rec.cycle;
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
