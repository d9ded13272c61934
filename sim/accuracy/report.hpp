// The work-precision report from merged accuracy results: the CSV behind the
// diagrams, the diagrams (PNG), the Pareto front of each, the Richardson check
// of the references, the N study, as report.md with the command that made it.
#pragma once

#include <string>
#include <vector>

#include "sim/accuracy/result.hpp"

namespace maniac::accuracy {

// Indices of the points on the Pareto front of (seconds, error): no other
// point is both faster and more accurate. In order of increasing time.
std::vector<std::size_t> pareto_front(const std::vector<double>& seconds, const std::vector<double>& error);

void write_report(const std::string& merged, const std::string& dir, const std::string& command);

}  // namespace maniac::accuracy
