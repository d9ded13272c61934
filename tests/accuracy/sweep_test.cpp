// The reduced accuracy sweep (`maniac bench accuracy --sweep ci`), run here
// as the job list it is: on a local pool of the real binary, then the same
// jobs one by one; the properties the full diagrams rest on are asserted on
// its results.
#include "sim/accuracy/sweep.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "emulator/atomic_file.hpp"
#include "sim/accuracy/jobs.hpp"
#include "sim/accuracy/result.hpp"
#include "sim/neighbours.hpp"
#include "sim/plan.hpp"
#include "sim/scene.hpp"

namespace maniac::accuracy {
namespace {

namespace fs = std::filesystem;

// The sweep runs once for all the tests below.
class CiSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("maniac-ci-sweep-" + std::to_string(getpid()));
    fs::remove_all(root_);
    const std::string ref = (root_ / "ref").string();
    const auto pooled = sweep_jobs(Sweep::Ci, (root_ / "pool").string(), ref);
    jobs::write_job_list((root_ / "pool.txt").string(), pooled);
    jobs::PoolOptions po;
    po.workers = 2;
    po.program = MANIAC_BINARY;
    pool_ = jobs::run_jobs(jobs::read_job_list((root_ / "pool.txt").string()), po);
    jobs::write_job_list((root_ / "one.txt").string(), sweep_jobs(Sweep::Ci, (root_ / "one").string(), ref));
    for (const auto& job : jobs::read_job_list((root_ / "one.txt").string())) one_by_one_exits_.push_back(jobs::run_job(job, MANIAC_BINARY));
    merged_pool_ = jobs::merge_results((root_ / "pool" / "results").string());
    merged_one_ = jobs::merge_results((root_ / "one" / "results").string());
    for (const auto& r : parse_results(merged_pool_, "pool")) by_label_[r.get("label")] = r;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static const Result& at(const std::string& label) {
    const auto it = by_label_.find(label);
    if (it == by_label_.end()) throw std::runtime_error("no result " + label);
    return it->second;
  }

  static inline fs::path root_;
  static inline jobs::PoolResult pool_;
  static inline std::vector<int> one_by_one_exits_;
  static inline std::string merged_pool_, merged_one_;
  static inline std::map<std::string, Result> by_label_;
};

TEST_F(CiSweep, EveryJobRanOnThePoolAndOneByOne) {
  EXPECT_EQ(pool_.failed, 0) << (pool_.failures.empty() ? "" : pool_.failures[0]);
  EXPECT_EQ(pool_.ran, static_cast<int>(sweep_jobs(Sweep::Ci, "d", "r").size()));
  for (int code : one_by_one_exits_) EXPECT_EQ(code, 0);
}

TEST_F(CiSweep, MergingThePoolsResultsEqualsMergingTheJobsRunOneByOne) {
  const auto a = parse_results(merged_pool_, "pool"), b = parse_results(merged_one_, "one");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(json_line(without_timing(a[i])), json_line(without_timing(b[i]))) << i;
}

}  // namespace
}  // namespace maniac::accuracy

namespace maniac::accuracy {
namespace {

// The 50-candidate shortcut is exact as long as no point's exact eight lie
// outside its candidates: the two runs are then the same to the bit; after the
// first miss they part.
TEST(Selection, ExactKNearestAgreesWithFiftyCandidatesBeforeTheFirstMiss) {
  sim::Scene candidates = sim::load_scene(sim::resolve_scene_path("problem1"));
  candidates.record = {sim::Diagnostic::CandidateMisses};
  sim::Scene exact = candidates;
  exact.record.clear();
  exact.precision = sim::Precision::Modern;
  exact.threads = 1;
  sim::NeighbourPlan a(candidates), b(exact);
  int first_miss = -1;
  for (int c = 1; c <= 100; ++c) {
    a.step();
    b.step();
    if (a.record().candidate_misses > 0) {
      first_miss = c;
      break;
    }
    ASSERT_EQ(a.run().state.x, b.run().state.x) << "cycle " << c;
    ASSERT_EQ(a.run().state.y, b.run().state.y) << "cycle " << c;
  }
  ASSERT_GT(first_miss, 1);  // problem 1 has misses within its 100 cycles (docs/method.md: cycle 29)
  for (int c = first_miss + 1; c <= 100; ++c) {
    a.step();
    b.step();
  }
  EXPECT_NE(a.run().state.y, b.run().state.y);
}

}  // namespace
}  // namespace maniac::accuracy
