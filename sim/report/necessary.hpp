// The main job's necessary work (issue #19), measured in the same process
// as the job: each program on each of its report scenes once on the
// emulator in the fast loop (no read-around accounting, no stop: the orders
// a run executes do not depend on the profile, so one run is the machine's
// work for every profile), its native models once (the 40-bit model and the
// double reference: they do not depend on the profile either), the
// robustness study's readings and the drawing as the job itself timed them.
#pragma once

#include <string>
#include <vector>

#include "sim/report/report.hpp"

namespace maniac::report {

struct NecessaryPart {
  std::string what;
  double cpu = 0;  // host CPU seconds of this thread
};

// Measured now, one part after another on this thread; `job` gives the
// readings' and the pictures' CPU. Throws std::runtime_error if a program does
// not reach its halt.
std::vector<NecessaryPart> necessary_work(const ReportOptions& options, const ReportResult& job);

}  // namespace maniac::report
