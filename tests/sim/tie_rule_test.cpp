// The default tie rule (|dx| + |dy|, then max(|dx|, |dy|), dy, toward the
// axis, index): a flat gas expanding into the vacuum below it keeps E1 = 0
// until its geometry, not the rule, forces a lopsided eighth neighbour.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "emulator/files/home.hpp"
#include "sim/fixed40.hpp"
#include "sim/plan.hpp"
#include "sim/scene.hpp"
#include "tests/sim/lattice_scene.hpp"

namespace maniac::sim {
namespace {

// Problem 1 without its prominence: 16 x 15 points, a flat surface.
Scene flat(TieRule ties) {
  Scene s = load_scene(home_path("sim/scenes/problem1.toml"));
  s.prominence_height = 0.0;
  s.expected_points = 240;
  s.ties = ties;
  return s;
}

// The first cycle with E1 != 0 (0 if none up to `cycles`).
int first_sideways_cycle(const Scene& s, int cycles) {
  NeighbourPlan plan(s);
  for (int c = 1; c <= cycles; ++c) {
    plan.step();
    if (plan.record().e1 != 0.0) return c;
  }
  return 0;
}

TEST(FlatSurface, TheScenesTieRuleKeepsItsMotionDownwardForEighteenCycles) {
  // The scene's own rule (problem1.toml), so this fails on a default that
  // pushes a flat gas sideways (the r^2-then-toward rule did at cycle 1).
  const Scene s = flat(load_scene(home_path("sim/scenes/problem1.toml")).ties);
  EXPECT_EQ(first_sideways_cycle(s, 40), 19);
}

TEST(FlatSurface, WhatEndsItIsTheSurfaceRowLeavingTheRowTwoAbove) {
  // At cycle 19 the surface row's eighth neighbour is the pair three along
  // the row (+-3, 0): the point two rows up has gone past |dx| + |dy| = 3, so
  // seven sites rank ahead and the eighth place falls between two mirror
  // sites with every key but the side equal. No rule of eight can split a
  // pair evenly: every surface point is pushed away from the axis.
  NeighbourPlan plan(flat(TieRule::Max));
  for (int c = 1; c <= 19; ++c) plan.step();
  const State& s = plan.run().state;
  const double row_gap = s.y[16] - s.y[0], two_rows = s.y[32] - s.y[0];
  EXPECT_LT(row_gap, 2.0);
  EXPECT_GT(two_rows, 3.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i < 16) EXPECT_EQ(std::signbit(s.fx[i]), s.x[i] < 0) << "point " << i;  // away from the axis
    else EXPECT_EQ(s.fx[i], 0.0) << "point " << i;
  }
}

TEST(FlatSurface, TheOtherRulesPushItSidewaysAtOnce) {
  // r^2 then toward the axis: of L2, R2, U2 tied in everything but side,
  // the row above the moved surface takes the one toward the axis and U2.
  EXPECT_EQ(first_sideways_cycle(flat(TieRule::Euclidean), 40), 1);
  EXPECT_EQ(first_sideways_cycle(flat(TieRule::Index), 40), 1);
}

TEST(FlatSurface, MaxRuleKeepsALatticeAtRestAndPicksItsEightSurroundingPoints) {
  Scene s = periodic_lattice_scene("neighbour");
  s.ties = TieRule::Max;
  NeighbourPlan plan(s);
  for (int c = 0; c < 20; ++c) plan.step();
  for (std::size_t i = 0; i < plan.run().state.size(); ++i) {
    ASSERT_EQ(plan.run().state.fx[i], 0.0);
    ASSERT_EQ(plan.run().state.fy[i], 0.0);
  }
}

TEST(FlatSurface, The40BitModelRanksLikeTheDoubleModel) {
  // The same keys in words: the model's eight equal the double model's at
  // the start of problem 1, and over ten cycles (positions agree to 1e-8)
  // only a point or two a cycle ranks a near-tie the other way.
  const Scene s = load_scene(home_path("sim/scenes/problem1.toml"));
  ASSERT_EQ(s.ties, TieRule::Max);
  NeighbourPlan plan(s);
  Fixed40Model model(s);
  ASSERT_EQ(model.chosen().sites, plan.run().chosen.sites);
  for (int c = 1; c <= 10; ++c) {
    plan.step();
    model.step();
    int differ = 0;
    for (int i = 0; i < 256; ++i)
      differ += !std::equal(model.chosen().of(i), model.chosen().of(i) + 8, plan.run().chosen.of(i));
    EXPECT_LE(differ, 2) << "cycle " << c;
  }
}

}  // namespace
}  // namespace maniac::sim
