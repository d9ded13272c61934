// gas.shift, the key the stress scenes move points with: it moves and
// kicks the named points, and a bad entry is a located error.
#include <gtest/gtest.h>

#include "emulator/files/input_error.hpp"
#include "sim/state.hpp"
#include "support.hpp"

namespace maniac::sim::stability {
namespace {

std::string error_of(const std::string& text) {
  try {
    make_lattice(parse_scene(text, "bad.toml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneShift, MovesAndKicksTheNamedPoints) {
  const Scene s = testing::scene("stress-coincident");
  const Lattice lat = make_lattice(s);
  EXPECT_DOUBLE_EQ(lat.state.x[6] - lat.state.x[5], 0.2);
  EXPECT_EQ(lat.state.vx[5], 3.5);
  EXPECT_EQ(lat.state.vx[6], -3.5);
  EXPECT_EQ(lat.state.vx[4], 0.0);
}

TEST(SceneShift, BadEntriesAreLocatedErrors) {
  const std::string head = "[gas]\nprominence_height = 0.0\npoints = 0\n";
  EXPECT_NE(error_of(head + "shift = [[1, 0.5]]\n").find("bad.toml:4"), std::string::npos);
  EXPECT_NE(error_of(head + "shift = [[1.5, 0.5, 0.0]]\n").find("[point, dx, dy]"), std::string::npos);
  EXPECT_NE(error_of(head + "shift = 3\n").find("not an array"), std::string::npos);
  EXPECT_NE(error_of(head + "shift = [[100000, 0.5, 0.0]]\n").find("names point 100000"), std::string::npos);
  EXPECT_EQ(error_of(head + "shift = [[1, 0.5, 0.0, 1.0, 2.0]]\n"), "");
}

}  // namespace
}  // namespace maniac::sim::stability
