// A run's configuration is a scene file plus overrides, each `section.key=value`
// with the value in TOML (`time.dt=0.03125`, `neighbours.metric="euclidean"`,
// `force.gravity=[0.0,-0.5]`), so that every job of a sweep is a command line.
#pragma once

#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace maniac::accuracy {

// Loads the scene (a path or a name in sim/scenes) and applies the overrides in
// order. A bad override is an InputError naming the override; a value the scene
// reader refuses names the key and "(with overrides)".
sim::Scene load_scene_with(const std::string& scene, const std::vector<std::string>& overrides);

}  // namespace maniac::accuracy
