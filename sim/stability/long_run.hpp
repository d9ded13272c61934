// Long runs: how the energy and the momentum drift cycle by cycle, split into
// the part the neighbour switching makes and the rest. The split is exact per
// cycle: the lists are chosen between the drift and the second kick, at a
// fixed state (x, v half a step on), so the switch moves the energy by
//   U(x, new lists) - U(x, old lists)
// and the momentum (through the next step's impulses) by dt times the change
// of the summed force; everything else is the integration under fixed lists
// (the leapfrog's dt-dependent error, the work of the one-sided forces, the
// walls). Comparing that rest at dt and dt/2 separates its dt^2 part.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace maniac::sim::stability {

struct Drift {
  std::string precision;  // "double" or "fixed40"
  double dt = 0;
  int cycles_asked = 0, cycles_run = 0;
  std::string stopped;  // why it stopped early
  double energy0 = 0, energy_end = 0;
  double switching = 0, rest = 0;          // sums over the cycles: total = switching + rest
  double switching_abs = 0, rest_abs = 0;  // sums of magnitudes
  int switching_cycles = 0;                // cycles in which some list changed
  double momentum_total[2] = {0, 0}, momentum_switching[2] = {0, 0};
  // Sampled for the plot: time, energy - energy0, its switching part.
  std::vector<double> t, energy_change, switching_change;
  double per_cycle(double sum) const { return cycles_run > 0 ? sum / cycles_run : 0.0; }
};

// precision: the scene's own (double or fixed40). sample: a plot point every K cycles.
Drift long_run(const Scene& scene, int cycles, int sample);

}  // namespace maniac::sim::stability

namespace maniac::sim::stability {

// The long run on the emulated machine, against the native 40-bit model: the
// program prints E1, E2 every cycle and the positions every `dump_every`
// cycles; each is compared with the model's words. Where they all agree the
// emulated run's drift is the model's.
struct EmulatedLongRun {
  int cycles_asked = 0, cycles_printed = 0;
  int e_differing = 0;          // cycles whose printed E1 or E2 differs from the model's
  int dumps = 0, dump_words_differing = 0;
  std::string machine_stop, model_stop;
  int machine_cycle = -1, machine_point = -1;  // where the machine stopped, when it did not halt
  int model_cycle = -1, model_point = -1;      // the model's overflow, when it had one
  std::uint64_t orders = 0;
  double machine_seconds = 0;   // machine time (the profile's clock)
};
EmulatedLongRun emulated_long_run(const Scene& scene, int cycles, int dump_every);

}  // namespace maniac::sim::stability
