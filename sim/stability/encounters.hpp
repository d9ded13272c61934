// Close encounters: two points nearly coincident, a point driven into a wall.
// The double run must stay finite or stop saying why; the 40-bit runs (the
// native model and the program on the emulated machine) must stop at the
// overflow, at the same cycle and point, rather than wrap. The cycle is also
// predicted from the double run: the model's first failing order is the
// divide a / (64 r), which leaves the word once a neighbour is nearer than a / 64.
#pragma once

#include <cstdint>
#include <string>

#include "sim/scene.hpp"

namespace maniac::sim::stability {

struct Encounter {
  std::string scene;
  int cycles = 0;
  // Double precision.
  std::string double_stop;
  double double_rmin = 0;      // smallest distance to a chosen neighbour (images included)
  int double_predicted = -1;   // first cycle with a chosen neighbour nearer than a / 64
  // The native 40-bit model.
  bool model_overflowed = false;
  int model_cycle = -1, model_point = -1;
  std::string model_message;
  // The program on the emulator, with the overflow stop, and without it.
  bool emulated = false;
  std::string machine_stop;
  bool machine_stopped_on_arithmetic = false;  // overflow or divide check
  int machine_cycle = -1, machine_point = -1;
  std::string unchecked_stop;        // the same run with stop-on-overflow off
  std::uint64_t unchecked_overflows = 0;
  int unchecked_cycles = 0;          // cycles it printed
};

Encounter close_encounter(const Scene& scene, int cycles, bool emulate);

}  // namespace maniac::sim::stability
