#include "sim/compare.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "emulator/cli.hpp"
#include "emulator/files/input_error.hpp"
#include "sim/fixed40.hpp"
#include "sim/plan.hpp"

namespace maniac::sim {

namespace {

PrecisionGap gap(const NeighbourPlan& d, const Fixed40Model& f) {
  PrecisionGap g;
  g.cycle = f.cycle();
  const State& a = d.run().state;
  const State b = f.state();
  for (std::size_t i = 0; i < a.size(); ++i) {
    g.max_position = std::max({g.max_position, std::fabs(a.x[i] - b.x[i]), std::fabs(a.y[i] - b.y[i])});
    g.max_velocity = std::max({g.max_velocity, std::fabs(a.vx[i] - b.vx[i]), std::fabs(a.vy[i] - b.vy[i])});
  }
  const SiteLists &ca = d.run().chosen, &cb = f.chosen();
  for (int i = 0; i < static_cast<int>(a.size()); ++i)
    if (!std::equal(ca.of(i), ca.of(i) + ca.width, cb.of(i))) ++g.neighbour_differences;
  return g;
}

}  // namespace

std::vector<PrecisionGap> compare_precisions(const Scene& scene, int cycles, const std::function<void(const PrecisionGap&)>& each) {
  Scene as_double = scene, as_fixed = scene;
  as_double.precision = Precision::Double;
  as_fixed.precision = Precision::Fixed40;
  as_double.record.clear();
  as_fixed.record.clear();
  check_precision(as_fixed, {scene.file, 0, 0});
  NeighbourPlan d(as_double);
  Fixed40Model f(as_fixed);
  std::vector<PrecisionGap> out{gap(d, f)};
  if (each) each(out.back());
  for (int c = 0; c < cycles; ++c) {
    d.step();
    f.step();  // an Overflow40 ends the comparison with its report
    out.push_back(gap(d, f));
    if (each) each(out.back());
  }
  return out;
}

void register_compare_command(CLI::App& app) {
  struct Options {
    std::string scene;
    int cycles = -1;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("precision", "Run a scene in double precision and in the 40-bit model; print how far apart they are");
  cmd->add_option("--scene", o->scene, "Scene file, or the name of one in sim/scenes")->required();
  cmd->add_option("--cycles", o->cycles, "Cycles (default: the scene's)")->check(CLI::Range(0, 1000000));
  cmd->callback([o] {
    try {
      const Scene scene = load_scene(resolve_scene_path(o->scene));
      fmt::print("# 40-bit resolution: position 2^-33 = {:.3g}, velocity 2^-34 = {:.3g}\n", std::ldexp(1.0, -33), std::ldexp(1.0, -34));
      fmt::print("{:>6} {:>14} {:>14} {:>10}\n", "cycle", "max|dx|", "max|dv|", "nbr-diff");
      compare_precisions(scene, o->cycles < 0 ? scene.cycles : o->cycles, [](const PrecisionGap& g) {
        fmt::print("{:>6} {:>14.6g} {:>14.6g} {:>10}\n", g.cycle, g.max_position, g.max_velocity, g.neighbour_differences);
      });
    } catch (const InputError& e) {
      fmt::print(stderr, "{}\n", e.what());
      exit_with(2);
    } catch (const Overflow40& e) {
      fmt::print(stderr, "{}\n", e.what());
      exit_with(3);
    }
  });
}

}  // namespace maniac::sim
