// The known-answer scene of both methods' lattice checks: a perfect 16 x 16
// lattice (spacing 1, 256 points) filling a periodic box, at rest.
#pragma once

#include <string>

#include "sim/scene.hpp"

namespace maniac::sim {

// method: "neighbour" or "jacobian" (it sets the default diagnostics, so it is
// part of the text rather than set afterwards).
inline Scene periodic_lattice_scene(const std::string& method) {
  return parse_scene("method = \"" + method + R"("
[vessel]
left = -8.0
right = 8.0
bottom = -8.0
top = 8.0
[walls]
left = "periodic"
right = "periodic"
bottom = "periodic"
top = "periodic"
[gas]
surface = -8.0
top = 8.0
prominence_height = 0.0
points = 256
)",
                     "lattice.toml");
}

}  // namespace maniac::sim
