#include "sim/stability/tangling.hpp"

#include <cmath>

#include "sim/jacobian.hpp"
#include "sim/stability/stress.hpp"

namespace maniac::sim::stability {

std::vector<TangleRow> tangling(const Scene& jacobian, const std::vector<double>& spacings, const std::vector<double>& dts,
                                double time, int threads) {
  std::vector<TangleRow> rows(spacings.size() * dts.size());
  run_jobs(threads, static_cast<int>(rows.size()), [&](int k) {
    TangleRow& row = rows[static_cast<std::size_t>(k)];
    Scene s = jacobian;
    s.spacing = spacings[static_cast<std::size_t>(k) / dts.size()];
    s.dt = dts[static_cast<std::size_t>(k) % dts.size()];
    s.mass = s.spacing * s.spacing;
    s.expected_points = 0;
    s.record.clear();
    row.spacing = s.spacing;
    row.dt = s.dt;
    JacobianRun run(s);
    row.points = static_cast<int>(run.state().size());
    const int cycles = static_cast<int>(std::lround(time / s.dt));
    for (int c = 1; c <= cycles && run.tangled_cycle() < 0; ++c) {
      run.step();
      row.cycles_run = c;
    }
    row.cycle = run.tangled_cycle();
    if (row.cycle >= 0) row.time = row.cycle * s.dt;
  });
  return rows;
}

}  // namespace maniac::sim::stability
