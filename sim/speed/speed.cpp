#include "sim/speed/speed.hpp"

#include <time.h>

#include "emulator/monitor_history.hpp"
#include "emulator/run_report.hpp"
#include "emulator/trace.hpp"
#include "sim/fixed40.hpp"

namespace maniac::sim {

namespace {

// The CPU time of this thread: on a shared machine, time spent waiting for
// a core does not count against the run, as wall-clock time would.
double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

NeighbourSetup neighbour_setup(const Scene& scene, const std::string& profile, int cycles) {
  NeighbourSetup s;
  s.scene = scene;
  s.cycles = cycles < 0 ? scene.cycles : cycles;
  s.scene.cycles = s.cycles;
  s.program = assemble_neighbour();
  s.tape = neighbour_tape(scene, s.program, s.cycles, 0);
  s.profile = neighbour_profile(profile, scene);
  return s;
}

std::unique_ptr<Machine> neighbour_machine(const NeighbourSetup& setup) {
  auto m = std::make_unique<Machine>(setup.profile);
  m->load(setup.program.image);
  m->tape = setup.tape;
  m->stop_on_overflow = true;
  return m;
}

TimedRun run_fast(Machine& m) {
  const double start = thread_seconds();
  TimedRun r;
  do {  // resumed from each stop cell (the run's only stops short of the halt)
    r.stop = m.run({});
  } while (r.stop.reason == StopReason::Breakpoint);
  r.seconds = thread_seconds() - start;
  r.orders = m.orders;
  r.clock = m.clock;
  return r;
}

TimedRun run_instrumented(Machine& m, const NeighbourSetup& setup, std::string* trace) {
  std::uint32_t first = kMemoryWords, last = kMemoryWords;  // the output section's words
  const std::vector<Section> sections = sections_of(setup.program.image.symbols);
  for (std::size_t i = 0; i < sections.size(); ++i)
    if (sections[i].name == "output") {
      first = sections[i].first_word;
      last = i + 1 < sections.size() ? sections[i + 1].first_word - 1 : kMemoryWords - 1;
    }
  monitor::History history;
  std::string local;
  std::string& lines = trace ? *trace : local;
  m.instruments.record_jumps = true;
  m.instruments.breakpoints.set(setup.program.slot("cycle_end"));
  m.instruments.history = &history;
  m.instruments.before_order = [&](std::uint32_t slot) { lines += trace_line(m, slot); };
  m.instruments.hook_first_word = first;
  m.instruments.hook_last_word = last;
  const double start = thread_seconds();
  TimedRun r;
  do {
    r.stop = m.run({});
  } while (r.stop.reason == StopReason::Breakpoint);
  r.seconds = thread_seconds() - start;
  r.orders = m.orders;
  r.clock = m.clock;
  m.instruments = Instruments{};
  return r;
}

NativeTiming run_native(const NeighbourSetup& setup) {
  Scene fixed = setup.scene;
  fixed.precision = Precision::Fixed40;
  NativeTiming r;
  double start = thread_seconds();
  Fixed40Model model(fixed);
  r.setup_seconds = thread_seconds() - start;
  start = thread_seconds();
  for (int c = 0; c < setup.cycles; ++c) model.step();
  r.cycle_seconds = thread_seconds() - start;
  r.e1 = model.e1_word();
  r.e2 = model.e2_word();
  return r;
}

}  // namespace maniac::sim
