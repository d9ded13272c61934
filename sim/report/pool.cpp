#include "sim/report/pool.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <exception>
#include <system_error>
#include <thread>

namespace maniac::report {

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double steady_seconds() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::vector<JobTime> run_jobs(std::vector<Job> jobs, int threads, std::atomic<bool>& cancel, double origin,
                              const std::function<bool(const std::exception_ptr&)>& is_cancel) {
  // Stable: jobs of equal cost keep the caller's order.
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return jobs[a].cost > jobs[b].cost; });
  std::vector<JobTime> times(jobs.size());
  std::vector<char> started(jobs.size(), 0);
  std::vector<std::exception_ptr> errors(jobs.size());
  std::atomic<std::size_t> next{0};
  const auto worker = [&](int thread) {
    for (std::size_t k; (k = next++) < order.size() && !cancel;) {
      const std::size_t i = order[k];
      JobTime& t = times[i];
      started[i] = 1;
      t.what = jobs[i].what;
      t.thread = thread;
      t.start = steady_seconds() - origin;
      const double cpu0 = thread_cpu_seconds();
      try {
        jobs[i].run();
      } catch (...) {
        errors[i] = std::current_exception();
        cancel = true;
      }
      t.cpu = thread_cpu_seconds() - cpu0;
      t.end = steady_seconds() - origin;
    }
  };
  std::vector<std::thread> pool;
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(jobs.size())));
  // A thread the system cannot make (a process limit) leaves its jobs to the others.
  for (int t = 1; t < n; ++t) try {
      pool.emplace_back(worker, t);
    } catch (const std::system_error&) {
      break;
    }
  worker(0);
  for (auto& t : pool) t.join();
  // The first real failure, in the caller's order, not a job cancelled because of it.
  for (const auto& e : errors)
    if (e && !is_cancel(e)) std::rethrow_exception(e);
  std::vector<JobTime> ran;
  for (std::size_t k : order)
    if (started[k]) ran.push_back(times[k]);
  return ran;
}

}  // namespace maniac::report
