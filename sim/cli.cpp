// The simulation side's subcommands of `maniac`.
#include <fmt/core.h>

#include <chrono>
#include <csignal>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

#include "emulator/files/atomic_file.hpp"
#include "emulator/cli.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/files/input_limits.hpp"
#include "emulator/files/outputs.hpp"
#include "sim/checkpoint.hpp"
#include "sim/compare.hpp"
#include "sim/scene.hpp"
#include "sim/scene_cli.hpp"
#include "sim/simulation.hpp"
#include "sim/snapshots.hpp"

namespace maniac {

namespace {

struct NativeOptions {
  std::string scene;
  std::vector<std::string> sets;
  int cycles = -1;
  std::string precision;
  std::string csv, jsonl;
  std::string checkpoint, resume, save_state, snapshots;
  int checkpoint_every = 0;
  int snapshot_every = 10;
  int threads = 0;
  bool quiet = false;
  bool plan = false;
};

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_native_interrupt(int) { g_interrupted = 1; }

sim::NativeRun start_or_resume(const NativeOptions& o) {
  if (o.resume.empty()) {
    const std::string path = sim::resolve_scene_path(o.scene);
    return sim::start_native_run(path, sim::read_scene_text(path), o.precision, o.threads, o.cycles, o.sets);
  }
  sim::NativeRun run = sim::load_checkpoint(o.resume);
  if (o.cycles >= 0) run.cycles = o.cycles;  // a finished run can be taken further
  return run;
}

void run_native(const NativeOptions& o) {
  if (o.resume.empty() == o.scene.empty()) throw CLI::ValidationError("native", "give exactly one of --scene or --resume");
  if (!o.resume.empty() && (!o.precision.empty() || o.threads > 0 || !o.sets.empty()))
    throw CLI::ValidationError("--resume", "the checkpoint keeps the run's scene, precision and threads; give no --set, --precision or --threads");
  if ((o.checkpoint_every == 0) != o.checkpoint.empty())
    throw CLI::ValidationError("--checkpoint-every", "give --checkpoint-every N (cycles, at least 1) with --checkpoint FILE");
  // Every output checked before any work; none may be an input (the scene
  // or the checkpoint resumed from; --checkpoint may go on in that one).
  Outputs outputs({o.resume, o.scene.empty() ? std::string() : sim::resolve_scene_path(o.scene)});
  try {
    for (const std::string* path : {&o.csv, &o.jsonl, &o.save_state}) outputs.check(*path);
    if (!o.checkpoint.empty()) check_writable(o.checkpoint);
  } catch (const std::exception& e) {
    say_error(fmt::format("maniac native: {}\n", e.what()));
    exit_with(kExitBadInput);
  }
  sim::NativeRun run;
  try {
    run = start_or_resume(o);
  } catch (const InputError& e) {
    say_error(fmt::format("{}\n", e.what()));
    exit_with(kExitBadInput);
  }
  const sim::Scene& scene = run.scene;
  // The snapshots' files checked before any cycle, like the other outputs.
  std::optional<sim::SnapshotSeries> snapshots;
  try {
    if (!o.snapshots.empty())
      snapshots.emplace(outputs, o.snapshots, o.snapshot_every, scene.name, sim::snapshot_time_step(scene),
                        static_cast<int>(run.summary.records.size()) - 1, run.cycles);
  } catch (const std::exception& e) {
    say_error(fmt::format("maniac native: {}\n", e.what()));
    exit_with(kExitBadInput);
  }
  const auto columns = sim::columns_for(scene);
  const auto started = std::chrono::steady_clock::now();
  const auto print_record = [&](const sim::Record& r) {
    if (!o.quiet && (r.cycle == 0 || &r == &run.summary.records.front())) fmt::print("{}", sim::table_header(columns));
    if (!o.quiet) fmt::print("{}", sim::table_line(columns, r));
    if (snapshots) snapshots->see(r.cycle, run.simulation->state());
  };
  if (o.resume.empty()) print_record(run.summary.records.front());
  // Ctrl-C (or SIGTERM) stops the run between cycles; the checkpoint, if any,
  // is then written whole, and no other output.
  g_interrupted = 0;
  const auto previous_int = std::signal(SIGINT, on_native_interrupt);
  const auto previous_term = std::signal(SIGTERM, on_native_interrupt);
  const auto between_cycles = [&] {
    const int done = static_cast<int>(run.summary.records.size()) - 1;
    if (!o.checkpoint.empty() && (g_interrupted || done % o.checkpoint_every == 0)) sim::save_checkpoint(o.checkpoint, run);
    return g_interrupted == 0;
  };
  try {
    if (o.plan) {
      std::string names;
      for (const auto& n : run.simulation->stage_names()) names += (names.empty() ? "" : " > ") + n;
      fmt::print("plan: {}\n", names.empty() ? "(fixed sequence)" : names);
    }
    sim::continue_run(*run.simulation, run.summary, run.cycles, print_record, between_cycles);
  } catch (const InputError& e) {
    say_error(fmt::format("{}\n", e.what()));
    exit_with(kExitBadInput);
  } catch (const std::system_error& e) {  // the threads of modern mode could not be made
    say_error(fmt::format("maniac native: cannot start the run's threads: {} (expected fewer --threads, or more memory)\n",
                          e.what()));
    exit_with(kExitBadInput);
  } catch (const std::runtime_error& e) {  // a checkpoint that cannot be written
    say_error(fmt::format("maniac native: {}\n", e.what()));
    exit_with(kExitBadInput);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const sim::RunSummary& summary = run.summary;
  const int last_cycle = summary.records.empty() ? 0 : summary.records.back().cycle;
  if (g_interrupted) {
    say_error(fmt::format("{}: interrupted after cycle {}{}\n", scene.name, last_cycle,
                          o.checkpoint.empty() ? "" : fmt::format("; go on with --resume {}", o.checkpoint)));
    exit_with(kExitInterrupted);
  }
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  try {
    std::string csv = sim::csv_header(columns), jsonl;
    for (const sim::Record& r : summary.records) {
      csv += sim::csv_line(columns, r);
      jsonl += sim::json_line(columns, r);
    }
    // All of them or, when one cannot be written, none.
    outputs.put(o.csv, std::move(csv));
    outputs.put(o.jsonl, std::move(jsonl));
    if (snapshots) snapshots->finish();  // the last cycle too (a failed run's last valid one)
    if (!o.save_state.empty() && !summary.failed) outputs.put(o.save_state, sim::format_checkpoint(run));
    outputs.commit();
  } catch (const std::exception& e) {
    say_error(fmt::format("maniac native: {}\n", e.what()));
    exit_with(kExitBadInput);
  }
  say_error(fmt::format("{}: {} cycles in {:.3f} s\n", scene.name, last_cycle, seconds));
  if (!summary.stopped.empty()) {
    say_error(fmt::format("stopped: {}\n", summary.stopped));
    if (summary.failed) exit_with(3);
  }
}

}  // namespace

void register_sim_commands(CLI::App& app) {
  auto opts = std::make_shared<NativeOptions>();
  CLI::App* native = app.add_subcommand("native", "Run a scene with the native reference (neighbour or Jacobian method)");
  native->add_option("--scene", opts->scene, "Scene file, or the name of one in sim/scenes");
  sim::add_set_option(native, opts->sets);
  native->add_option("--cycles", opts->cycles, "Cycles to run (default: the scene's)")->check(CLI::Range(0, 10000000));
  native->add_option("--precision", opts->precision, "Override the scene's precision")
      ->check(CLI::IsMember({"double", "fixed40", "modern"}));
  native->add_option("-j,--threads", opts->threads, "Threads for modern mode (default: the scene's)")->check(CLI::Range(1, 256));
  native->add_option("--csv", opts->csv, "Write the per-cycle diagnostics as CSV");
  native->add_option("--jsonl", opts->jsonl, "Write the per-cycle diagnostics as JSON lines");
  native->add_option("--checkpoint", opts->checkpoint, "Save the run here every --checkpoint-every cycles (maniac-native 1)");
  native->add_option("--checkpoint-every", opts->checkpoint_every, "Cycles between checkpoints")->check(CLI::Range(1, 10000000));
  native->add_option("--resume", opts->resume, "Go on from a checkpoint (--cycles: the whole run's, default as saved)");
  native->add_option("--save-state", opts->save_state, "Save the run when it ends, as a checkpoint");
  sim::add_snapshot_options(native, opts->snapshots, opts->snapshot_every, 10000000,
                            "Write every point's position and velocity to DIR every --snapshot-every cycles and at the end: "
                            "DIR/SCENE.csv (all snapshots, a cycle column), DIR/SCENE_CCCCCC.vtp and DIR/SCENE.pvd (ParaView)");
  native->add_flag("-q,--quiet", opts->quiet, "Do not print the per-cycle table");
  native->add_flag("--plan", opts->plan, "Print the stages the scene's stepping plan runs");
  native->footer("Example: maniac native --scene problem1 --set time.dt=0.03125 --snapshots snap --snapshot-every 10 -q");
  native->callback([opts] { run_native(*opts); });

  sim::register_compare_command(app);
  sim::register_scene_command(app);
}

}  // namespace maniac
