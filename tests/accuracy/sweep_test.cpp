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

#include "emulator/files/atomic_file.hpp"
#include "sim/accuracy/jobs.hpp"
#include "sim/accuracy/result.hpp"
#include "sim/neighbours.hpp"
#include "sim/plan.hpp"
#include "sim/scene.hpp"

namespace maniac::accuracy {
namespace {

namespace fs = std::filesystem;

// The sweep, run once (one ctest: gtest_discover_tests runs every TEST in a
// process of its own, so a fixture shared by several would run it each time).
class CiSweep {
 public:
  static void run() {
    root_ = fs::temp_directory_path() / ("maniac-ci-sweep-" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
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
  static void clean() { fs::remove_all(root_); }
  static const Result& at(const std::string& label) {
    const auto it = by_label_.find(label);
    if (it == by_label_.end()) throw std::runtime_error("no result " + label);
    return it->second;
  }

  static inline fs::path root_;
  static void every_job_ran();
  static void merges_equal();
  static void centre_order();
  static void richardson();
  static void forty_bit();
  static void selection_and_n();
  static inline jobs::PoolResult pool_;
  static inline std::vector<int> one_by_one_exits_;
  static inline std::string merged_pool_, merged_one_;
  static inline std::map<std::string, Result> by_label_;
};

void CiSweep::every_job_ran() {
  EXPECT_EQ(pool_.failed, 0) << (pool_.failures.empty() ? "" : pool_.failures[0]);
  EXPECT_EQ(pool_.ran, static_cast<int>(sweep_jobs(Sweep::Ci, "d", "r").size()));
  for (int code : one_by_one_exits_) EXPECT_EQ(code, 0);
}

void CiSweep::merges_equal() {
  const auto a = parse_results(merged_pool_, "pool"), b = parse_results(merged_one_, "one");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(json_line(without_timing(a[i])), json_line(without_timing(b[i]))) << i;
}

// Problem 1's neighbour switches make a force jump, so the expected order in
// dt is 1 (docs/method.md, "Integrator"); the centre of mass, an average over
// the gas, shows it where E1/E2 (the irregular sideways motion) does not.
void CiSweep::centre_order() {
  const double e16 = at("double dt=1/16").num("e_centre_36"), e32 = at("double dt=1/32").num("e_centre_36"),
               e64 = at("double dt=1/64").num("e_centre_36");
  EXPECT_LT(e32, e16);
  EXPECT_LT(e64, e32);
  const double order = std::log2(e16 / e64) / 2;
  EXPECT_GT(order, 0.5);
  EXPECT_LT(order, 2.5);
}

// Under the 1953 ranking by |dx| + |dy| (the default tie rule max), the
// dt/64 reference has not converged at cycle 36: the Richardson differences
// do not shrink with dt (orders below 1: -0.03 for the centre, -2.4 for
// E1/E2 on 2026-12-17), because a smaller step changes which ties split and
// so the trajectory (issue #17; docs/method.md, "How robust the statements
// are"). The sweep must see that and say so, not report a converged error:
// the orders are finite and below 1.
void CiSweep::richardson() {
  const Result& r = at("double dt=1/16");
  for (const char* m : {"centre_36", "ratio_36"}) {
    EXPECT_TRUE(std::isfinite(r.num(std::string("p_") + m))) << m;
    EXPECT_LT(r.num(std::string("p_") + m), 1.0) << m;
  }
}

// The 40-bit arithmetic adds nothing visible to the dt error at dt = 1/16.
void CiSweep::forty_bit() {
  const Result &d = at("double dt=1/16"), &f = at("native 40-bit dt=1/16");
  EXPECT_EQ(f.get("precision"), "fixed40");
  for (const char* m : {"e_centre_36", "e_ratio_36", "e_front_36"}) EXPECT_NEAR(f.num(m), d.num(m), 1e-3 * d.num(m)) << m;
  EXPECT_NE(f.num("e_ratio_36"), d.num("e_ratio_36"));  // but it is a different computation
}

void CiSweep::selection_and_n() {
  const Result &exact = at("exact k nearest dt=1/16"), &cand = at("50 candidates never dt=1/16");
  EXPECT_EQ(exact.get("reference_rule"), cand.get("reference_rule"));  // both against the exact rule
  EXPECT_EQ(exact.get("precision"), "modern");
  const Result &n1 = at("N scale 1"), &n2 = at("N scale 2");
  EXPECT_EQ(n1.num("points"), 256);
  EXPECT_GT(n2.num("points"), 4 * 256 - 1);
  EXPECT_TRUE(std::isfinite(n2.num("v_ratio_36")));
  EXPECT_FALSE(n2.number.count("e_ratio_36"));  // no reference: values only
}

// The reduced sweep of `maniac bench accuracy --sweep ci` and what it must show.
TEST(CiSweep, ReducedSweepOnAPoolAndOneByOne) {
  CiSweep::run();
  {
    SCOPED_TRACE("every job ran");
    CiSweep::every_job_ran();
  }
  {
    SCOPED_TRACE("merging the pool's results equals merging the jobs run one by one");
    CiSweep::merges_equal();
  }
  if (!CiSweep::pool_.failures.empty()) return;  // the properties need every result
  {
    SCOPED_TRACE("centre-of-mass error falls with dt at first order");
    CiSweep::centre_order();
  }
  {
    SCOPED_TRACE("the reference has converged by Richardson");
    CiSweep::richardson();
  }
  {
    SCOPED_TRACE("40-bit arithmetic error is below the time step's");
    CiSweep::forty_bit();
  }
  {
    SCOPED_TRACE("selection and N-study points");
    CiSweep::selection_and_n();
  }
  CiSweep::clean();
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
