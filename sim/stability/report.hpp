// `maniac bench stability`: every stress case run and written up as one
// markdown file with its tables and plots (docs/stability.md quotes it).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/stability/stress.hpp"

namespace maniac::sim::stability {

inline const std::vector<std::string> kCases = {"long", "step", "encounter", "sensitivity", "symmetry", "stale", "jacobian", "faults"};

struct StabilityReport {
  std::string markdown;
  std::vector<std::pair<std::string, std::string>> files;  // plot name, PNG bytes
  std::vector<std::string> failures;  // a property a case checks that did not hold
};

// `command` is quoted in the report as what produced it.
StabilityReport make_stability_report(const Options& options, const std::vector<std::string>& cases, const std::string& command,
                                      int emulated_cycles);

}  // namespace maniac::sim::stability
