#include "sim/stability/faults.hpp"

#include <algorithm>
#include <cmath>

#include "sim/stability/emulated.hpp"
#include "sim/stability/stress.hpp"

namespace maniac::sim::stability {

namespace {
double ratio(Word e1, Word e2) { return e2 != 0 ? to_fraction(e1) / to_fraction(e2) : NAN; }
}  // namespace

FaultStudy fault_study(const Scene& scene, int cycles, const std::vector<double>& rates, const std::vector<std::uint64_t>& seeds,
                       int threads) {
  FaultStudy out;
  out.cycles = cycles;
  EmulatedOptions clean;
  clean.cycles = cycles;
  const EmulatedRun ref = run_neighbour_program(scene, clean);
  out.reference_orders = ref.orders;
  out.reference_ratio = ratio(ref.e1.back(), ref.e2.back());
  out.rows.resize(rates.size() * seeds.size());
  run_jobs(threads, static_cast<int>(out.rows.size()), [&](int k) {
    FaultRow& row = out.rows[static_cast<std::size_t>(k)];
    EmulatedOptions o = clean;
    o.policy = ReadAroundPolicy::Inject;
    o.error_rate = rates[static_cast<std::size_t>(k) / seeds.size()];
    o.seed = seeds[static_cast<std::size_t>(k) % seeds.size()];
    o.max_orders = ref.orders + ref.orders / 2;  // a run the errors sent into a loop
    const EmulatedRun run = run_neighbour_program(scene, o);
    row.rate = o.error_rate;
    row.seed = o.seed;
    row.injected = run.injected;
    row.halted = run.halted();
    row.stop = run.halted() ? "halt" : run.stop_text;
    row.cycles_printed = static_cast<int>(std::min(run.e1.size(), run.e2.size()));
    for (int c = 0; c < row.cycles_printed && c < static_cast<int>(ref.e1.size()); ++c)
      if (run.e1[static_cast<std::size_t>(c)] != ref.e1[static_cast<std::size_t>(c)] ||
          run.e2[static_cast<std::size_t>(c)] != ref.e2[static_cast<std::size_t>(c)]) {
        row.first_wrong = c;
        break;
      }
    if (row.cycles_printed == static_cast<int>(ref.e1.size()))
      row.ratio_error = std::fabs(ratio(run.e1.back(), run.e2.back()) - out.reference_ratio) / std::fabs(out.reference_ratio);
  });
  return out;
}

}  // namespace maniac::sim::stability
