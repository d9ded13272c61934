// The emulator's speed on the neighbour program (asm/programs/neighbour.mas)
// as `maniac compare` drives it, against the native 40-bit model of the same
// computation (sim/fixed40.hpp): host CPU seconds of each, measured in one run.
#pragma once

#include <memory>
#include <string>

#include "emulator/machine.hpp"
#include "sim/programs/neighbour_program.hpp"
#include "sim/scene.hpp"

namespace maniac::sim {

// The program, its tape and its profile, made once (not timed).
struct NeighbourSetup {
  Scene scene;
  int cycles = 0;
  NeighbourImage program;
  Tape tape;
  Profile profile;
};
NeighbourSetup neighbour_setup(const Scene& scene, const std::string& profile, int cycles);

// A machine with the program loaded and its tape mounted, as compare_neighbour
// starts it (a stop on overflow), with nothing attached: the fast loop.
std::unique_ptr<Machine> neighbour_machine(const NeighbourSetup& setup);

struct TimedRun {
  double seconds = 0;  // host CPU time of the run (this thread)
  Stop stop;
  std::uint64_t orders = 0;
  Nanoseconds clock = 0;
};

// The whole program to its halt in the fast loop (resumed from each stop cell set).
TimedRun run_fast(Machine& m);

// The same run with what a debugging session attaches: a breakpoint at the
// end of every cycle (the run resumes from it), the monitor's history of the
// last 1,000 orders and its jump record, and a trace of the output section's
// words (the range is tested before every order; its lines are kept).
TimedRun run_instrumented(Machine& m, const NeighbourSetup& setup, std::string* trace = nullptr);

// The native 40-bit model: its construction (the candidates, the first eight
// and the forces of cycle 0) and its cycles, timed apart.
struct NativeTiming {
  double setup_seconds = 0;
  double cycle_seconds = 0;
  Word e1 = 0, e2 = 0;  // after the last cycle
};
NativeTiming run_native(const NeighbourSetup& setup);

}  // namespace maniac::sim
