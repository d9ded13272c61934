// The time step: the calibrated sound speed, the leapfrog's threshold, and
// the lattice's own (physical) instability below it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/stability/time_step.hpp"
#include "support.hpp"

namespace maniac::sim::stability {
namespace {

using testing::scene;

// With the Euclidean ranking a lattice point's eight are its 4 axial and 4
// diagonal neighbours. For a/r forces (potential -a ln r) a bond of length r
// is stiff a / r^2 along itself and -a / r^2 across (the repulsion's tension),
// so for a wave along y the diagonal bonds cancel and only the two axial ones
// count: omega = 2 sqrt(a / m) sin(k h / 2) / h, c = sqrt(a / m) in the long-wave limit.
TEST(TimeStep, SoundSpeedIsTheLatticesLongitudinalOne) {
  const Scene s = scene("stress-lattice");
  const SoundSpeed c = calibrate_sound_speed(s, 0.01, 1.0 / 64);
  ASSERT_GT(c.quarter_period, 0);
  const double kh = 2 * std::numbers::pi / c.wavelength;
  EXPECT_NEAR(c.c, std::sqrt(s.a / s.mass) * std::sin(kh / 2) / (kh / 2), 2e-3);
}

// Without switching and with every pair acting both ways, the energy error
// is the leapfrog's own: second order in dt.
TEST(TimeStep, WithoutSwitchingTheEnergyErrorIsSecondOrder) {
  const auto rows = leapfrog_energy_error(scene("stress-lattice"), 0.01, {1.0 / 16, 1.0 / 32, 1.0 / 64}, 16.0);
  ASSERT_EQ(rows.size(), 3u);
  for (const EnergyErrorRow& r : rows) {
    EXPECT_EQ(r.neighbour_changes, 0) << r.dt;
    EXPECT_GT(r.error, 0) << r.dt;
    EXPECT_LT(r.error, 1e-2) << r.dt;
  }
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double order = std::log2(rows[i - 1].error / rows[i].error);
    EXPECT_NEAR(order, 2.0, 0.2) << rows[i].dt;
  }
}

// The highest frequency is that wave at k h = pi: omega_max = 2 sqrt(a / m) / h,
// so the leapfrog's omega dt <= 2 holds up to dt = h sqrt(m / a) = 1.
TEST(TimeStep, TheLeapfrogThresholdIsWhereTheHighestModeReachesOmegaDtTwo) {
  const LatticeThreshold t = lattice_threshold(scene("stress-lattice"), 1e-4, 40, 6);
  ASSERT_FALSE(std::isnan(t.stable_dt));
  EXPECT_NEAR(t.stable_dt, 1.0, 0.05);
  EXPECT_NEAR(t.unstable_dt, 1.0, 0.05);
  EXPECT_LT(t.stable_dt, t.unstable_dt);
}

TEST(TimeStep, BelowTheThresholdTheLatticeIsStillUnstableAtARateDtDoesNotSet) {
  const Scene s = scene("stress-lattice");
  const double coarse = noise_growth(s, 1e-8, 1.0 / 16, 12.0), fine = noise_growth(s, 1e-8, 1.0 / 32, 12.0);
  EXPECT_GT(coarse, 0.3);
  EXPECT_NEAR(coarse, fine, 0.15 * fine);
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
