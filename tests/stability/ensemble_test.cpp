// Sensitivity and symmetry.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/stability/ensemble.hpp"
#include "sim/state.hpp"
#include "support.hpp"

namespace maniac::sim::stability {
namespace {

using testing::scene;

TEST(Sensitivity, OneLastPlaceGrowsButLeavesTheRatioAtCycle36Alone) {
  const Ensemble e = sensitivity(scene("problem1"), 3, 100, 2, 1953);
  ASSERT_EQ(e.separation.size(), 101u);
  EXPECT_TRUE(e.stops.empty());
  EXPECT_GT(e.separation[100], 100 * e.separation[1]);  // it grows
  EXPECT_LT(e.spread[36], 1e-6 * std::fabs(e.ratio[36]));  // and the ratio does not see it yet
}

TEST(Symmetry, DoubleStaysMirrorExact) {
  const Asymmetry a = asymmetry(scene("problem1"), "double", 100);
  ASSERT_EQ(a.largest.size(), 101u);
  for (double v : a.largest) EXPECT_EQ(v, 0.0);
}

TEST(Symmetry, Fixed40AsymmetryIsBoundedOverTheReportsCycles) {
  Scene s = scene("problem1");
  s.precision = Precision::Fixed40;
  const Asymmetry a = asymmetry(s, "40-bit", 100);
  ASSERT_EQ(a.largest.size(), 101u);
  EXPECT_GT(a.largest[100], 0.0);
  EXPECT_LT(a.largest[100], 1e-4);
}

// Point `i` of problem 1 moved by one last place in x, for `cycles` cycles.
Asymmetry nudged(int i, int cycles) {
  Scene s = scene("problem1");
  const Lattice lat = make_lattice(s);
  s.shifts.push_back({i, last_place(s, lat.state.x[static_cast<std::size_t>(i)]), 0.0, 0.0, 0.0, 0});
  return asymmetry(s, "nudged", cycles);
}

TEST(Symmetry, OneLastPlaceAtTheSideWallGrows) {
  const Asymmetry a = nudged(16, 100);  // the left end of the surface row, x = -7.5
  EXPECT_GT(a.largest[0], 0.0);
  EXPECT_GT(a.largest[100], 10 * a.largest[0]);
}

TEST(Symmetry, OneLastPlaceAtTheApexIsRoundedAway) {
  // At x = -0.5 a last place (2^-54) is below the rounding of the
  // differences x_j - x_i near 1, so no force sees it, and the first drift
  // rounds it off: the run is mirror-exact again.
  const Asymmetry a = nudged(0, 20);
  EXPECT_GT(a.largest[0], 0.0);
  EXPECT_EQ(a.largest[20], 0.0);
}

}  // namespace
}  // namespace maniac::sim::stability
