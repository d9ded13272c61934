#include "sim/accuracy/overrides.hpp"

namespace maniac::accuracy {

// The scene reader's own --set (sim/scene.hpp, docs/scenes.md).
sim::Scene load_scene_with(const std::string& scene, const std::vector<std::string>& overrides) {
  return sim::load_scene(sim::resolve_scene_path(scene), overrides);
}

}  // namespace maniac::accuracy
