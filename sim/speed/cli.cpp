// `maniac bench speed`: the emulator against the native 40-bit model of the same computation, timed in one run.
#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "emulator/cli.hpp"
#include "emulator/run_report.hpp"
#include "sim/scene_cli.hpp"
#include "sim/speed/speed.hpp"

namespace maniac {

namespace {

using namespace maniac::sim;

struct Options {
  std::string scene = "problem1", profile = "maniac";
  std::vector<std::string> sets;  // --set KEY=VALUE on the scene
  int cycles = -1;
  int repeat = 3;
  bool emulator_only = false;
  std::string read_around = "off";  // attached to the fast run
  bool stop_each_cycle = false;      // a stop cell at cycle_end, the run resumed from it
};

// Orders of a section per execution of a label's order: the program's own
// work per candidate looked at (search) and per force (forces).
void print_split(const Machine& m, const NeighbourSetup& s) {
  const Breakdown b = m.breakdown();
  const std::vector<SectionTime> sections = time_by_section(b, sections_of(s.program.image.symbols));
  const auto section_orders = [&](const char* name) {
    for (const SectionTime& t : sections)
      if (t.name == name) return static_cast<double>(t.orders);
    return 0.0;
  };
  const auto runs = [&](const char* label) { return static_cast<double>(std::max<std::uint64_t>(b.slot_orders[s.program.slot(label)], 1)); };
  fmt::print("orders per candidate looked at (search section / entries to cand): {:.1f} ({:.0f} candidates)\n",
             section_orders("search") / runs("cand"), runs("cand"));
  fmt::print("orders per force (forces section / entries to force): {:.1f} ({:.0f} forces)\n", section_orders("forces") / runs("force"),
             runs("force"));
  fmt::print("orders by section:");
  for (const SectionTime& t : sections)
    if (t.orders > 0) fmt::print(" {} {}", t.name, t.orders);
  fmt::print("\n");
}

void bench_speed(const Options& o) {
  const Scene scene = load_scene(resolve_scene_path(o.scene), o.sets);
  const NeighbourSetup setup = neighbour_setup(scene, o.profile, o.cycles);
  fmt::print("neighbour program, scene {}, profile {}, {} cycles; fastest of {} runs each\n", scene.name, setup.profile.name,
             setup.cycles, o.repeat);
  TimedRun fast, instrumented;
  NativeTiming native;
  fast.seconds = instrumented.seconds = native.setup_seconds = native.cycle_seconds = 1e300;
  std::unique_ptr<Machine> last_fast, last_instrumented;
  bool same = true;
  for (int i = 0; i < o.repeat; ++i) {
    // Interleaved, so a change in the machine's load touches all three alike.
    auto m = neighbour_machine(setup);
    m->read_around = ReadAround(setup.profile, *parse_read_around_policy(o.read_around));
    if (o.stop_each_cycle) m->stop_at(setup.program.slot("cycle_end"));
    const TimedRun f = run_fast(*m);
    if (f.stop.reason != StopReason::Halt) {
      say_error(fmt::format("the program did not halt: {}\n", describe_stop(*m, f.stop)));
      exit_with(1);
    }
    if (f.seconds < fast.seconds) fast = f;
    last_fast = std::move(m);
    if (o.emulator_only) continue;
    const NativeTiming n = run_native(setup);
    native.setup_seconds = std::min(native.setup_seconds, n.setup_seconds);
    native.cycle_seconds = std::min(native.cycle_seconds, n.cycle_seconds);
    native.e1 = n.e1;
    native.e2 = n.e2;
    auto mi = neighbour_machine(setup);
    const TimedRun t = run_instrumented(*mi, setup);
    if (t.seconds < instrumented.seconds) instrumented = t;
    same = same && *mi == *last_fast;
    last_instrumented = std::move(mi);
  }
  const double rate = static_cast<double>(fast.orders) / fast.seconds;
  fmt::print("emulated, fast loop: {} orders, {:.1f} min of machine time, {:.3f} s host CPU, {:.0f} M orders/s\n", fast.orders,
             static_cast<double>(fast.clock) / 60e9, fast.seconds, rate / 1e6);
  if (o.read_around != "off")
    fmt::print("read-around ({}): {} accesses, {} spot failures\n", o.read_around, last_fast->read_around.accesses(),
               last_fast->read_around.failures());
  if (o.emulator_only) return;
  const std::uint32_t e1_at = setup.program.symbol("e1"), e2_at = setup.program.symbol("e2");
  const bool agree = last_fast->memory[e1_at] == native.e1 && last_fast->memory[e2_at] == native.e2;
  const double native_total = native.setup_seconds + native.cycle_seconds;
  fmt::print("native 40-bit model: {:.3f} s host CPU (construction, with the candidates and cycle 0: {:.3f} s; {} cycles: {:.3f} s); "
             "final E1, E2 {} the emulated run's\n",
             native_total, native.setup_seconds, setup.cycles, native.cycle_seconds, agree ? "equal" : "DIFFER FROM");
  fmt::print("ratio emulated / native: {:.1f}\n", fast.seconds / native_total);
  fmt::print("instrumented loop (breakpoint each cycle, history, jump record, trace of the output section): {:.3f} s host CPU, "
             "{:.0f} M orders/s; state, clock and ledger {} the fast loop's\n",
             instrumented.seconds, static_cast<double>(instrumented.orders) / instrumented.seconds / 1e6,
             same ? "identical to" : "DIFFERENT FROM");
  fmt::print("ratio instrumented / fast: {:.2f}\n", instrumented.seconds / fast.seconds);
  print_split(*last_fast, setup);
  if (!agree || !same) exit_with(1);
}

}  // namespace

void register_speed_commands(CLI::App& bench) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand(
      "speed", "The neighbour program on the emulator against the native 40-bit model, and the instrumented loop against the fast one");
  cmd->add_option("--scene", o->scene, "Scene file, or the name of one in sim/scenes (default problem1)");
  add_set_option(cmd, o->sets);
  cmd->add_option("--profile", o->profile, "Machine profile (default maniac)");
  cmd->add_option("--cycles", o->cycles, "Cycles (default: the scene's)")->check(CLI::Range(0, 100000));
  cmd->add_option("--repeat", o->repeat, "Runs of each, the fastest counts (default 3)")->check(CLI::Range(1, 100));
  cmd->add_option("--read-around", o->read_around, "Read-around accounting on the fast run: off, count, warn, stop (default off)")
      ->check(CLI::IsMember({"off", "count", "warn", "stop"}));
  cmd->add_flag("--stop-each-cycle", o->stop_each_cycle, "A stop cell at cycle_end: the fast run stops there each cycle and resumes");
  cmd->add_flag("--emulator-only", o->emulator_only, "Only the fast emulated run (for valgrind --tool=callgrind)");
  cmd->callback([o] { guarded("bench speed", [&] { bench_speed(*o); }); });
}

}  // namespace maniac
