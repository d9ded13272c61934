// E1 and E2 split into the centre-of-mass motion and the rest, and the
// momentum the one-sided forces make per cycle (docs/method.md, "Forces").
#include <gtest/gtest.h>

#include <cmath>

#include "emulator/files/home.hpp"
#include "sim/plan.hpp"
#include "sim/scene.hpp"

namespace maniac::sim {
namespace {

Scene problem1(ForceVariant v) {
  Scene s = load_scene(home_path("sim/scenes/problem1.toml"));
  s.variant = v;
  s.walls = {WallModel::Open, WallModel::Open, WallModel::Open, WallModel::Open};
  return s;
}

TEST(Momentum, OneSidedForcesMakeMomentumAndTheSymmetrisedDoNot) {
  NeighbourPlan one(problem1(ForceVariant::OneSided)), both(problem1(ForceVariant::Either));
  double worst_symmetric = 0, total_one_sided = 0;
  for (int c = 1; c <= 36; ++c) {
    one.step();
    both.step();
    const Record a = one.record(), b = both.record();
    worst_symmetric = std::max(worst_symmetric, std::fabs(b.momentum_error_x) + std::fabs(b.momentum_error_y));
    total_one_sided += a.momentum_error_y;
    // The split adds up, and the bulk part is what the momentum says.
    EXPECT_NEAR(a.e2_bulk, a.momentum_y * a.momentum_y / (2 * 256), 1e-9 * (1 + a.e2));
    EXPECT_LE(a.e2_bulk, a.e2 * (1 + 1e-12));
  }
  EXPECT_LT(worst_symmetric, 1e-10);
  // Without walls nothing external acts: the one-sided forces made all of it.
  EXPECT_NEAR(total_one_sided, one.record().momentum_y, 1.0);
  EXPECT_LT(one.record().momentum_y, -10.0);  // -20.8 by cycle 36
}

}  // namespace
}  // namespace maniac::sim
