// The time step: the sound speed of the lattice calibrated from a standing
// sound wave, the leapfrog's stability threshold on a periodic lattice found
// by bisection, and problem 1 swept in dt up to where it breaks, all reported
// as Courant numbers C = c dt / h.
#pragma once

#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace maniac::sim::stability {

struct SoundSpeed {
  double amplitude = 0, wavelength = 0, dt = 0;
  double quarter_period = 0;  // first zero of the mode's amplitude
  double c = 0;               // omega / k
  double c_estimate = 0;      // sqrt(k a / (4 m)), k = 8: the estimate in docs/method.md
};
// A longitudinal standing wave (displacement along y, wavelength the box
// height) on the periodic lattice scene; the metric is the scene's.
SoundSpeed calibrate_sound_speed(const Scene& lattice, double amplitude, double dt);

struct LatticeThreshold {
  double noise = 0;     // initial displacements, uniform in [-noise, noise]
  int cycles = 0;       // how long a dt must hold
  double stable_dt = 0, unstable_dt = 0;  // the bracket after bisection
  std::vector<std::pair<double, double>> tried;  // dt, largest displacement reached (inf: blew up)
};
// Blow-up: a point more than half a spacing from its lattice site.
LatticeThreshold lattice_threshold(const Scene& lattice, double noise, int cycles, int bisections);

struct StepRow {
  double dt = 0;
  int cycles = 0;
  std::string double_stop;  // "" when it ran to the end
  double rmin = 0;          // smallest pair distance over the run
  double energy_error = 0;  // |E(T) - E(0)| / (E1 + E2)(T)
  double ratio = 0;         // E1/E2 at T
  std::string fixed40;      // "ran" or the overflow
};
// Problem 1 (or any neighbour scene) to the same time at each dt.
std::vector<StepRow> step_sweep(const Scene& scene, const std::vector<double>& dts, double time, int threads);

}  // namespace maniac::sim::stability
