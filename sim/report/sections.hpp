// The report's sections, each a function from the runs to its numbers (the
// structs below, which the tests read) and from its numbers to blocks of the
// Document. report.cpp runs the programs and calls them in order.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sim/report/document.hpp"
#include "sim/report/report.hpp"
#include "sim/report/robustness.hpp"
#include "sim/report/runs.hpp"

namespace maniac::report {

// A picture made for the report: its file name and PNG bytes (width 0: a data file beside the pictures).
struct Picture {
  std::string name, png;
  int width = 0, height = 0;
  std::string csv;  // the numbers drawn (figure_data.hpp), written beside the PNG
};

// What every section reads.
struct ReportInput {
  const ReportOptions& options;
  std::vector<std::string> profiles;  // the first is the one pictures and Figure 1 come from
  std::vector<Run> runs;              // every program on its scenes, under every profile, in the registry's order
  std::vector<int> snapshot_cycles;
  // The run of `scene` under `profile` by the first program that ran it.
  const Run& find(const std::string& scene, const std::string& profile) const;
};

// ---- sections_front.cpp ----
// The findings box: about five lines, each made from the numbers of `result`
// (timing, bands, fit, words) and the robustness study, under `profile`.
std::vector<std::string> findings_lines(const ReportResult& result, const Robustness& robustness, const std::string& profile);
// The title, the citation, the run's date, version and commit, and the findings.
void front_section(const ReportOptions& options, const std::vector<std::string>& findings, Document& doc);
void glossary_section(Document& doc);

// ---- sections_time.cpp ----
std::vector<TimingRow> timing_rows(const std::vector<Run>& runs);
std::vector<TimingBand> timing_bands(const std::vector<TimingRow>& rows);
std::vector<ClassColumn> class_columns(const std::vector<Run>& runs);
std::vector<Picture> time_pictures(const ReportInput& in);
void machine_time_section(const ReportInput& in, Document& doc, ReportResult& result);
// ---- sections_inference.cpp ----
// A description of the reported minutes fits when its rms relative residual is at most this.
inline constexpr double kFitTolerance = 0.15;
SpeedFit fit_speed(const std::vector<Run>& runs, const std::string& profile);
// fit.alone and fit.shared: (a) and (b) judged on every reading of what the
// figures leave open: each of `profiles` run, and each reported figure at five
// places within the rounding it is written to (whole minutes: half a minute
// either way), the programs that share a figure moving together.
void fit_readings(const std::vector<Run>& runs, const std::vector<std::string>& profiles, SpeedFit& fit);
void inference_section(const ReportInput& in, Document& doc, ReportResult& result);

// ---- sections_gas.cpp ----
std::vector<Figure1Row> figure1_rows(const Run& problem1, const Run& problem2, int cycles);
// Figure 1 with the band over the robustness study's readings, and its CSV
// (a Picture of width 0: a data file, not an image).
std::vector<Picture> figure1_pictures(const ReportInput& in, const Robustness& robustness);
void figure1_section(const ReportInput& in, Document& doc, const std::vector<Picture>& pictures, const Robustness& robustness,
                     ReportResult& result);
// The gas of every scene (its first program's run), the neighbour changes and
// the deviation from double, in parts for report.cpp to draw on its threads:
// the scenes shown (the first program's run of each, under the first
// profile), one scene's picture (tangled_cells: the cells drawn tangled in
// its panels, -1 when its program has no mesh), and the two plots over every
// scene (neighbour changes, the deviation from double).
std::vector<const Run*> gas_scenes(const ReportInput& in);
Picture gas_picture(const Run& run, int& tangled_cells);
std::vector<Picture> gas_plots(const ReportInput& in);
void gas_section(const ReportInput& in, Document& doc, const std::map<std::string, int>& tangled_cells);
void comparison_section(const ReportInput& in, Document& doc, ReportResult& result);
void memory_section(const ReportInput& in, Document& doc);

}  // namespace maniac::report
