// The sweeps of `maniac bench accuracy` as job lists: every configuration of
// the work-precision diagrams is one `maniac bench accuracy run` line.
#pragma once

#include <string>
#include <vector>

namespace maniac::accuracy {

enum class Sweep { Full, Ci };

// The job lines of a sweep, writing results to DIR/results/ and sharing the
// reference cache REF_DIR. `maniac` is the program name of every line.
std::vector<std::vector<std::string>> sweep_jobs(Sweep sweep, const std::string& dir, const std::string& ref_dir);

// The families of points, in the order the diagrams and tables show them.
struct Family {
  const char* name;
  const char* panel;  // which diagram: "rule" (against the 1953-rule reference), "selection", "n"
};
const std::vector<Family>& families();

}  // namespace maniac::accuracy
