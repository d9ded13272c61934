// What a run is judged by, as the 1953 authors would judge it: E1/E2 at given
// cycles, the gas's centre of mass and second moments, the front of the
// expansion, the energy drift; and, since the motion is irregular and
// positions diverge, the time at which a run's positions leave the reference's.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sim/state.hpp"

namespace maniac::accuracy {

// One state's functionals. Lengths are divided by `length_scale` (1 for the
// 1953 vessel; s for a vessel scaled s times) so that scaled runs compare.
struct Functionals {
  double e1 = 0, e2 = 0, ratio = 0;  // E1, E2 per point; E1/E2
  double cx = 0, cy = 0;             // centre of mass
  double sxx = 0, syy = 0;           // second moments about the centre
  double front = 0;                  // y below which 1/32 of the points lie: the leading edge
  double energy = 0;                 // total energy per point (nan when not measured)
};
// `e1`, `e2`, `energy` are the run's totals.
Functionals functionals_of(const sim::State& s, double e1, double e2, double energy, double length_scale);

// The state at one of the sample times: time = base_cycle * base dt * time scale.
struct Sample {
  int base_cycle = 0;
  double time = 0;
  Functionals f;
  std::vector<double> x, y;  // empty when positions are not kept
};

struct Trajectory {
  std::vector<Sample> samples;  // in time order, from base cycle 0
  std::string stopped;          // why the run ended early, if it did
  double cpu_seconds = 0;       // the run alone (no reference, no file writing)
  int points = 0;
  int steps = 0;
  const Sample* at(int base_cycle) const;  // nullptr when not sampled
};

// Divergence: the root-mean-square position gap over points, in spacings,
// above which two runs no longer describe the same motion.
inline constexpr double kDivergenceGap = 0.1;

// The named error measures of `run` against `ref` at the cycles `at`:
//   ratio_C      |E1/E2 - ref| / |ref| at base cycle C
//   ratio_max    the largest of those
//   centre_C     |c - c_ref| (the larger of x and y), spacings
//   moments_C    |(sxx + syy) - ref| / ref
//   front_C      |front - ref|, spacings
//   positions_C  the rms position gap over points at base cycle C, spacings (absent without positions)
//   energy_drift |(E(T) - E(0)) - (E_ref(T) - E_ref(0))| / |E_ref(0)|, T the last cycle of `at`
//   divergence   the first sampled time where the rms position gap exceeds kDivergenceGap
//                (the run's end when it never does; absent without positions)
// A measure whose cycle was not sampled (or the run stopped before it) is absent.
std::map<std::string, double> errors_against(const Trajectory& run, const Trajectory& ref, const std::vector<int>& at);
// The run's own values at those cycles, named like the errors (ratio_C, cx_C, ...).
std::map<std::string, double> values_at(const Trajectory& run, const std::vector<int>& at);

double rms_gap(const Sample& a, const Sample& b);

}  // namespace maniac::accuracy
