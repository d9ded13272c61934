// Long runs: the drift split, its dt dependence, and the emulated run against the model.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/stability/long_run.hpp"
#include "support.hpp"

namespace maniac::sim::stability {
namespace {

using testing::scene;

TEST(LongRun, SwitchingAndRestAddUpToTheEnergyChange) {
  const Drift d = long_run(scene("problem1"), 300, 0);
  ASSERT_EQ(d.cycles_run, 300) << d.stopped;
  EXPECT_GT(d.switching_cycles, 0);  // the 1953 metric switches from the first cycles on
  EXPECT_NEAR(d.switching + d.rest, d.energy_end - d.energy0, 1e-9 * std::fabs(d.energy0));
}

TEST(LongRun, TheRestShrinksWithDtTheSwitchingDoesNot) {
  // The same time at dt = 1/16 and 1/32: the step controls the rest (second
  // order: a factor near 4), not the switching jumps.
  Scene s = scene("problem1");
  const Drift coarse = long_run(s, 100, 0);
  s.dt /= 2;
  const Drift fine = long_run(s, 200, 0);
  EXPECT_GT(coarse.rest_abs / fine.rest_abs, 2.5);
  EXPECT_GT(std::fabs(fine.switching_abs), 0.5 * std::fabs(coarse.switching_abs));
}

TEST(LongRun, EnergyDriftStaysBoundedOverTwoThousandCycles) {
  const Drift d = long_run(scene("problem1"), 2000, 0);
  ASSERT_EQ(d.cycles_run, 2000) << d.stopped;
  // Bounded: the drift is a small part of the energy the gas moves around.
  EXPECT_LT(std::fabs(d.energy_end - d.energy0), 0.05 * std::fabs(d.energy0));
}

TEST(LongRun, TheFixed40ModelRunsTheSameSplit) {
  Scene s = scene("problem1");
  s.precision = Precision::Fixed40;
  const Drift d = long_run(s, 100, 0);
  ASSERT_EQ(d.cycles_run, 100) << d.stopped;
  EXPECT_NEAR(d.switching + d.rest, d.energy_end - d.energy0, 1e-9 * std::fabs(d.energy0));
}

TEST(LongRun, TheEmulatedRunIsTheModelsWordForWord) {
  const EmulatedLongRun e = emulated_long_run(scene("problem1"), 3, 1);
  EXPECT_EQ(e.cycles_printed, 4);
  EXPECT_EQ(e.dumps, 3);
  EXPECT_EQ(e.e_differing, 0);
  EXPECT_EQ(e.dump_words_differing, 0);
}

}  // namespace
}  // namespace maniac::sim::stability
