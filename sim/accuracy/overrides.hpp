// A run's configuration is a scene file plus overrides, each `section.key=value`
// with the value in TOML (`time.dt=0.03125`, `neighbours.metric="euclidean"`,
// `force.gravity=[0.0,-0.5]`), so that every job of a sweep is a command line.
#pragma once

#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace maniac::accuracy {

// Loads the scene (a path or a name in sim/scenes) with the overrides, as
// every command's --set does (sim/scene.hpp): a bad override or a value the
// scene reader refuses is an InputError naming the --set and the key.
sim::Scene load_scene_with(const std::string& scene, const std::vector<std::string>& overrides);

}  // namespace maniac::accuracy
