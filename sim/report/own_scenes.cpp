#include "sim/report/own_scenes.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>

#include "emulator/files/input_error.hpp"
#include "sim/simulation.hpp"

namespace maniac::report {

using namespace maniac::sim;

namespace {

// The complaint without its file and line (the report names the scene, and keeps no absolute path).
std::string without_place(const InputError& e) {
  const std::string what = e.what();
  const std::size_t at = what.find("error: ");
  return at == std::string::npos ? what : what.substr(at + 7);
}

std::string precision_name(Precision p) {
  return p == Precision::Fixed40 ? "the 40-bit model" : p == Precision::Modern ? "modern mode, double precision" : "double precision";
}

}  // namespace

std::vector<OwnScene> own_scene_runs(const ReportOptions& o, const std::vector<std::string>& profiles, const std::vector<int>& snapshot_cycles,
                                     std::vector<RunRequest>& work) {
  if (!o.sets.empty() && o.scenes.empty())
    throw InputError({"--set", 0, 0}, "--set without --scene", "--scene FILE for the overrides to apply to");
  std::vector<OwnScene> out;
  for (const std::string& file : o.scenes) {
    OwnScene own{load_scene(resolve_scene_path(file), o.sets), file, "", false};
    const Scene& scene = own.scene;
    for (const RunRequest& q : work)
      if (std::filesystem::path(q.scene).stem() == scene.name)
        throw InputError({scene.file, 0, 0}, fmt::format("a second scene named '{}' in the report", scene.name), "--set name=ANOTHER");
    for (const OwnScene& other : out)
      if (other.scene.name == scene.name)
        throw InputError({scene.file, 0, 0}, fmt::format("a second scene named '{}' in the report", scene.name), "--set name=ANOTHER");
    std::vector<std::string> ran, refused;
    for (const HistoricalProgram* program : programs_of(scene.method)) {
      try {
        program->check(scene);
      } catch (const InputError& e) {
        refused.push_back(fmt::format("the {} refuses it: {}", program->info().title, without_place(e)));
        continue;
      }
      ran.push_back(program->info().title);
      for (const std::string& p : profiles) {
        RunRequest q;
        q.program = program->info().name;
        q.scene = resolve_scene_path(file);
        q.sets = o.sets;
        q.profile = p;
        q.cycles = o.cycles;
        if (p == profiles.front()) q.snapshot_cycles = snapshot_cycles;
        work.push_back(q);
      }
    }
    own.native = ran.empty();
    own.note = fmt::format("`{}` ({}{}): ", scene.name, file, o.sets.empty() ? "" : fmt::format(", with --set {}", fmt::join(o.sets, " --set ")));
    own.note += own.native ? fmt::format("no historical program runs it, so it has no rows in the tables; its picture is the native "
                                         "reference's ({})", precision_name(scene.precision))
                           : fmt::format("run by the {}", fmt::join(ran, " and the "));
    if (!refused.empty()) own.note += "; " + fmt::format("{}", fmt::join(refused, "; "));
    out.push_back(std::move(own));
  }
  return out;
}

std::vector<Snapshot> native_snapshots(OwnScene& own, int cycles, const std::vector<int>& snapshot_cycles, SnapshotSeries* series) {
  std::unique_ptr<Simulation> sim;
  try {
    sim = make_simulation(own.scene);
  } catch (const InputError& e) {
    own.note += fmt::format("; nor does the native reference: {}", without_place(e));
    return {};
  }
  const auto wanted = [&](int c) { return std::find(snapshot_cycles.begin(), snapshot_cycles.end(), c) != snapshot_cycles.end(); };
  std::vector<Snapshot> out;
  State state = sim->state();
  int c = 0;
  for (;; ++c) {
    if (wanted(c)) out.push_back({c, state, ""});
    if (series) series->see(c, state);
    if (c == cycles) break;
    sim->step();
    if (sim->failed()) {  // no valid state for this cycle: the last whole one is drawn
      if (out.empty() || out.back().cycle != c) out.push_back({c, state, "the last whole cycle"});
      own.note += fmt::format(" (it failed in cycle {}: {})", c + 1, sim->stopped());
      break;
    }
    state = sim->state();
    if (!sim->stopped().empty()) {
      ++c;
      if (series) series->see(c, state);
      out.push_back({c, state, fmt::format("the run stopped: {}", sim->stopped())});
      own.note += fmt::format(" (it stopped at cycle {}: {})", c, sim->stopped());
      break;
    }
  }
  return out;
}

}  // namespace maniac::report
