// `maniac reproduce`: problem 1, problem 2 (the neighbour program) and the
// Jacobian scene run on the emulator under each profile, beside the native
// 40-bit model and the double reference, written up as DIR/report.md with
// its figures (PNG, cairo) and DIR/report.html (the same, self-contained).
// Nothing is written until every run is done and every file made in memory;
// then each file is written atomically, the pictures first and the two
// reports last, so a failed or interrupted run leaves no report behind.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace maniac::report {

struct ReportOptions {
  std::string out = "out";
  int cycles = 100;
  std::string profile = "all";  // a profile name, or all (maniac, ias)
  int jobs = 2;                 // runs at once
  // Called as the work goes on (from the runs' threads, one call at a time):
  // (share of the work done, 0-1; the run that advanced it).
  std::function<void(double, const std::string&)> progress;
};

struct ReportImage {
  std::string name;  // file name in the output folder
  int width = 0, height = 0;
};

struct ReportResult {
  std::vector<std::string> files;  // written, report.md first, then report.html
  std::vector<ReportImage> images; // the pictures, as drawn
  std::size_t differing_words = 0; // emulator against the 40-bit model, all runs (must be 0)
  bool stopped = false;            // a run stopped early
  std::string markdown;            // report.md's text
};

ReportResult make_report(const ReportOptions& options);  // throws std::runtime_error / InputError

}  // namespace maniac::report
