// The known-answer scene of both methods' lattice checks: a perfect 16 x 16
// lattice (spacing 1, 256 points) filling a periodic box, at rest. The text
// is tests/sim/periodic_lattice.toml, which the fault catalogue reads too.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/scene.hpp"

namespace maniac::sim {

// method: "neighbour" or "jacobian" (it sets the default diagnostics, so it is
// part of the text rather than set afterwards).
inline Scene periodic_lattice_scene(const std::string& method) {
  const std::string file = std::string(MANIAC_TEST_DATA) + "/periodic_lattice.toml";
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file);
  std::ostringstream text;
  text << "method = \"" << method << "\"\n" << in.rdbuf();
  return parse_scene(text.str(), "lattice.toml");
}

}  // namespace maniac::sim
