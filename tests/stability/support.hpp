// The scenes the stability tests run, from sim/scenes.
#pragma once

#include <string>

#include "sim/scene.hpp"

namespace maniac::sim::stability::testing {

inline Scene scene(const std::string& name) {
  return load_scene(std::string(MANIAC_TEST_DATA) + "/../../sim/scenes/" + name + ".toml");
}

}  // namespace maniac::sim::stability::testing
