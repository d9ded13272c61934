// `maniac tape`, `maniac compare`: the historical programs run on the machine.
// Both iterate the registry (registry.cpp); nothing here knows a method.
#include <fmt/format.h>

#include <cmath>
#include <deque>
#include <memory>
#include <optional>

#include "emulator/files/atomic_file.hpp"
#include "emulator/cli.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/orders.hpp"
#include "emulator/files/outputs.hpp"
#include "emulator/profile.hpp"
#include "emulator/sensitivity.hpp"
#include "sim/programs/program.hpp"
#include "sim/programs/trace.hpp"
#include "sim/scene.hpp"
#include "sim/scene_cli.hpp"
#include "sim/snapshots.hpp"

namespace maniac {

namespace {

using namespace maniac::sim;

void print_breakdown(const std::string& title, const Breakdown& b, const std::vector<SectionTime>& sections, int cycles) {
  const double per = cycles > 0 ? 1.0 / cycles : 1.0;
  fmt::print("{}\n", title);
  fmt::print("  {:<14} {:>12} {:>14} {:>7}\n", "order class", "s/cycle", "orders/cycle", "share");
  const double total = static_cast<double>(b.total());
  for (int c = 0; c < kTimeClassCount; ++c) {
    if (b.class_orders[c] == 0) continue;
    fmt::print("  {:<14} {:>12.3f} {:>14.0f} {:>6.1f}%\n", time_class_name(static_cast<TimeClass>(c)),
               static_cast<double>(b.class_time[c]) * per / 1e9, static_cast<double>(b.class_orders[c]) * per,
               100.0 * static_cast<double>(b.class_time[c]) / total);
  }
  fmt::print("  {:<14} {:>12.3f} {:>14.0f} {:>6.1f}%\n", "fetch", static_cast<double>(b.fetch_time) * per / 1e9,
             static_cast<double>(b.fetches) * per, 100.0 * static_cast<double>(b.fetch_time) / total);
  fmt::print("  {:<14} {:>12} {:>14} {:>7}\n", "section", "s/cycle", "orders/cycle", "share");
  for (const SectionTime& s : sections) {
    if (s.orders == 0) continue;
    fmt::print("  {:<14} {:>12.3f} {:>14.0f} {:>6.1f}%\n", s.name, static_cast<double>(s.time) * per / 1e9,
               static_cast<double>(s.orders) * per, 100.0 * static_cast<double>(s.time) / total);
  }
  fmt::print("  {:<14} {:>12.3f} s = {:.2f} min a cycle\n", "total", total * per / 1e9, total * per / 60e9);
}

// The programs `--program` names for a scene: one by name, `all` of those
// that run it, or (empty) the scene's own.
std::vector<const HistoricalProgram*> programs_for(const Scene& scene, const std::string& name) {
  if (name.empty()) return {&program_for(scene)};
  if (name != "all") {
    const HistoricalProgram& p = historical_program(name);
    p.check(scene);
    return {&p};
  }
  std::vector<const HistoricalProgram*> out;
  for (const HistoricalProgram* p : programs_of(scene.method)) {
    try {
      p->check(scene);
      out.push_back(p);
    } catch (const InputError&) {
    }
  }
  if (out.empty()) program_for(scene).check(scene);  // says why
  return out;
}

// Prints one run; returns its exit status (0; 4 words differ; 3 the run stopped early).
int print_run(const HistoricalProgram& program, const ProgramRun& run, bool quiet) {
  const ProgramComparison& pc = run.comparison;
  fmt::print("# {} program, scene {}, profile {}: {} words of Williams memory, {} drum words\n", pc.program, pc.scene, pc.profile,
             pc.williams_words, pc.drum_words);
  if (!run.note.empty()) fmt::print("# {}\n", run.note);
  if (!run.ended.empty()) fmt::print("# the program {}\n", run.ended);
  if (!quiet) {
    fmt::print("{:>5} {:>6} {:>14} {:>14} {:>14} {:>14} {:>11} {:>10} {:>10}\n", "cycle", "differ", "E1 machine", "E1 double",
               "E2 machine", "E2 double", "max|dpos|", "time (s)", "orders");
    for (const CycleComparison& c : pc.cycles)
      fmt::print("{:>5} {:>6} {:>14.8g} {:>14.8g} {:>14.8g} {:>14.8g} {:>11.3g} {:>10.3f} {:>10}\n", c.cycle, c.differing_words,
                 c.e1_emulated, c.e1_double, c.e2_emulated, c.e2_double, c.max_position_gap, static_cast<double>(c.machine_time) / 1e9,
                 c.orders);
  }
  std::size_t differing = 0;
  double gap = 0, de1 = 0, de2 = 0;
  for (const CycleComparison& c : pc.cycles) {
    differing += c.differing_words;
    gap = std::max(gap, c.max_position_gap);
    de1 = std::max(de1, std::fabs(c.e1_emulated - c.e1_double));
    de2 = std::max(de2, std::fabs(c.e2_emulated - c.e2_double));
  }
  for (const std::string& d : run.differing) fmt::print("# differs: {}\n", d);
  fmt::print("# {} cycles compared, {} state words differ in all (must be 0); against double: max |dE1| {:.3g}, max |dE2| {:.3g}, "
             "max position gap {:.3g} spacings\n",
             pc.cycles.size(), differing, de1, de2, gap);
  fmt::print("# read-around failures: {}\n", pc.read_around_failures);
  if (!run.counters.empty()) {
    fmt::print("# per cycle:");
    for (const Counter& c : run.counters) fmt::print(" {:.6g} {};", c.per_cycle, c.what);
    fmt::print("\n");
  }
  fmt::print("# set-up (tape, first forces) to the end of cycle 0: {:.1f} s of machine time\n", static_cast<double>(run.setup_time) / 1e9);
  const ProgramInfo& info = program.info();
  print_breakdown(fmt::format("# machine time per cycle, {} ({} reports {:g} minutes a cycle)", run.timed_of, info.reported_by,
                              info.reported_minutes),
                  run.timed, run.timed_sections, run.timed_cycles);
  if (run.timed_cycles > 0) {
    // The time a cycle as an exact linear function of the profile's constants (emulator/sensitivity.hpp).
    const Sensitivity sens = sensitivity(run.timed, find_profile(pc.profile));
    const double per = 1.0 / run.timed_cycles;
    fmt::print("# seconds a cycle per microsecond of each constant (times its value, plus the drum waits, is the time a cycle):\n");
    for (const SensitivityTerm& t : sens.terms)
      if (t.uses > 0)
        fmt::print("  {:<28} {:>10.4g} s/us  x {:>8g} us = {:>9.3f} s\n", t.key, t.seconds_per_microsecond() * per,
                   static_cast<double>(t.value) / 1e3, static_cast<double>(t.time()) * per / 1e9);
    fmt::print("  {:<28} {:>35.3f} s\n", "drum waits", static_cast<double>(sens.drum_wait) * per / 1e9);
    fmt::print("# {} {}: {:.2f} min a cycle, against the reported {:g} min ({:.0f}%)\n", pc.program, pc.profile, run.minutes_per_cycle(),
               info.reported_minutes, 100.0 * run.minutes_per_cycle() / info.reported_minutes);
  }
  if (!run.stopped.empty()) {
    fmt::print("# stopped: {}\n", run.stopped);
    return 3;
  }
  return differing != 0 ? 4 : 0;
}

}  // namespace

void register_printout_command(CLI::App& app);  // printout_cli.cpp

void register_program_commands(CLI::App& app) {
  // ---- maniac tape ----
  {
    struct Options {
      std::string scene, program, out;
      std::vector<std::string> sets;
      int cycles = -1, dump_every = 0;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("tape", "Write the data tape of a scene's historical program (maniac-tape 1)");
    cmd->add_option("--scene", o->scene, "Scene file, or the name of one in sim/scenes")->required();
    add_set_option(cmd, o->sets);
    cmd->add_option("--program", o->program, "Historical program (default: the scene's, or the first that runs its method)");
    cmd->add_option("-o,--out,--output", o->out, "Tape file (default: standard output)");
    cmd->add_option("--cycles", o->cycles, "Cycles the tape asks for (default: the scene's)")->check(CLI::Range(0, 1000000));
    cmd->add_option("--dump-every", o->dump_every, "Print the positions every K cycles as well as at the end")->check(CLI::Range(0, 1000000));
    cmd->footer("Example: maniac tape --scene problem1 -o problem1.tape");
    cmd->callback([o] {
      guarded("tape", [&] {
        // The output checked before any work (emulator/files/outputs.hpp): not the scene, its folder there.
        Outputs outputs({resolve_scene_path(o->scene)});
        outputs.check(o->out);
        const Scene scene = load_scene(resolve_scene_path(o->scene), o->sets);
        const std::string text = format_tape(programs_for(scene, o->program).front()->tape(scene, o->cycles, o->dump_every));
        if (o->out.empty()) {
          fmt::print("{}", text);
        } else {
          outputs.put(o->out, text);
          outputs.commit();
        }
      });
    });
  }
  // ---- maniac compare ----
  {
    struct Options {
      std::string scene, program, profile = "all", write_trace, check_trace, snapshots;
      std::vector<std::string> sets;
      int cycles = -1, every = 10;
      bool quiet = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "Run a scene's historical program on the emulator beside the 40-bit model and the double reference");
    cmd->add_option("--scene", o->scene, "Scene file, or the name of one in sim/scenes")->required();
    add_set_option(cmd, o->sets);
    cmd->add_option("--program", o->program, "Historical program, or all that run the scene (default: the scene's own)");
    cmd->add_option("--profile", o->profile, "Machine profile, or all (default)");
    cmd->add_option("--cycles", o->cycles, "Cycles (default: the scene's)")->check(CLI::Range(0, 1000000));
    cmd->add_option("--write-trace", o->write_trace, "Write the golden trace of the run (the first program's, first profile's) to FILE");
    cmd->add_option("--check-trace", o->check_trace, "Compare the run (the first program's, first profile's) with a golden trace; exit 4 if it differs");
    add_snapshot_options(cmd, o->snapshots, o->every, 1000000,
                         "Write the points as the machine holds them to DIR every --snapshot-every cycles and at the end, a series a run: "
                         "DIR/SCENE-PROGRAM-PROFILE.csv, _CCCCCC.vtp and .pvd (ParaView)");
    cmd->add_flag("-q,--quiet", o->quiet, "Only the summaries, not every cycle");
    cmd->footer("Exit: 0 the words match; 1 bad input or an output that cannot be written; 2 usage; 3 a run stopped early;\n"
                  "4 words (or the trace) differ.\n"
                  "Example: maniac compare --scene problem1 --program all --profile all -q\n"
                  "         maniac compare --scene problem1 --set time.cycles=20 --profile ias --snapshots snap -q");
    cmd->callback([o] {
      guarded("compare", [&] {
        // --write-trace checked before the runs (minutes of them): its folder
        // exists, and it is neither the scene nor the trace checked against.
        Outputs outputs({resolve_scene_path(o->scene), o->check_trace});
        outputs.check(o->write_trace);
        const Scene scene = load_scene(resolve_scene_path(o->scene), o->sets);
        const std::vector<const HistoricalProgram*> programs = programs_for(scene, o->program);
        const std::vector<std::string> profiles = profile_list(o->profile);
        // A snapshot series a run (the points as the machine holds them), its files checked before any run.
        std::deque<SnapshotSeries> series;
        const int cycles = o->cycles < 0 ? scene.cycles : o->cycles;
        if (!o->snapshots.empty())
          for (const HistoricalProgram* program : programs)
            for (const std::string& name : profiles)
              series.emplace_back(outputs, o->snapshots, o->every, fmt::format("{}-{}-{}", scene.name, program->info().name, name),
                                  snapshot_time_step(scene), 0, cycles);
        int status = 0;
        bool first = true;
        std::size_t k = 0;
        for (const HistoricalProgram* program : programs)
          for (const std::string& name : profiles) {
            RunOptions ro;
            ro.cycles = o->cycles;
            SnapshotSeries* snap = series.empty() ? nullptr : &series[k++];
            if (snap) ro.on_cycle = [&](const CycleView& v) { snap->see(v.cycle, v.machine); };
            const ProgramRun run = program->run(scene, name, ro);
            if (snap) snap->finish();
            status = std::max(status, print_run(*program, run, o->quiet));
            if (first && !o->write_trace.empty()) write_trace_file(o->write_trace, make_trace(run.comparison));
            if (first && !o->check_trace.empty()) {
              const std::string diff = compare_traces(read_trace_file(o->check_trace), make_trace(run.comparison));
              if (!diff.empty()) {
                fmt::print("# the run does not match {}: {}\n", o->check_trace, diff);
                status = std::max(status, 4);
              } else {
                fmt::print("# the run matches {}\n", o->check_trace);
              }
            }
            first = false;
          }
        outputs.commit();
        if (status != 0) exit_with(status);
      });
    });
  }
  register_printout_command(app);
}

}  // namespace maniac
