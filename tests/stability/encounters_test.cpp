// Close encounters: double stays finite; both 40-bit runs stop at the same cycle and point.
#include <gtest/gtest.h>

#include "sim/stability/encounters.hpp"
#include "sim/stability/long_run.hpp"
#include "support.hpp"

namespace maniac::sim::stability {
namespace {

using testing::scene;

void expect_detected(const std::string& name) {
  const Scene s = scene(name);
  const Encounter e = close_encounter(s, s.cycles, true);
  EXPECT_TRUE(e.double_stop.empty()) << e.double_stop;  // finite to the end
  ASSERT_TRUE(e.model_overflowed);
  EXPECT_GT(e.model_cycle, 0);
  // The cycle the double run predicts: the first with a neighbour nearer than a / 64.
  EXPECT_EQ(e.model_cycle, e.double_predicted) << e.model_message;
  EXPECT_TRUE(e.machine_stopped_on_arithmetic) << e.machine_stop;
  EXPECT_EQ(e.machine_cycle, e.model_cycle) << e.machine_stop << " / " << e.model_message;
  EXPECT_EQ(e.machine_point, e.model_point) << e.machine_stop << " / " << e.model_message;
}

TEST(CloseEncounter, TwoPointsDrivenTogetherOverflowAtTheSameCycleAndPoint) { expect_detected("stress-coincident"); }

TEST(CloseEncounter, APointDrivenIntoAWallOverflowsAtTheSameCycleAndPoint) { expect_detected("stress-wall"); }

// Problem 1 itself, run on in 40 bits: the 1953 rule lets two points come
// within a / 64 of each other, and both 40-bit machines must stop there alike.
TEST(CloseEncounter, Problem1RunOnStopsAtTheSameCycleAndPointOnBothMachines) {
  const EmulatedLongRun e = emulated_long_run(scene("problem1"), 400, 100);
  ASSERT_GT(e.model_cycle, 100) << e.model_stop;
  EXPECT_EQ(e.machine_cycle, e.model_cycle) << e.machine_stop;
  EXPECT_EQ(e.machine_point, e.model_point) << e.machine_stop;
  EXPECT_EQ(e.e_differing, 0);
  EXPECT_EQ(e.dump_words_differing, 0);
}

}  // namespace
}  // namespace maniac::sim::stability
