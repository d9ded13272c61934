// The time step: the calibrated sound speed and the leapfrog's threshold.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/stability/time_step.hpp"
#include "support.hpp"

namespace maniac::sim::stability {
namespace {

using testing::scene;

TEST(TimeStep, SoundSpeedIsTheIsothermalOne) {
  // alpha = 1 makes the gas isothermal (P proportional to rho), so c^2 = P0 / rho0 = 2:
  // the standing wave must give it, less the lattice's small dispersion.
  const SoundSpeed c = calibrate_sound_speed(scene("stress-lattice"), 0.01, 1.0 / 64);
  ASSERT_GT(c.quarter_period, 0);
  EXPECT_NEAR(c.c, std::sqrt(2.0), 0.05 * std::sqrt(2.0));
}

TEST(TimeStep, TheLatticeHoldsAtTheReportsStepAndBlowsUpBeyondTheThreshold) {
  const LatticeThreshold t = lattice_threshold(scene("stress-lattice"), 0.01, 200, 4);
  EXPECT_GE(t.stable_dt, 1.0 / 16);  // dt = 1/16 holds
  EXPECT_LT(t.stable_dt, t.unstable_dt);
  EXPECT_LT(t.unstable_dt, 1.0);  // and something below dt = 1 does not
  for (const auto& [dt, worst] : t.tried)
    if (dt <= t.stable_dt) EXPECT_LT(worst, 0.5) << dt;
}

TEST(TimeStep, ASweptRunReportsEachStep) {
  const auto rows = step_sweep(scene("problem1"), {1.0 / 16, 1.0 / 8}, 1.0, 2);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].cycles, 16);
  EXPECT_EQ(rows[1].cycles, 8);
  EXPECT_TRUE(rows[0].double_stop.empty());
  EXPECT_EQ(rows[0].fixed40, "ran");
}

}  // namespace
}  // namespace maniac::sim::stability
