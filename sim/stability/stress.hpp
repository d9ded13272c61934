// What every stress case shares: how big a run to make (the full report or
// the reduced one CI runs), a table to print, and a few independent runs
// spread over threads (each run is single-threaded and deterministic, so the
// results do not depend on the thread count).
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sim/scene.hpp"

namespace maniac::sim::stability {

struct Options {
  bool quick = false;  // the reduced version (CI): fewer cycles, members and rates
  int threads = 2;
};

// A markdown table: the header, then rows of cells.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string markdown() const;
};

// Runs job(k) for k in [0, n) on up to `threads` threads; the first
// exception a job throws is thrown again once every thread has stopped.
inline void run_jobs(int threads, int n, const std::function<void(int)>& job) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex lock;
  auto worker = [&] {
    for (int k = next++; k < n; k = next++) {
      try {
        job(k);
      } catch (...) {
        const std::lock_guard<std::mutex> hold(lock);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, n); ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
}

// A scene from sim/scenes by name (MANIAC_HOME), or a path.
Scene scene_named(const std::string& name);

// Number formatting for the tables.
std::string sci(double v, int digits = 2);  // 1.23e-04
std::string fix(double v, int digits = 3);  // 0.123

}  // namespace maniac::sim::stability
