// The neighbour program (asm/programs/neighbour.mas) run on the emulated
// machine for the stress cases: through the machine's public API only, with
// the read-around policy, the overflow stop and an order limit chosen by the
// case, and where the machine stopped read back from its own counters.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emulator/machine.hpp"
#include "sim/scene.hpp"

namespace maniac::sim::stability {

struct EmulatedOptions {
  int cycles = 100;
  int dump_every = 0;  // positions printed every K cycles (0: at the end only)
  std::string profile = "maniac";
  ReadAroundPolicy policy = ReadAroundPolicy::Off;
  double error_rate = 0;  // random bit errors per access (policy Inject)
  std::uint64_t seed = 1;
  std::uint64_t max_orders = 0;  // 0: no limit
  bool stop_on_overflow = true;
};

struct EmulatedRun {
  Stop stop;
  std::string stop_text;  // the machine's own description of the stop
  // Where the program was when it stopped: its cycle word (cyc) and the
  // point it was working on, from its point counter (ipt) and, in the second
  // kick of a block of four, its block index (ii): ipt has already passed
  // the block there, so the point is ipt - 4 + ii. -1 at the energy sums.
  int stop_cycle = -1, stop_point = -1;
  std::vector<Word> e1, e2;                   // as printed, one pair a cycle from cycle 0
  std::vector<std::vector<Word>> dump_x, dump_y;  // the position dumps
  bool printout_readable = true;
  std::uint64_t orders = 0;
  Nanoseconds clock = 0;
  std::uint64_t injected = 0;   // bit errors the read-around model put into memory
  std::uint64_t overflows = 0;  // orders that left the word (counted even when not stopping)
  bool halted() const { return stop.reason == StopReason::Halt; }
};

// Throws InputError when the program cannot run the scene.
EmulatedRun run_neighbour_program(const Scene& scene, const EmulatedOptions& options);

}  // namespace maniac::sim::stability
