// What the report's picture of a run draws around its points, in the words of
// the program and its scene: the region and how each of its sides behaves,
// the gas's outline at the start, the points' size and what their colour
// means. The drawing (sim/report/gas.cpp) reads this alone, so it holds no
// knowledge of any one method.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace maniac::sim {

struct PictureFrame {
  double left = -8, right = 8, bottom = -17.5, top = 14.5;  // the region drawn, in the scene's lengths
  std::string units = "lattice spacings";
  double spacing = 1;  // the starting lattice's spacing in those lengths: the picture draws it at a fixed size while the region fits
  Walls sides;  // mirror, reflect: a wall (solid); open: none (dashed); periodic: joined to the opposite side (dotted)
  std::vector<std::array<double, 2>> outline;  // the gas at cycle 0, a polyline (empty: none drawn)
  std::string outline_is;                      // its legend, e.g. "gas at cycle 0 (surface and prominence)"
  double radius = 0;     // a point's drawn radius in the scene's lengths (0: a dot sized to the picture)
  bool by_speed = true;  // coloured by speed on one scale for the row; false: one colour (the state carries no velocity)
  std::string colour_is = "each point coloured by its speed, on one scale for the row";  // for the caption
  std::string point_is;  // the legend of a one-colour point, e.g. "disk, drawn to its diameter"
  std::vector<double> x_ticks, y_ticks;

  // A sentence for the caption: what the sides, the outline and the colour mean.
  std::string key() const;
};

// The frame of a scene in a vessel (the neighbour and Jacobian methods): the
// vessel with the scene's walls, the surface with its triangular prominence.
PictureFrame vessel_frame(const Scene& scene);

// How a side is drawn and said ("mirror wall", "open", ...).
const char* side_name(WallModel w);

}  // namespace maniac::sim
