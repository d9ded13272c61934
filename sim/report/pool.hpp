// The report's independent jobs (each run, each reading of the robustness
// study) on a few threads, the costliest first, each timed: what
// `maniac reproduce --timings` prints, and what the job's wall time is made of.
#pragma once

#include <atomic>
#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace maniac::report {

// Host CPU seconds of the calling thread (CLOCK_THREAD_CPUTIME_ID).
double thread_cpu_seconds();

struct Job {
  std::string what;
  double cost = 0;  // any unit, the same for every job: only the order depends on it
  std::function<void()> run;
};

// One job's account: its thread's CPU, and when it started and ended (wall
// seconds from the pool's `origin`, a steady_clock reading in seconds).
struct JobTime {
  std::string what;
  double cpu = 0, start = 0, end = 0;
  int thread = 0;
};

// Seconds on the steady clock, for `origin`.
double steady_seconds();

// Runs every job on `threads` threads (this one among them), the costliest
// first: the longest-processing-time order, so that on two cores the last job
// ends near half the total unless one job alone is longer. A job that throws
// sets `cancel` (the jobs not started are skipped; running ones may look at
// it) and the first exception is rethrown once every thread is done; one
// thrown because of the cancel (`is_cancel` true for it) is not a failure.
// Whether `e` holds an exception of type E (run_jobs's `is_cancel` for a cancel that throws E).
template <class E>
bool holds(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const E&) {
    return true;
  } catch (...) {
    return false;
  }
}

std::vector<JobTime> run_jobs(std::vector<Job> jobs, int threads, std::atomic<bool>& cancel, double origin,
                              const std::function<bool(const std::exception_ptr&)>& is_cancel);

}  // namespace maniac::report
