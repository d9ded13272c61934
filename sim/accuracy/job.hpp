// One accuracy job: a configuration (scene + overrides, engine) run and timed,
// its functionals at the sample cycles, and its errors against the reference
// with the same neighbour rule. What `maniac bench accuracy run` does for one
// line of a job list.
#pragma once

#include <string>
#include <vector>

#include "sim/accuracy/result.hpp"

namespace maniac::accuracy {

struct JobOptions {
  std::string scene = "problem1";
  std::vector<std::string> set;  // section.key=value overrides
  std::string engine = "native";  // native (the scene's precision) | emulated (the 40-bit program)
  // same: the job's own neighbour rule (its overrides outside [time], [run] and [diagnostics]),
  // in double precision (modern mode stays modern); exact: the same with the
  // exact k nearest every cycle (modern mode); none: values only.
  std::string reference = "same";
  int time_scale = 1;
  std::vector<int> at = {12, 24, 36, 100};
  std::string label, family;
  std::string ref_dir;  // the reference cache ("" : beside the result, in ref/)
  bool positions = true;
  double min_seconds = 0.3;  // repeat short runs to at least this much CPU time...
  int max_repeats = 5;       // ...but no more often than this; the smallest time counts
};

// The overrides of the job's reference run: the job's own outside [time],
// [run] and [diagnostics]; `modern` (an exact reference, or a modern-mode
// job's own), less those modern mode does not read, and modern mode itself.
// Jobs with the same overrides share one reference (cached and listed once).
std::vector<std::string> reference_overrides(const JobOptions& options, bool modern);

// Throws InputError for a bad scene or override, std::runtime_error when the
// reference cannot be computed.
Result run_accuracy_job(const JobOptions& options, const std::string& out);

}  // namespace maniac::accuracy
