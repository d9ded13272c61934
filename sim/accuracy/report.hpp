// The work-precision report from merged accuracy results: the CSV behind the
// diagrams, the diagrams (PNG), the Pareto front of each, the Richardson check
// of the references, the N study, as report.md with the command that made it.
#pragma once

#include <string>
#include <vector>

#include "emulator/files/outputs.hpp"
#include "sim/accuracy/result.hpp"

namespace maniac::accuracy {

// Indices of the points on the Pareto front of (seconds, error): no other
// point is both faster and more accurate. In order of increasing time.
std::vector<std::size_t> pareto_front(const std::vector<double>& seconds, const std::vector<double>& error);

// The report of the merged results `merged` (read from the file of that
// name): its files (DIR/report.md, work-precision.csv, the diagrams) are
// staged in `outputs`, whose commit() writes them all or none; the caller
// checks DIR and its report.md before its work (report_outputs).
void write_report(const std::string& merged, const std::string& merged_name, const std::string& dir, const std::string& command,
                  Outputs& outputs);
void check_report_outputs(const std::string& dir, Outputs& outputs);

}  // namespace maniac::accuracy
