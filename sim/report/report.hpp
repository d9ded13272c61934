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

#include "sim/report/document.hpp"
#include "sim/report/pool.hpp"

namespace maniac::report {

struct ReportOptions {
  std::string out = "out";
  int cycles = 100;
  std::string profile = "all";  // a profile name, or all (maniac, ias)
  int jobs = 2;                 // runs at once
  // Scenes of one's own (files or sim/scenes names), run by every program
  // that takes them, beside the report's own; `sets` (KEY=VALUE) apply to them.
  std::vector<std::string> scenes, sets;
  // The points of every run under the first profile, every snapshot_every
  // cycles and at the end (sim/snapshots.hpp); empty: none.
  std::string snapshots;
  int snapshot_every = 10;
  // The front matter's: when the run was made and by which build (`maniac --version`); empty: not given.
  std::string date, version, commit;
  // Called as the work goes on (from the runs' threads, one call at a time):
  // (share of the work done, 0-1; the run that advanced it).
  std::function<void(double, const std::string&)> progress;
};

struct ReportImage {
  std::string name;  // file name in the output folder
  int width = 0, height = 0;
};

// The numbers behind the tables (sections.hpp makes them).
struct TimingRow {        // "Machine time per cycle"
  std::string program, scene, profile;
  int cycles = 0;         // cycles 1-N run
  double minutes = 0;     // a cycle, their mean
  double reported = 0;    // the 1953 figure
  double total_minutes = 0;
};
struct TimingBand {       // programs that run the same scene: the central estimate to the upper bound
  std::string scene, profile, low_program, high_program;
  double low = 0, high = 0, reported = 0;  // minutes a cycle
  int programs = 0;
};
struct ClassColumn {      // "Where the time goes": one run
  std::string run;        // "scene (profile)"
  std::vector<double> seconds, orders;  // a cycle, by time class, then the fetches
  double total_seconds = 0;
};
struct Figure1Row {       // E1/E2 and the cycle's machine time, problems 1 and 2
  int cycle = 0;
  double ratio_emulated[2], ratio_double[2], seconds[2];  // NaN where there is none
};

// One description of the reported minutes over the readings of what they
// leave open: on how many readings it fits, and its rms residual's range.
struct FitVerdict {
  int fits = 0, readings = 0;
  int possible = 0;          // readings where it can describe the figures (three programs, its terms positive)
  double low = 0, high = 0;  // the rms residual, its least and greatest over those
  // "fits" (on every reading), "does not fit" (on none), or "is undecided"
  // (on some): never a verdict that one reading alone decides.
  std::string word() const;
};

// The reported minutes against the emulated ones (sections_inference.cpp).
struct SpeedFit {
  struct Point {
    std::string program, scene;
    double emulated = 0, reported = 0;  // seconds a cycle
    double residual_alone = 0, residual = 0;  // (reported - fitted) / reported, fits (a) and (b)
    std::string reported_by;            // whose figure: programs with the same source and figure share it
  };
  std::string profile;
  std::vector<Point> points;          // one a program with a reported time
  double f_alone = 0, rms_alone = 0;  // (a) reported = f x emulated
  double f = 0, c = 0, rms = 0;       // (b) reported = f x emulated + C
  // (a) and (b) over the readings (fit_readings): every profile run, and
  // each reported figure anywhere within its rounding.
  FitVerdict alone, shared;
  std::string readings;  // what the readings were, in words
};

struct ReportResult {
  std::vector<std::string> files;  // written, report.md first, then report.html (the snapshots not among them)
  std::vector<ReportImage> images; // the pictures, as drawn
  std::size_t differing_words = 0; // emulator against the 40-bit model, all runs (must be 0)
  bool stopped = false;            // a run stopped early
  std::string markdown;            // report.md's text
  std::vector<TimingRow> timing;
  std::vector<TimingBand> bands;
  std::vector<ClassColumn> classes;
  std::vector<Figure1Row> figure1;
  SpeedFit fit;
  std::vector<std::string> findings;  // the front matter's box, a line each
  Document document;                  // what report.md and report.html were rendered from
  // Each part of the job (a run, a reading of the robustness study, the
  // pictures ...): its thread's CPU and its wall span from the job's start.
  std::vector<JobTime> work;
};

// The cycles the gas pictures show for a run of `cycles`: 0, 12, 24, 36 and 100 as far as it goes, and its last.
std::vector<int> snapshot_cycles(int cycles);
ReportResult make_report(const ReportOptions& options);  // throws std::runtime_error / InputError
// The names a report folder holds (report.md, report.html, its pictures): an
// old folder holding only these is replaced whole, anything else refuses it.
bool is_report_file(const std::string& name);

}  // namespace maniac::report
