// Williams-tube faults: the neighbour program on the emulated machine with
// the read-around model's fault injection (random bit errors at a rate per
// memory access, seeded; a spot disturbed past its limit also loses a bit).
// How the result degrades with the rate; the run must always end with a
// stop the machine names (never a crash of the emulator), bounded by an
// order limit when the errors send the program into a loop.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "emulator/word.hpp"
#include "sim/scene.hpp"

namespace maniac::sim::stability {

struct FaultRow {
  double rate = 0;
  std::uint64_t seed = 0;
  std::uint64_t injected = 0;  // bit errors put into memory
  std::string stop;            // "halt" when the program finished
  bool halted = false;
  int cycles_printed = 0;      // E1, E2 lines read back (cycle 0 included)
  int first_wrong = -1;        // first cycle whose printed E1 or E2 differs from the fault-free run
  double ratio_error = NAN;    // |E1/E2 - fault-free| / fault-free at the last cycle, when it got there
};

struct FaultStudy {
  int cycles = 0;
  std::uint64_t reference_orders = 0;
  double reference_ratio = 0;
  std::vector<FaultRow> rows;
};
FaultStudy fault_study(const Scene& scene, int cycles, const std::vector<double>& rates, const std::vector<std::uint64_t>& seeds,
                       int threads);

}  // namespace maniac::sim::stability
