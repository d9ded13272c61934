// Runs one configuration and samples it at the base cycles: the native
// reference (double, the 40-bit model, modern mode: whatever the scene's
// precision says) or the emulated 40-bit program on the machine.
#pragma once

#include "sim/accuracy/measures.hpp"
#include "sim/scene.hpp"

namespace maniac::accuracy {

enum class Engine { Native, Emulated };

// The sampling grid: base cycle k is time k * base_dt * time_scale, for k =
// 0..base_cycles. A run with a different dt is sampled at the grid times its
// steps land on (a coarser dt skips some).
struct Grid {
  double base_dt = 0.0625;
  int base_cycles = 100;
  int time_scale = 1;  // a vessel scaled s times runs s times longer (same flow, same dt)
  bool positions = true;
};

// Throws InputError when the scene does not suit the engine (the emulated
// program wants at most 256 points, the 40-bit scaling plan).
Trajectory run_trajectory(const sim::Scene& scene, Engine engine, const Grid& grid);

// The smallest CPU time of `repeats` runs (at least 1), repeating until at
// least `min_seconds` were spent in all: the machine is shared, and the
// smallest is the least disturbed. The trajectory is the same every time.
Trajectory run_timed(const sim::Scene& scene, Engine engine, const Grid& grid, double min_seconds, int max_repeats, int* repeats);

// CPU seconds of this process (all threads).
double cpu_seconds();

}  // namespace maniac::accuracy
