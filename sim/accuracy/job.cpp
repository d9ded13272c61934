#include "sim/accuracy/job.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "sim/accuracy/overrides.hpp"
#include "sim/accuracy/reference.hpp"
#include "sim/accuracy/runner.hpp"

namespace maniac::accuracy {

namespace {

const char* precision_name(sim::Precision p) {
  switch (p) {
    case sim::Precision::Double: return "double";
    case sim::Precision::Fixed40: return "fixed40";
    case sim::Precision::Modern: return "modern";
  }
  return "?";
}

}  // namespace

std::vector<std::string> reference_overrides(const JobOptions& o, bool modern) {
  std::vector<std::string> rule;
  for (const auto& s : o.set) {
    if (s.rfind("time.", 0) == 0 || s.rfind("run.", 0) == 0 || s.rfind("diagnostics.", 0) == 0) continue;
    // Modern mode chooses the exact eight every cycle from a cell list: it has
    // no candidates and never refreshes them (sim/plan.cpp), so these keys do
    // not change its run; kept, they would make one reference several (each
    // computed and listed apart).
    if (modern && (s.rfind("neighbours.refresh", 0) == 0 || s.rfind("neighbours.candidates", 0) == 0)) continue;
    rule.push_back(s);
  }
  // Modern mode has no candidates, so the scene's candidate-miss diagnostic
  // would be refused; the runner records the energy alone anyway.
  if (modern) rule.insert(rule.end(), {"run.precision=\"modern\"", "diagnostics.record=[\"energy\"]"});
  return rule;
}

Result run_accuracy_job(const JobOptions& o, const std::string& out) {
  const sim::Scene base = load_scene_with(o.scene, {});
  const sim::Scene scene = load_scene_with(o.scene, o.set);
  const Engine engine = o.engine == "emulated" ? Engine::Emulated : Engine::Native;
  Grid grid;
  grid.base_dt = base.dt;
  grid.base_cycles = base.cycles;
  grid.time_scale = o.time_scale;
  grid.positions = o.positions;

  Result r;
  r.text["label"] = o.label;
  r.text["family"] = o.family;
  r.text["scene"] = o.scene;
  std::string set;
  for (const auto& s : o.set) set += (set.empty() ? "" : " ") + s;
  r.text["set"] = set;
  r.text["engine"] = o.engine;
  r.text["precision"] = engine == Engine::Emulated ? "fixed40" : precision_name(scene.precision);
  r.text["reference"] = o.reference;

  int repeats = 0;
  const Trajectory run = run_timed(scene, engine, grid, o.min_seconds, o.max_repeats, &repeats);
  r.text["stopped"] = run.stopped;
  r.number["points"] = run.points;
  r.number["dt"] = scene.dt;
  r.number["steps"] = run.steps;
  r.number["time_scale"] = o.time_scale;
  r.number["seconds"] = run.cpu_seconds;
  r.number["repeats"] = repeats;
  for (const auto& [k, v] : values_at(run, o.at)) r.number["v_" + k] = v;

  if (o.reference != "none") {
    const bool modern = o.reference == "exact" || (scene.precision == sim::Precision::Modern && engine == Engine::Native);
    const std::vector<std::string> rule = reference_overrides(o, modern);
    sim::Scene ref_scene = load_scene_with(o.scene, rule);
    std::string key = sim::resolve_scene_path(o.scene);
    for (const auto& s : rule) key += " " + s;
    r.text["reference_rule"] = key;
    const std::string dir = !o.ref_dir.empty() ? o.ref_dir : (std::filesystem::path(out).parent_path() / "ref").string();
    const Reference ref = reference_for(ref_scene, grid, key, dir);
    for (const auto& [k, v] : errors_against(run, ref.fine, o.at)) r.number["e_" + k] = v;
    for (const auto& [k, rich] : richardson(ref, o.at)) {
      r.number["r_" + k] = rich.d2;
      r.number["p_" + k] = rich.order;
    }
    const auto own = errors_against(ref.fine, ref.finer, o.at);
    if (own.count("divergence")) r.number["ref_divergence"] = own.at("divergence");
  }
  return r;
}

}  // namespace maniac::accuracy
