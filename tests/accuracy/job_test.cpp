// One accuracy job's reference: which overrides it keeps, so that jobs that
// run the same reference share it (computed once, listed once in the report).
#include "sim/accuracy/job.hpp"

#include <gtest/gtest.h>

namespace maniac::accuracy {
namespace {

JobOptions with(std::vector<std::string> set) {
  JobOptions o;
  o.set = std::move(set);
  return o;
}

// The selection panel's refresh rules, each against the exact k nearest: one
// reference, not four (modern mode never reads the refresh keys).
TEST(ReferenceOverrides, ExactReferencesOfTheRefreshRulesAreOne) {
  const std::vector<std::string> never = reference_overrides(with({"time.dt=0.0625"}), true);
  for (const std::vector<std::string>& set :
       {std::vector<std::string>{"time.dt=0.0625", "neighbours.refresh=\"every\"", "neighbours.refresh_every=10"},
        std::vector<std::string>{"time.dt=0.0625", "neighbours.refresh=\"every\"", "neighbours.refresh_every=2"},
        std::vector<std::string>{"time.dt=0.0625", "neighbours.refresh=\"moved\""},
        std::vector<std::string>{"neighbours.candidates=30", "neighbours.refresh_distance=0.25"}})
    EXPECT_EQ(reference_overrides(with(set), true), never) << set.back();
  EXPECT_EQ(never, (std::vector<std::string>{"run.precision=\"modern\"", "diagnostics.record=[\"energy\"]"}));
}

// What modern mode does read stays: another ranking is another reference.
TEST(ReferenceOverrides, ModernKeepsWhatChangesItsRun) {
  EXPECT_EQ(reference_overrides(with({"neighbours.metric=\"euclidean\"", "neighbours.refresh=\"moved\""}), true),
            (std::vector<std::string>{"neighbours.metric=\"euclidean\"", "run.precision=\"modern\"", "diagnostics.record=[\"energy\"]"}));
}

// A reference with the job's own rule (candidates, double) keeps its refresh:
// there it changes the run.
TEST(ReferenceOverrides, TheSameRuleKeepsTheRefresh) {
  EXPECT_EQ(reference_overrides(with({"time.dt=0.03125", "neighbours.refresh=\"every\"", "neighbours.refresh_every=10", "run.threads=1"}), false),
            (std::vector<std::string>{"neighbours.refresh=\"every\"", "neighbours.refresh_every=10"}));
}

}  // namespace
}  // namespace maniac::accuracy
