#include "sim/surface.hpp"

namespace maniac::sim {

bool on_free_surface(const Geometry& g, const State& s, const SiteLists& chosen, int i) {
  bool below = false, above = false, left = false, right = false;
  const std::int32_t* eight = chosen.of(i);
  const double xi = s.x[static_cast<std::size_t>(i)], yi = s.y[static_cast<std::size_t>(i)];
  for (int k = 0; k < chosen.width; ++k) {
    if (eight[k] < 0) continue;  // an empty place (fewer sites than places)
    double dx = site_x(g, s, eight[k]) - xi, dy = site_y(g, s, eight[k]) - yi;
    if (g.periodic_x) dx = wrap_difference(dx, g.period_x);
    if (g.periodic_y) dy = wrap_difference(dy, g.period_y);
    below = below || dy < 0, above = above || dy > 0;
    left = left || dx < 0, right = right || dx > 0;
  }
  return !(below && above && left && right);
}

void counted_points(const Scene& scene, const Geometry& g, const State& s, const SiteLists& chosen, std::vector<char>& counted) {
  counted.assign(s.size(), 1);
  if (scene.free_surface == FreeSurface::None) return;
  for (std::size_t i = 0; i < s.size(); ++i) counted[i] = on_free_surface(g, s, chosen, static_cast<int>(i)) ? 0 : 1;
}

}  // namespace maniac::sim
