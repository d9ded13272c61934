// Which points are "on the boundary of the gas (with the vacuum)", for the
// readings of LA-1557's special treatment of them (Scene::free_surface).
// A point is on the free surface when the eight it chose this cycle (wall
// images included, as the search saw them) leave one of the four half-planes
// about it empty: none lies below it, or none above, or none to its left, or
// none to its right. On the machine that is sign tests of the eight dX, dY the
// search has already formed: no multiplication, no new order. A point beside
// a mirror wall has the wall's images on that side, so only the gas/vacuum
// boundary counts; beside a reflecting wall (no images) the wall's points
// count too, which is the report's other group, "points which adjoin the walls".
#pragma once

#include <vector>

#include "sim/geometry.hpp"
#include "sim/neighbours.hpp"
#include "sim/state.hpp"

namespace maniac::sim {

bool on_free_surface(const Geometry& g, const State& s, const SiteLists& chosen, int i);

// counted[i] = 1 when E1 and E2 count point i under the scene's reading (all
// points with free_surface = none; the points off the surface with excluded).
void counted_points(const Scene& scene, const Geometry& g, const State& s, const SiteLists& chosen, std::vector<char>& counted);

}  // namespace maniac::sim
