// What a run's lists take, refused before any is made when it cannot fit
// (issue #20, D9): 10^7 points with 1,000 candidates each would need 40 GB of
// candidate lists, and ended in a bare std::bad_alloc.
#pragma once

#include <cstddef>

#include "sim/scene.hpp"

namespace maniac::sim {

// The bytes a neighbour run of `points` points holds for as long as it runs
// (its state, candidate and chosen lists; the 40-bit model's words and site
// table), a lower bound of what it needs.
double bytes_needed(const Scene& scene, std::size_t points);

// The memory this process may still take: the least of the machine's memory
// and the address-space and data limits (ulimit -v, -d).
double bytes_available();

// Throws InputError at the scene's candidates (or points) line, naming both
// figures, when bytes_needed exceeds `available` (bytes_available()).
void check_fits(const Scene& scene, std::size_t points);
void check_fits(const Scene& scene, std::size_t points, double available);

}  // namespace maniac::sim
