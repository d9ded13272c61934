// Checkpoints of a native run ("maniac-native 1", docs/reliability.md): the
// scene itself, the run's settings, every value the simulation carries from
// one cycle to the next (doubles as their raw bits, so a resumed run goes on
// bit for bit), and the records so far, closed by a checksum of all of it.
// Written atomically; a file that is truncated, damaged or does not fit its
// scene is rejected whole, with a located message, before anything is used.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/diagnostics.hpp"
#include "sim/scene.hpp"
#include "sim/simulation.hpp"

namespace maniac::sim {

// A native run that can be saved between cycles and taken up again.
struct NativeRun {
  std::string scene_text;  // the scene file as read (with any --set in it), so a checkpoint needs nothing else
  Scene scene;             // as parsed, with the command line's overrides applied
  std::string precision;   // the --precision override, or empty
  int threads = 0;         // the --threads override, or 0
  int cycles = 0;          // the whole run's cycles
  std::unique_ptr<Simulation> simulation;
  RunSummary summary;  // the records from cycle 0 to the current cycle
};

// Applies the overrides to a freshly parsed scene (InputError if they do not fit it).
void apply_overrides(Scene& scene, const std::string& precision, int threads);

// A new run from a scene file's text and the command line's --set overrides;
// the simulation at cycle 0, its record kept.
NativeRun start_native_run(const std::string& scene_file, std::string scene_text, const std::string& precision, int threads,
                           int cycles, const std::vector<std::string>& sets = {});

std::string format_checkpoint(const NativeRun& run);
// Throws InputError (file, line, what was expected) for any fault in the file.
NativeRun parse_checkpoint(const std::string& file_name, const std::string& contents);

void save_checkpoint(const std::string& path, const NativeRun& run);  // atomic
NativeRun load_checkpoint(const std::string& path);

}  // namespace maniac::sim
