// Stale candidates: the 1953 rule misses; re-choosing does not.
#include <gtest/gtest.h>

#include "sim/stability/stale.hpp"
#include "support.hpp"

namespace maniac::sim::stability {
namespace {

using testing::scene;

TEST(StaleCandidates, TheFixedListsMissAndReChoosingDoesNot) {
  const auto rows = stale_candidates(scene("problem1"), {1.0 / 16}, 6.25, 2);
  ASSERT_EQ(rows.size(), 2u);
  const StaleRow& never = rows[0];
  const StaleRow& moved = rows[1];
  ASSERT_EQ(never.refresh, "never");
  EXPECT_GT(never.first_miss, 0);    // within the report's 100 cycles
  EXPECT_GT(never.misses_end, 0);
  EXPECT_EQ(moved.first_miss, -1);   // re-chosen lists never miss
  EXPECT_EQ(moved.misses_end, 0);
  EXPECT_GE(moved.rmin, 0.1);
}

}  // namespace
}  // namespace maniac::sim::stability
