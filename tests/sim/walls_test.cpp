// Walls against gravity and the floor: where problem 2 = problem 1 + g t^2/2
// must hold, and when the floor first acts (docs/method.md, "Vessel").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "emulator/files/home.hpp"
#include "sim/plan.hpp"
#include "sim/scene.hpp"

namespace maniac::sim {
namespace {

Scene problem1() { return load_scene(home_path("sim/scenes/problem1.toml")); }

// The largest gap between problem 2 and problem 1 shifted by g t^2 / 2 over
// `cycles`, and the first cycle it passes `tolerance` (0: never).
struct Departure {
  double worst = 0;
  int first = 0;
};
Departure depart(Scene one, int cycles, double tolerance) {
  Scene two = one;
  two.gravity_y = -0.5;
  NeighbourPlan p1(one), p2(two);
  Departure d;
  for (int c = 1; c <= cycles; ++c) {
    p1.step();
    p2.step();
    const State &a = p1.run().state, &b = p2.run().state;
    const double t = p1.run().time, drop = 0.5 * two.gravity_y * t * t, fall = two.gravity_y * t;
    double w = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      w = std::max({w, std::fabs(b.x[i] - a.x[i]), std::fabs(b.y[i] - (a.y[i] + drop)), std::fabs(b.vx[i] - a.vx[i]),
                    std::fabs(b.vy[i] - (a.vy[i] + fall))});
    d.worst = std::max(d.worst, w);
    if (w > tolerance && d.first == 0) d.first = c;
  }
  return d;
}

TEST(Gravity, IsAShiftWhateverTheSideWallsWithNoFloorOrLid) {
  // Walls along g (mirror, reflecting, open, periodic) act on x only: the
  // identity holds to rounding for the whole run, velocities included.
  for (WallModel side : {WallModel::Mirror, WallModel::Reflect, WallModel::Open, WallModel::Periodic}) {
    Scene s = problem1();
    s.walls = {side, side, WallModel::Open, WallModel::Open};
    const Departure d = depart(s, 100, 1e-9);
    EXPECT_EQ(d.first, 0) << "side walls " << static_cast<int>(side) << ": largest gap " << d.worst;
  }
}

TEST(Gravity, AFloorBreaksTheShiftOnlyWhenTheFallingGasReachesIt) {
  // Problem 2's gas falls g t^2/2 = 6.25 more by t = 5: its leading points
  // reach the floor's backstop sooner than problem 1's (cycle 57, below).
  Scene s = problem1();
  s.walls.top = WallModel::Open;
  const Departure d = depart(s, 100, 1e-9);
  EXPECT_GT(d.first, 30);
  EXPECT_LE(d.first, 57);
  Scene no_floor = s;
  no_floor.walls.bottom = WallModel::Open;
  NeighbourPlan with(s), without(no_floor);
  // Before that cycle the floor is absent from every list: the runs agree bit for bit.
  for (int c = 1; c < d.first; ++c) {
    with.step();
    without.step();
  }
  EXPECT_EQ(with.run().state.y, without.run().state.y);
}

// The largest |vy2 - (vy1 + g t)| after `cycles`, with a lid and no floor.
double lid_gap(WallNeighbours treatment, int cycles) {
  Scene one = problem1();
  one.walls.bottom = WallModel::Open;
  one.walls.neighbours = treatment;
  Scene two = one;
  two.gravity_y = -0.5;
  NeighbourPlan p1(one), p2(two);
  for (int c = 0; c < cycles; ++c) {
    p1.step();
    p2.step();
  }
  double w = 0;
  for (std::size_t i = 0; i < p1.run().state.size(); ++i)
    w = std::max(w, std::fabs(p2.run().state.vy[i] - (p1.run().state.vy[i] + two.gravity_y * p1.run().time)));
  return w;
}

TEST(Gravity, ALidSearchedLikeTheGasPushesTheTopRowAtOnce) {
  // The gas falls 0.001 from the lid in one cycle; its images rise as much,
  // so the top row's image diagonals (|dx| + |dy| = 2.002) lose to the gas's
  // sites at exactly 2: a force jump of 1.5 (three times g), 0.047 in vy.
  EXPECT_GT(lid_gap(WallNeighbours::Searched, 1), 0.04);
  // Kept wall images: only the lid's weakening push, a/(1 + 2 * 0.001).
  EXPECT_LT(lid_gap(WallNeighbours::Kept, 1), 1e-4);
  // But that genuine strain, 1e-6 by cycle 2, is above the ranking quantum:
  // the next row's ties part as the metric's do anywhere (docs/method.md).
  EXPECT_GT(lid_gap(WallNeighbours::Kept, 2), 0.04);
}

TEST(Floor, ActsOnProblem1FromCycle57) {
  // docs/method.md: the vacuum is 17 deep against 15 rows of gas; the
  // expansion has no front (alpha = 1 is isothermal), so its leading points
  // reach the floor at cycle 57, where its backstop first reflects them.
  Scene open = problem1();
  open.walls.bottom = WallModel::Open;
  NeighbourPlan with(problem1()), without(open);
  int first = 0;
  for (int c = 1; c <= 100 && first == 0; ++c) {
    with.step();
    without.step();
    if (with.run().state.y != without.run().state.y || with.run().state.vy != without.run().state.vy) first = c;
  }
  EXPECT_EQ(first, 57);
  EXPECT_GT(with.run().bounces, 0);  // the backstop, not the floor's images, acts first
}

}  // namespace
}  // namespace maniac::sim
