// jacobian_report [SCENE] [CYCLES]: the Jacobian program's machine time per
// cycle under each profile, by order class and by program section, beside
// the 40-bit model check and LA-1557's 2 minutes; and the largest value of
// each quantity of the scaling plan while the mesh holds (docs/programs.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "sim/geometry.hpp"
#include "sim/jacobian.hpp"
#include "sim/programs/jacobian_program.hpp"

using namespace maniac;
using namespace maniac::sim;

namespace {

// The scaling plan's quantities, at their largest over the cycles before the
// mesh tangles, from the double method (the 40-bit run follows it to 1e-6)
// and the tape (P0 J0, h/m, m/2).
void print_largest(const Scene& scene, int cycles) {
  JacobianRun run(scene);
  const Geometry g = make_geometry(scene);
  double xy = 0, diff = 0, j2 = 0, half_p = 0, force = 0, speed = 0;
  int cycle = 0;
  auto look = [&] {
    const State s = run.state();
    for (const Cell& c : run.cells()) {
      double x[4], y[4];
      for (int k = 0; k < 4; ++k) {
        x[k] = site_x(g, s, c.corner[k]), y[k] = site_y(g, s, c.corner[k]);
        xy = std::max({xy, std::fabs(x[k]), std::fabs(y[k])});
      }
      diff = std::max({diff, std::fabs(x[2] - x[0]), std::fabs(y[3] - y[1]), std::fabs(x[3] - x[1]), std::fabs(y[2] - y[0])});
      const double a2 = 2 * run.area(c);
      j2 = std::max(j2, a2);
      half_p = std::max(half_p, scene.pressure * c.initial_area / a2);
    }
    for (std::size_t i = 0; i < s.size(); ++i)
      force = std::max({force, std::fabs(s.fx[i]), std::fabs(s.fy[i])}), speed = std::max({speed, std::fabs(s.vx[i]), std::fabs(s.vy[i])});
  };
  look();
  for (; cycle < cycles && run.tangled_cycle() < 0; ++cycle) {
    run.step();
    if (run.tangled_cycle() < 0) look();
  }
  double p0j0 = 0, kick = 0, half_m = 0;
  for (const Cell& c : run.cells()) p0j0 = std::max(p0j0, scene.pressure * c.initial_area);
  const double h = 0.5 * scene.dt;
  for (double m : run.point_mass()) kick = std::max(kick, h / m), half_m = std::max(half_m, 0.5 * m);
  fmt::print("largest while the mesh holds (double method, cycles 0-{}): |x|, |y| with images {:.3g}; corner differences {:.3g}; "
             "2J {:.3g}; P/2 {:.3g}; |F| {:.3g}; |v| {:.3g}; P0 J0 {:.3g}; h/m {:.3g}; m/2 {:.3g}\n",
             run.tangled_cycle() < 0 ? cycle : run.tangled_cycle() - 1, xy, diff, j2, half_p, force, speed, p0j0, kick, half_m);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string scene_name = argc > 1 ? argv[1] : "jacobian";
  const int cycles = argc > 2 ? std::atoi(argv[2]) : 100;
  const Scene scene = load_scene(resolve_scene_path(scene_name));
  for (const char* profile : {"ias", "maniac"}) {
    const JacobianRunResult r = run_jacobian(scene, profile, cycles);
    const auto& c = r.comparison;
    std::size_t differing = 0;
    Nanoseconds full = 0;
    std::size_t full_n = 0;
    double egap = 0, e_top = 0;
    int e_cycle = 0;
    for (const auto& cc : c.cycles) {
      for (double e : {cc.e1_emulated, cc.e2_emulated})
        if (std::fabs(e) > e_top) e_top = std::fabs(e), e_cycle = cc.cycle;
      differing += cc.differing_words;
      if (cc.cycle < cycles) full += cc.machine_time, ++full_n;
      egap = std::max({egap, std::abs(cc.e1_emulated - cc.e1_double), std::abs(cc.e2_emulated - cc.e2_double)});
    }
    fmt::print("profile {}: {} cycles compared, {} differing words, max |E - E_double| {:.3g}, read-around failures {}\n", profile,
               c.cycles.size(), differing, egap, c.read_around_failures);
    if (!r.model_stop.empty()) fmt::print("  stop: {}\n", r.model_stop);
    fmt::print("  set-up (tape, drum, sweep 0): {:.1f} s; mean full cycle: {:.3f} s ({} cycles); cycle 1: {:.3f} s, {} orders\n",
               r.setup_time / 1e9, full_n ? full / 1e9 / static_cast<double>(full_n) : 0.0, full_n,
               c.cycles.empty() ? 0.0 : c.cycles[0].machine_time / 1e9, c.cycles.empty() ? 0 : c.cycles[0].orders);
    fmt::print("  cycle 1 by class:");
    for (int i = 0; i < kTimeClassCount; ++i)
      if (r.cycle_breakdown.class_orders[static_cast<std::size_t>(i)])
        fmt::print(" {} {:.3f} s ({});", time_class_name(static_cast<TimeClass>(i)),
                   r.cycle_breakdown.class_time[static_cast<std::size_t>(i)] / 1e9, r.cycle_breakdown.class_orders[static_cast<std::size_t>(i)]);
    fmt::print(" fetch {:.3f} s ({})\n", r.cycle_breakdown.fetch_time / 1e9, r.cycle_breakdown.fetches);
    fmt::print("  cycle 1 by section:");
    for (const auto& s : r.cycle_sections)
      if (s.orders) fmt::print(" {} {:.3f} s ({});", s.name, s.time / 1e9, s.orders);
    fmt::print("\n  largest E1 or E2 (program): {:.4g} at cycle {}\n", e_top, e_cycle);
    fmt::print("  LA-1557: about {} minutes a cycle\n", c.reported_minutes_per_cycle);
  }
  const JacobianLayout L = jacobian_layout(scene, cycles);
  fmt::print("tape: {} points, {} cells in {} groups; drum words {}-{} the cell stream, {} in all ({} blocks of {})\n", L.points,
             L.cells, L.groups, L.cell0, L.cell0 + L.stream_words - 1, L.drum.size(), L.drum.size() / jac40::kBlock, jac40::kBlock);
  print_largest(scene, cycles);
}
