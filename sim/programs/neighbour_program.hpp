// The neighbour-method program (asm/programs/neighbour.mas) driven on the
// emulator: its data tape from a scene, its printout read back, and its
// state compared word for word with the native 40-bit model
// (sim/fixed40.hpp) and measured against the double-precision reference.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "emulator/devices.hpp"
#include "emulator/image.hpp"
#include "emulator/machine.hpp"
#include "emulator/run_report.hpp"
#include "sim/checked40.hpp"
#include "sim/diagnostics.hpp"
#include "sim/programs/comparison.hpp"
#include "sim/programs/program.hpp"
#include "sim/scene.hpp"

namespace maniac::sim {

struct State;      // sim/state.hpp
class Fixed40Model;  // sim/fixed40.hpp (not included, for the same reason)
struct SiteLists;  // sim/neighbours.hpp (not included: its sim::Image would hide maniac::Image here)

// The assembled program (asm/programs/neighbour.mas); its memory map is its symbols.
struct NeighbourImage : AssembledProgram {
  std::uint32_t symbol(const std::string& name) const { return address(name); }
  std::uint32_t words_used = 0;  // the highest word of the program + 1 (X, Y at 0o1000-0o1777 besides)
};
NeighbourImage assemble_neighbour();  // throws with the diagnostics if it does not assemble

// The drum words the program uses: 1,024 of velocity and force blocks, then
// 17 words of candidates a point.
std::uint32_t neighbour_drum_words(const Scene& scene);

// The data tape: loader blocks of the constants, the image tables, the drum
// image (velocities, forces, candidate lists: the 50 candidates are chosen
// here, by the 40-bit model's own ranking, at cycle 0), and the positions.
// `cycles` < 0: the scene's; `dump_every` > 0: the positions every K cycles.
// Throws InputError when the scene asks for what the program does not do.
Tape neighbour_tape(const Scene& scene, int cycles = -1, int dump_every = 0);
Tape neighbour_tape(const Scene& scene, const NeighbourImage& program, int cycles = -1, int dump_every = 0);
// The same from the scene's 40-bit model as constructed (cycle 0), which
// holds the initial words and the candidates: a run beside the model makes
// them once.
Tape neighbour_tape(const Scene& scene, const NeighbourImage& program, const Fixed40Model& model, int cycles, int dump_every);

// The printout read back: E1, E2 per cycle (from cycle 0), and the position dumps.
struct NeighbourPrintout {
  std::vector<Word> e1, e2;
  std::vector<std::vector<Word>> dump_x, dump_y;  // each dump's X and Y words
};
NeighbourPrintout parse_neighbour_printout(const std::string& text);  // throws std::runtime_error
// In the native diagnostics' shape: cycle, time, e1, e2 (the rest left unset).
std::vector<Record> neighbour_records(const NeighbourPrintout& p, const Scene& scene);

// A profile as the program needs it: the named one, with the drum enlarged to
// the program's need if it is smaller (the IAS profile's 2,048 words cannot
// hold the candidate lists; the drum's timing is unchanged). `note` says so.
Profile neighbour_profile(const std::string& name, const Scene& scene, std::string* note = nullptr);

// One cycle of a neighbour program's native models beside the machine's: the
// 40-bit model (sim/fixed40's or the tight program's), then the double
// reference when there is one. False, `stopped` saying why, when the 40-bit
// model overflows: the run ends there.
template <class Model, class Reference>
bool step_models(Model& model, Reference* reference, std::string& stopped) {
  try {
    model.step();
  } catch (const Overflow40& e) {
    stopped = std::string("the 40-bit model stopped: ") + e.what();
    return false;
  }
  if (reference) reference->step();
  return true;
}

struct NeighbourExtras {
  // From the end of cycle 0 to the end of the last cycle: the cycles alone,
  // without the tape and the final dump.
  Breakdown cycles_breakdown;
  std::vector<SectionTime> cycles_sections;
  int cycles_run = 0;
  Nanoseconds load_time = 0;  // to the end of cycle 0 (tape reading included)
  // In those cycles: candidates looked at (entries to cand), candidates that
  // got their tie keys (could enter the eight), moves of an entry, forces
  // (entries to the force code), Newton steps.
  std::uint64_t candidates = 0, tie_keys = 0, moves = 0, forces = 0, newton_steps = 0;
  std::string profile_note;
  std::string stopped;  // non-empty if the machine or the model stopped early
  std::vector<std::string> differing;  // the first few differing words, named
  NeighbourPrintout printout;
  // Called at the end of every cycle (from cycle 0) with the machine's
  // positions and velocities (its words, as doubles) and the eight each
  // point chose (the 40-bit model's lists: the machine's state matches the
  // model's word for word, which the comparison checks).
  std::function<void(int cycle, const State& machine, const SiteLists& chosen)> on_cycle;
  bool checksums = true;  // each cycle's state checksum (RunOptions::checksums)
};

// Runs the program under `profile` with read-around checking at the
// profile's limit (stop) and a stop on overflow, stops at cycle_end each
// cycle and compares. cycles < 0: the scene's.
ProgramComparison compare_neighbour(const Scene& scene, const std::string& profile, int cycles);
ProgramComparison compare_neighbour(const Scene& scene, const std::string& profile, int cycles, NeighbourExtras* extras,
                                    bool with_double = true);

}  // namespace maniac::sim
