// The report's pool (sim/report/pool.hpp): the costliest job first, every job
// timed, the first real failure rethrown after the others, a cancelled job
// not taken for one.
#include "sim/report/pool.hpp"

#include <gtest/gtest.h>

#include <mutex>
#include <stdexcept>

namespace maniac::report {
namespace {

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

const auto is_cancel = holds<Cancelled>;

TEST(Pool, TheCostliestFirstEqualCostsInTheirOrder) {
  std::vector<std::string> ran;
  std::vector<Job> jobs;
  for (auto [what, cost] : std::vector<std::pair<std::string, double>>{{"a", 1}, {"b", 5}, {"c", 2}, {"d", 5}, {"e", 0.5}})
    jobs.push_back({what, cost, [&ran, what = what] { ran.push_back(what); }});
  std::atomic<bool> cancel{false};
  const std::vector<JobTime> times = run_jobs(jobs, 1, cancel, steady_seconds(), is_cancel);
  EXPECT_EQ(ran, (std::vector<std::string>{"b", "d", "c", "a", "e"}));
  ASSERT_EQ(times.size(), 5u);
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_EQ(times[k].what, ran[k]);  // listed as they were taken
    EXPECT_LE(times[k].start, times[k].end);
    EXPECT_GE(times[k].cpu, 0.0);
    if (k > 0) {
      EXPECT_GE(times[k].start, times[k - 1].end);  // one thread: one after another
    }
  }
}

TEST(Pool, AJobsCpuIsItsThreads) {
  std::vector<Job> jobs = {{"spin", 1, [] {
                              const double until = thread_cpu_seconds() + 0.05;
                              volatile double x = 0;
                              while (thread_cpu_seconds() < until) x = x + 1;
                            }},
                           {"idle", 1, [] {}}};
  std::atomic<bool> cancel{false};
  const std::vector<JobTime> times = run_jobs(jobs, 2, cancel, steady_seconds(), is_cancel);
  ASSERT_EQ(times.size(), 2u);
  EXPECT_GE(times[0].cpu, 0.05);
  EXPECT_LT(times[1].cpu, 0.05);
}

TEST(Pool, TheFirstRealFailureIsRethrownNotTheCancelledOnes) {
  std::mutex m;
  int after = 0;
  std::atomic<bool> cancel{false};
  std::vector<Job> jobs = {{"fails", 3, [] { throw std::runtime_error("the real one"); }},
                           {"sees the cancel", 2, [&] {
                              if (cancel) throw Cancelled();
                            }},
                           {"later", 1, [&] {
                              std::lock_guard<std::mutex> lock(m);
                              ++after;
                            }}};
  try {
    run_jobs(jobs, 1, cancel, steady_seconds(), is_cancel);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the real one");
  }
  EXPECT_TRUE(cancel);
  EXPECT_EQ(after, 0);  // not started once cancelled
}

}  // namespace
}  // namespace maniac::report
