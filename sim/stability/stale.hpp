// Stale candidates: with the 1953 rule (the 50 candidates chosen once, never
// again) a point's true eight nearest drift out of its list. When that first
// happens (a candidate miss), when the run first lets two points come closer
// than a tenth of the spacing (they no longer see each other to push apart)
// or a point pass between two of its lattice neighbours,
// against dt; and the same run with the candidates re-chosen whenever a point
// has moved half a spacing: what that costs and what it changes.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "sim/scene.hpp"
#include "sim/state.hpp"

namespace maniac::sim::stability {

// The cycle-0 lattice's corner triangles: three points of a lattice square,
// two sides and a diagonal between them, counter-clockwise. One whose signed
// area is no longer positive has had a point pass between two of its lattice
// neighbours (the interpenetration a gas of points that keep apart never shows).
class LatticeTriangles {
 public:
  LatticeTriangles(const State& initial, double spacing);
  int inverted(const State& now) const;
  std::size_t size() const { return corners_.size(); }

 private:
  std::vector<std::array<int, 3>> corners_;
};

struct StaleRow {
  double dt = 0;
  std::string refresh;  // "never" (1953) or "moved"
  int cycles = 0;
  int first_miss = -1;   // first cycle with a candidate miss (-1: none)
  int first_close = -1;  // first cycle with a pair nearer than spacing / 10 (-1: none)
  int first_inverted = -1;  // first cycle with an inverted lattice triangle (-1: none)
  int inverted_end = 0;     // inverted triangles at the end
  int triangles = 0;        // of the lattice's corner triangles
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
