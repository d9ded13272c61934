// Williams-tube faults: the run never crashes and always ends with a named stop.
#include <gtest/gtest.h>

#include "sim/stability/emulated.hpp"
#include "sim/stability/faults.hpp"
#include "support.hpp"

namespace maniac::sim::stability {
namespace {

using testing::scene;

TEST(Faults, EveryFaultyRunEndsWithANamedStop) {
  const FaultStudy f = fault_study(scene("problem1"), 2, {1e-5, 1e-4}, {1, 2, 3}, 2);
  ASSERT_EQ(f.rows.size(), 6u);
  for (const FaultRow& r : f.rows) {
    EXPECT_FALSE(r.stop.empty());
    EXPECT_GT(r.injected, 0u) << r.rate << " " << r.seed;
  }
}

TEST(Faults, TheSameSeedGivesTheSameRun) {
  EmulatedOptions o;
  o.cycles = 2;
  o.policy = ReadAroundPolicy::Inject;
  o.error_rate = 1e-5;
  o.seed = 7;
  o.max_orders = 20000000;
  const EmulatedRun a = run_neighbour_program(scene("problem1"), o);
  const EmulatedRun b = run_neighbour_program(scene("problem1"), o);
  EXPECT_EQ(a.orders, b.orders);
  EXPECT_EQ(a.e1, b.e1);
  EXPECT_EQ(a.stop_text, b.stop_text);
}

TEST(Faults, WithoutErrorsTheResultIsTheCleanOne) {
  const FaultStudy f = fault_study(scene("problem1"), 2, {0.0}, {1}, 1);
  ASSERT_EQ(f.rows.size(), 1u);
  EXPECT_TRUE(f.rows[0].halted);
  EXPECT_EQ(f.rows[0].first_wrong, -1);
  EXPECT_EQ(f.rows[0].ratio_error, 0.0);
}

}  // namespace
}  // namespace maniac::sim::stability
