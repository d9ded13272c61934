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
  double c_estimate = 0;      // sqrt(a / m): the long-wave estimate in docs/method.md
};
// A longitudinal standing wave (displacement along y, wavelength the box
// height) on the periodic lattice scene; the metric is the scene's.
SoundSpeed calibrate_sound_speed(const Scene& lattice, double amplitude, double dt);

// The leapfrog's own threshold: the shortest longitudinal standing wave of
// the lattice (rows alternately moved +A and -A along y), its highest
// frequency; above the threshold its amplitude grows without bound.
struct LatticeThreshold {
  double amplitude = 0;
  int cycles = 0;       // how long a dt must hold
  double stable_dt = 0, unstable_dt = 0;  // the bracket after bisection
  std::vector<std::pair<double, double>> tried;  // dt, the mode's largest amplitude / A
};
// Unstable: the amplitude passed 10 A (or left the numbers).
LatticeThreshold lattice_threshold(const Scene& lattice, double amplitude, int cycles, int bisections);

// Random noise on the lattice: how fast the largest displacement grows
// (per unit time) at a given dt. A lattice held only by repulsion is
// unstable to shear, so this rate is physical and does not depend on dt.
double noise_growth(const Scene& lattice, double noise, double dt, double time);

// The leapfrog's own energy error, apart from neighbour switching and
// one-sided forces: the standing wave of calibrate_sound_speed on the periodic
// lattice (Euclidean ranking: the lists never change, every pair acts both
// ways) run to `time` at each dt; the largest |E(t) - E(0)| over the run,
// against the wave's energy (E(0) less the resting lattice's).
struct EnergyErrorRow {
  double dt = 0;
  int cycles = 0;
  double error = 0;          // max |E(t) - E(0)| / wave energy
  int neighbour_changes = 0;  // points whose lists changed by the end (0: no switching)
};
std::vector<EnergyErrorRow> leapfrog_energy_error(const Scene& lattice, double amplitude, const std::vector<double>& dts,
                                                  double time);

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
