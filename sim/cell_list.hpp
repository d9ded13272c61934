// Exact k nearest sites of every point from a cell list: O(N) per step for a
// gas of roughly uniform density, split over threads. The ranking is the same
// Key and tie rule as the brute-force search, so the lists are identical
// (tests/sim checks that). A point whose search cannot be certified inside
// the ghost margin (a sparse point near a wall) looks for images past the
// margin around its own mirror images, so exactness never depends on the
// margin, only the speed does; the brute-force search is left only for a
// gas with fewer than count sites in reach.
#pragma once

#include "sim/geometry.hpp"
#include "sim/neighbours.hpp"

namespace maniac::sim {

struct CellListStats {
  int fallbacks = 0;          // points searched by brute force (O(N) each)
  int past_margin = 0;        // points whose search went past the ghost margin
  long long looked_at = 0;    // sites looked at in all (a brute-force search: every site)
  long long cells = 0;        // cells of the grid looked into: the search's steps
  double cell_size = 0.0;
};

CellListStats nearest_by_cell_list(const Geometry& g, const State& s, int count, SiteLists& out, int threads,
                                   double ghost_margin);

}  // namespace maniac::sim
