// The Jacobian method's first tangled cell.
#include <gtest/gtest.h>

#include "sim/stability/tangling.hpp"
#include "support.hpp"

namespace maniac::sim::stability {
namespace {

using testing::scene;

TEST(Tangling, TheMeshTanglesAtEveryStepAndResolution) {
  const auto rows = tangling(scene("jacobian"), {1.0, 0.5}, {1.0 / 16, 1.0 / 32}, 12.5, 2);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].points, 256);
  EXPECT_GT(rows[2].points, 3 * rows[0].points);
  for (const TangleRow& r : rows) {
    EXPECT_GT(r.cycle, 0) << r.spacing << " " << r.dt;  // the report's "breaks down for any reasonable finite step"
    EXPECT_LT(r.time, 12.5);
  }
}

}  // namespace
}  // namespace maniac::sim::stability
