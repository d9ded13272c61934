// Stale candidates: with the 1953 rule (the 50 candidates chosen once, never
// again) a point's true eight nearest drift out of its list. When that first
// happens (a candidate miss), when the run first lets two points come closer
// than a tenth of the spacing (they no longer see each other to push apart),
// against dt; and the same run with the candidates re-chosen whenever a point
// has moved half a spacing: what that costs and what it changes.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace maniac::sim::stability {

struct StaleRow {
  double dt = 0;
  std::string refresh;  // "never" (1953) or "moved"
  int cycles = 0;
  int first_miss = -1;   // first cycle with a candidate miss (-1: none)
  int first_close = -1;  // first cycle with a pair nearer than spacing / 10 (-1: none)
  double rmin = 0;       // smallest pair distance over the run
  int misses_end = 0;    // points with a miss at the end
  double ratio_report = NAN;  // E1/E2 at t = 6.25 (cycle 100 at dt = 1/16)
  std::string stopped;
};
std::vector<StaleRow> stale_candidates(const Scene& scene, const std::vector<double>& dts, double time, int threads);

// CPU time a cycle without diagnostics, never against moved, measured in one run.
struct RefreshCost {
  int cycles = 0;
  double never_us = 0, moved_us = 0;
  int refreshes = 0;  // re-choosings of the moved run
};
RefreshCost refresh_cost(const Scene& scene, int cycles);

}  // namespace maniac::sim::stability
