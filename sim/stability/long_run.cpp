#include "sim/stability/long_run.hpp"

#include <cmath>
#include <memory>

#include "sim/fixed40.hpp"
#include "sim/forces.hpp"
#include "sim/plan.hpp"
#include "sim/stability/emulated.hpp"

namespace maniac::sim::stability {

namespace {

// One cycle at a time, with the lists in force and a double view of the state.
class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual void step() = 0;  // throws Overflow40 (the 40-bit model)
  virtual const SiteLists& chosen() const = 0;
  virtual State state() const = 0;
  virtual Record record() = 0;
};

class DoubleStepper final : public Stepper {
 public:
  explicit DoubleStepper(const Scene& s) : plan_(s) {}
  void step() override { plan_.step(); }
  const SiteLists& chosen() const override { return plan_.run().chosen; }
  State state() const override { return plan_.run().state; }
  Record record() override { return plan_.record(); }

 private:
  NeighbourPlan plan_;
};

class Fixed40Stepper final : public Stepper {
 public:
  explicit Fixed40Stepper(const Scene& s) : model_(s) {}
  void step() override { model_.step(); }
  const SiteLists& chosen() const override { return model_.chosen(); }
  State state() const override { return model_.state(); }
  Record record() override { return model_.record(); }

 private:
  Fixed40Model model_;
};

bool finite(const State& s) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.vx[i]) || !std::isfinite(s.vy[i])) return false;
  return true;
}

// The pair potential and the summed force of a state under given lists, for
// the scene's force variant (the symmetrised ones act on their pair lists).
struct Lists {
  const Scene& scene;
  const Geometry& g;
  PairLaw law;
  ListForceKernel one_sided;
  PairForceKernel pairs;
  double energy(const State& s, const SiteLists& chosen) const {
    if (scene.variant == ForceVariant::OneSided) return potential_energy(g, law, s, chosen);
    Interactions in;
    build_symmetric(g, s, chosen, scene.variant, in);
    return potential_energy(g, law, s, in);
  }
  void force(State s, const SiteLists& chosen, double out[2]) const {
    if (scene.variant == ForceVariant::OneSided) {
      one_sided(g, law, s, chosen, 0, static_cast<int>(s.size()));
    } else {
      Interactions in;
      build_symmetric(g, s, chosen, scene.variant, in);
      pairs(g, law, s, in, 0, static_cast<int>(s.size()));
    }
    out[0] = out[1] = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      out[0] += s.fx[i];
      out[1] += s.fy[i];
    }
  }
};

}  // namespace

Drift long_run(const Scene& scene_in, int cycles, int sample) {
  Scene scene = scene_in;
  scene.record = {Diagnostic::Energy, Diagnostic::Momentum};
  const Geometry g = make_geometry(scene);
  const PairLaw law{scene.a, scene.alpha};
  const Lists lists{scene, g, law, select_list_kernel(g, law), select_pair_kernel(g, law)};
  std::unique_ptr<Stepper> run;
  if (scene.precision == Precision::Fixed40)
    run = std::make_unique<Fixed40Stepper>(scene);
  else
    run = std::make_unique<DoubleStepper>(scene);

  Drift d;
  d.precision = scene.precision == Precision::Fixed40 ? "fixed40" : "double";
  d.dt = scene.dt;
  d.cycles_asked = cycles;
  Record last = run->record();
  d.energy0 = d.energy_end = last.energy;
  const double p0[2] = {last.momentum_x, last.momentum_y};
  const auto keep = [&](int c) {
    d.t.push_back(c * scene.dt);
    d.energy_change.push_back(d.energy_end - d.energy0);
    d.switching_change.push_back(d.switching);
  };
  keep(0);
  for (int c = 1; c <= cycles; ++c) {
    const SiteLists before = run->chosen();
    try {
      run->step();
    } catch (const std::exception& e) {
      d.stopped = e.what();
      break;
    }
    const State s = run->state();
    if (!finite(s)) {
      d.stopped = "the motion became infinite at cycle " + std::to_string(c);
      break;
    }
    const Record r = run->record();
    const SiteLists& after = run->chosen();
    if (after.sites != before.sites) {
      const double jump = lists.energy(s, after) - lists.energy(s, before);
      double f_old[2], f_new[2];
      lists.force(s, before, f_old);
      lists.force(s, after, f_new);
      for (int k = 0; k < 2; ++k) d.momentum_switching[k] += scene.dt * (f_new[k] - f_old[k]);
      d.switching += jump;
      d.switching_abs += std::fabs(jump);
      ++d.switching_cycles;
      d.rest += r.energy - last.energy - jump;
      d.rest_abs += std::fabs(r.energy - last.energy - jump);
    } else {
      d.rest += r.energy - last.energy;
      d.rest_abs += std::fabs(r.energy - last.energy);
    }
    last = r;
    d.energy_end = r.energy;
    d.cycles_run = c;
    if (sample > 0 && c % sample == 0) keep(c);
  }
  d.momentum_total[0] = last.momentum_x - p0[0];
  d.momentum_total[1] = last.momentum_y - p0[1];
  return d;
}

EmulatedLongRun emulated_long_run(const Scene& scene_in, int cycles, int dump_every) {
  Scene scene = scene_in;
  scene.precision = Precision::Fixed40;
  scene.record.clear();
  EmulatedLongRun out;
  out.cycles_asked = cycles;
  EmulatedOptions o;
  o.cycles = cycles;
  o.dump_every = dump_every;
  const EmulatedRun run = run_neighbour_program(scene, o);
  out.machine_stop = run.stop_text;
  out.orders = run.orders;
  out.machine_seconds = static_cast<double>(run.clock) * 1e-9;
  out.cycles_printed = static_cast<int>(run.e1.size());
  out.dumps = static_cast<int>(run.dump_x.size());

  if (!run.halted()) {
    out.machine_cycle = run.stop_cycle;
    out.machine_point = run.stop_point;
  }
  Fixed40Model model(scene);
  const auto step = [&] {
    try {
      model.step();
      return true;
    } catch (const Overflow40& e) {
      out.model_stop = e.what();
      out.model_cycle = e.cycle;
      out.model_point = e.point;
      return false;
    }
  };
  int dump = 0;
  for (int c = 0; c < out.cycles_printed; ++c) {
    if (c > 0 && !step()) break;
    if (run.e1[static_cast<std::size_t>(c)] != model.e1_word() || run.e2[static_cast<std::size_t>(c)] != model.e2_word())
      ++out.e_differing;
    // Dumps come every dump_every cycles from cycle dump_every on, and once more at the end.
    const bool dumped = (dump_every > 0 && c > 0 && c % dump_every == 0 && c < cycles) || c == cycles;
    if (dumped && dump < out.dumps) {
      const auto& dx = run.dump_x[static_cast<std::size_t>(dump)];
      const auto& dy = run.dump_y[static_cast<std::size_t>(dump)];
      for (std::size_t i = 0; i < model.x().size(); ++i) {
        if (i >= dx.size() || dx[i] != model.x()[i]) ++out.dump_words_differing;
        if (i >= dy.size() || dy[i] != model.y()[i]) ++out.dump_words_differing;
      }
      ++dump;
    }
  }
  // The machine stopped in the cycle after its last printed one: the model's run into it.
  if (!run.halted() && out.model_stop.empty() && out.cycles_printed < cycles + 1) step();
  return out;
}

}  // namespace maniac::sim::stability
