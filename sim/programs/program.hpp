// One shape for every historical program (asm/programs/*.mas): what it is,
// which scenes it can run, its data tape, and its run on the emulator beside
// its native 40-bit model (word for word) and the double reference. `maniac
// compare`, `maniac tape`, `maniac reproduce` and the report iterate the
// registry (registry.cpp) and never branch on the method.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "emulator/devices.hpp"
#include "emulator/image.hpp"
#include "emulator/machine.hpp"
#include "emulator/profile.hpp"
#include "emulator/run_report.hpp"
#include "sim/programs/comparison.hpp"
#include "sim/programs/picture_frame.hpp"
#include "sim/scene.hpp"
#include "sim/state.hpp"

namespace maniac::sim {

struct SiteLists;  // sim/neighbours.hpp (not included: its sim::Image would hide maniac::Image here)

// A quadrilateral of the program's mesh: four of its sites, counter-clockwise
// from the lower left (sim/geometry.hpp: site_x, site_y).
struct MeshCell {
  std::int32_t corner[4];
};

// A program source assembled. Its memory map comes from its own symbols:
// C++ never keeps a second copy of an address the source defines.
struct AssembledProgram {
  std::string file;     // the source's path
  maniac::Image image;  // its sec_NAME labels are the run report's sections
  // Every placed label and every defined equ: a label's control slot is
  // 2 * word + half; an equ's "slot" is 2 * value.
  std::map<std::string, std::uint32_t> slots;
  std::size_t code_words = 0;  // words the image holds (code and constants)
  std::uint32_t slot(const std::string& name) const;     // throws naming the program and the symbol
  std::uint32_t address(const std::string& name) const;  // slot / 2
  bool has(const std::string& name) const { return slots.contains(name); }
};

// asm/programs/FILE under the project's home (emulator/files/home.hpp: MANIAC_HOME
// or the source tree); assemble_program throws std::runtime_error with the diagnostics.
std::string program_source_path(const std::string& file);
AssembledProgram assemble_program(const std::string& file);

struct ProgramInfo {
  std::string name;      // "neighbour", "jacobian", ...: what --program takes
  std::string title;     // a few words for tables
  std::string source;    // the file under asm/programs
  Method method;         // the scenes it runs
  double reported_minutes = 0;  // the 1953 figure for one cycle
  std::string reported_by;      // who reported it, e.g. "LA-1557 (Ulam and Pasta 1953)"
  std::vector<std::string> scenes;  // what `maniac reproduce` runs it on (sim/scenes names)
  // The host's work for one cycle against the straightforward neighbour
  // program's (its orders a cycle against 2.2-2.5 million), for progress bars.
  double cycle_cost = 1.0;
  // Where the program reads the method otherwise than the double reference
  // runs it (empty: nowhere), so its deviation from double is not round-off alone.
  std::string reading;
  // The report's picture of a run (sim/report/sections_gas.cpp) in the program's own words.
  struct Picture {
    std::string title;  // after the scene's name: whose points, and where they were taken
    std::string shows;  // the caption's "SCENE: SHOWS at cycles ..."
    std::string note;   // a paragraph under the pictures, where the points come from (empty: none)
  } picture;
};

// One of the program's own counts (candidates looked at, trial moves...), a cycle.
struct Counter {
  std::string name;
  double per_cycle = 0;
  std::string what;
};

// The gas at the end of one cycle as the machine holds it.
struct CycleView {
  int cycle = 0;
  const State& machine;       // positions and velocities in the scene's units
  const SiteLists* chosen;    // a neighbour program's eight a point (the model's: they match); else null
};

struct RunOptions {
  int cycles = -1;           // < 0: the scene's
  bool with_double = true;   // run the double reference beside (the report's deviation)
  std::function<void(const CycleView&)> on_cycle;  // after every cycle, from cycle 0
  // Each cycle's state checksum (CycleComparison::state_checksum: the golden
  // traces'); false for a caller that reads none (the report), 0 then.
  bool checksums = true;
};

struct ProgramRun {
  ProgramComparison comparison;  // per cycle, and the whole run's ledger
  // The cycles timed (a neighbour program: cycles 1-N; a program whose cycles
  // differ only by data may time one), without the set-up.
  Breakdown timed;
  std::vector<SectionTime> timed_sections;
  int timed_cycles = 0;
  std::string timed_of;          // "the mean of cycles 1-100", "cycle 1"
  Nanoseconds setup_time = 0;    // tape and cycle 0
  std::vector<Counter> counters;
  std::string note;              // e.g. a drum enlarged for the program
  std::string stopped;           // the machine or the model stopped early: a failure
  std::string ended;             // the program's own end (the Jacobian mesh tangling): a result
  std::vector<std::string> differing;  // the first few differing words, named
  double minutes_per_cycle() const;    // timed / timed_cycles
};

class HistoricalProgram {
 public:
  virtual ~HistoricalProgram() = default;
  virtual const ProgramInfo& info() const = 0;
  // Throws InputError (located at the scene file) for what the program cannot run.
  virtual void check(const Scene& scene) const = 0;
  // cycles < 0: the scene's; dump_every > 0: positions printed every K cycles.
  virtual Tape tape(const Scene& scene, int cycles, int dump_every) const = 0;
  virtual ProgramRun run(const Scene& scene, const std::string& profile, const RunOptions& options) const = 0;
  // The native models of run() alone, `cycles` cycles (< 0: the scene's):
  // the 40-bit model and, with_double, the double reference, as run() steps
  // them beside the machine, nothing read from them (the necessary work of a
  // run besides the machine's, which `maniac reproduce --timings` measures).
  virtual void run_models(const Scene& scene, int cycles, bool with_double) const = 0;
  // The cells joining the points, for a program whose points are a mesh's
  // corners (the pictures draw them and count the tangled ones); else none.
  virtual std::vector<MeshCell> mesh(const Scene&) const { return {}; }
  // What the report's picture draws around the points (the vessel of the scene by default).
  virtual PictureFrame frame(const Scene& scene) const { return vessel_frame(scene); }
};

// The registry, in the report's order.
const std::vector<const HistoricalProgram*>& historical_programs();
// By name; throws InputError listing the names.
const HistoricalProgram& historical_program(const std::string& name);
// The programs of a method, in the registry's order (each may still refuse a
// scene of it: HistoricalProgram::check).
std::vector<const HistoricalProgram*> programs_of(Method method);
// The scene's own `program`, else the first registered for its method.
const HistoricalProgram& program_for(const Scene& scene);

// The profiles "all" (the default profile, maniac, first; then the rest by
// name) or one name stands for; a bad name fails before any work.
std::vector<std::string> profile_list(const std::string& spec);

// The named profile as a program needs it: its drum enlarged to `drum_words`
// (whole tracks) if it is smaller, the drum's timing unchanged; `note` says so.
// (The IAS profile's 2,048 words cannot hold the neighbour program's candidate lists.)
Profile program_profile(const std::string& name, std::size_t drum_words, std::string* note);

// The machine as every program's run sets it up: the profile, the image
// loaded, the tape mounted, a stop on overflow and on read-around failure.
std::unique_ptr<Machine> program_machine(const AssembledProgram& program, const Profile& profile, Tape tape);

// Closes one cycle's record: its machine time and orders since the last
// call, and the checksum of the memory and the first `drum_words` drum words.
class CycleClock {
 public:
  // checksums false: no state checksum (0), for a caller that reads none.
  explicit CycleClock(bool checksums = true) : checksums_(checksums) {}
  void close(const Machine& m, std::size_t drum_words, CycleComparison& c);
  void restart(const Machine& m) { clock_ = m.clock, orders_ = m.orders; }

 private:
  Nanoseconds clock_ = 0;
  std::uint64_t orders_ = 0;
  bool checksums_;
};

// A block for the loader both neighbour programs read from their tapes: a
// control word (count << 20 | address), a drum control word (-1: none: the
// block stays in memory), then the words.
void append_loader_block(std::vector<Word>& tape, std::uint32_t address, const std::vector<Word>& words, Word drum_control = -1);

// Counts one word of the state against the model's, keeping the first few
// differences named.
void check_word(CycleComparison& c, std::vector<std::string>& differing, Word machine, Word model,
                const std::function<std::string()>& what);

}  // namespace maniac::sim
