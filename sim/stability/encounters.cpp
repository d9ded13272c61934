#include "sim/stability/encounters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/fixed40.hpp"
#include "sim/plan.hpp"
#include "sim/stability/emulated.hpp"

namespace maniac::sim::stability {

namespace {

double nearest_chosen(const NeighbourRun& r) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(r.state.size()); ++i)
    for (int k = 0; k < r.chosen.width; ++k) {
      const std::int32_t site = r.chosen.of(i)[k];
      if (site < 0) continue;
      const double dx = site_x(r.geometry, r.state, site) - r.state.x[static_cast<std::size_t>(i)];
      const double dy = site_y(r.geometry, r.state, site) - r.state.y[static_cast<std::size_t>(i)];
      best = std::min(best, std::hypot(dx, dy));
    }
  return best;
}

}  // namespace

Encounter close_encounter(const Scene& scene_in, int cycles, bool emulate) {
  Scene scene = scene_in;
  scene.record.clear();
  Encounter e;
  e.scene = scene.name;
  e.cycles = cycles;

  {
    Scene s = scene;
    s.precision = Precision::Double;
    NeighbourPlan plan(s);
    const double limit = s.a / 64;
    e.double_rmin = nearest_chosen(plan.run());
    if (e.double_rmin < limit) e.double_predicted = 0;
    for (int c = 1; c <= cycles; ++c) {
      plan.step();
      const State& st = plan.run().state;
      bool finite = true;
      for (std::size_t i = 0; i < st.size(); ++i) finite = finite && std::isfinite(st.x[i]) && std::isfinite(st.y[i]);
      if (!finite) {
        e.double_stop = "the motion became infinite at cycle " + std::to_string(c);
        break;
      }
      const double r = nearest_chosen(plan.run());
      e.double_rmin = std::min(e.double_rmin, r);
      if (r < limit && e.double_predicted < 0) e.double_predicted = c;
    }
  }

  {
    Scene s = scene;
    s.precision = Precision::Fixed40;
    try {
      Fixed40Model model(s);
      for (int c = 1; c <= cycles; ++c) model.step();
    } catch (const Overflow40& o) {
      e.model_overflowed = true;
      e.model_cycle = o.cycle;
      e.model_point = o.point;
      e.model_message = o.what();
    }
  }

  if (emulate) {
    e.emulated = true;
    EmulatedOptions o;
    o.cycles = cycles;
    const EmulatedRun run = run_neighbour_program(scene, o);
    e.machine_stop = run.stop_text;
    e.machine_stopped_on_arithmetic = run.stop.reason == StopReason::Overflow || run.stop.reason == StopReason::DivideCheck;
    if (!run.halted()) {
      e.machine_cycle = run.stop_cycle;
      e.machine_point = run.stop_point;
    }
    o.stop_on_overflow = false;
    o.max_orders = 2 * run.orders + 1000000;  // a wrapped run may never end
    const EmulatedRun unchecked = run_neighbour_program(scene, o);
    e.unchecked_stop = unchecked.stop_text;
    e.unchecked_overflows = unchecked.overflows;
    e.unchecked_cycles = static_cast<int>(unchecked.e1.size());
  }
  return e;
}

}  // namespace maniac::sim::stability
