// The command line's side of scenes: `--set KEY=VALUE` for every command that
// takes a scene, and `maniac scene` (the reference, the built-in scenes, and
// a scene's every value after its overrides).
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace maniac::sim {

// Adds `--set KEY=VALUE` (repeatable) to a command that takes --scene.
void add_set_option(CLI::App* cmd, std::vector<std::string>& sets);

void register_scene_command(CLI::App& app);

}  // namespace maniac::sim
