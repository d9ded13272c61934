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

TEST(Symmetry, OneLastPlaceOffTheAxisGrows) {
  Scene s = scene("problem1");
  const Lattice lat = make_lattice(s);
  s.shifts.push_back({0, last_place(s, lat.state.x[0]), 0.0, 0.0, 0.0, 0});
  const Asymmetry a = asymmetry(s, "perturbed", 100);
  EXPECT_GT(a.largest[0], 0.0);
  EXPECT_GT(a.largest[100], 100 * a.largest[0]);
}

}  // namespace
}  // namespace maniac::sim::stability
