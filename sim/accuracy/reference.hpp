// The reference a run is measured against: the double-precision neighbour
// method with the same neighbour rule at dt/64 of the base dt, with the runs
// at dt/32 and dt/128 beside it for a Richardson check that it has converged.
// References are cached in a folder (one file each, written atomically, named
// by what they depend on), so the jobs of a sweep compute each one once (or,
// when two start together, twice with the same result).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sim/accuracy/runner.hpp"

namespace maniac::accuracy {

struct Reference {
  Trajectory coarse, fine, finer;  // dt/32, dt/64 (the reference), dt/128
  std::string file;                // the cache file
};

// `key` names the reference's configuration (scene file and overrides); the
// scene is run with precision double (or modern, when it says so).
Reference reference_for(const sim::Scene& scene, const Grid& grid, const std::string& key, const std::string& cache_dir);

// The Richardson check of measure m: d1 = |Q(dt/32) - Q(dt/64)| and
// d2 = |Q(dt/64) - Q(dt/128)| (as errors_against gives them); order = log2(d1/d2);
// d2 bounds the reference's own error when the order is at least 1.
struct Richardson {
  double d1 = 0, d2 = 0, order = 0;
};
std::map<std::string, Richardson> richardson(const Reference& ref, const std::vector<int>& at);

}  // namespace maniac::accuracy
