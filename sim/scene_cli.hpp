// The command line's side of scenes: `--set KEY=VALUE` and `--snapshots DIR`
// for every command that runs a scene, and `maniac scene` (the reference, the
// built-in scenes, and a scene's every value after its overrides).
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace maniac::sim {

// Adds `--set KEY=VALUE` (repeatable) to a command that takes --scene.
void add_set_option(CLI::App* cmd, std::vector<std::string>& sets);

// Adds `--snapshots DIR` (`files` says what the command writes there, every
// --snapshot-every cycles and at the end) and `--snapshot-every N`, 1..most.
void add_snapshot_options(CLI::App* cmd, std::string& dir, int& every, int most, const std::string& files);

void register_scene_command(CLI::App& app);

}  // namespace maniac::sim
