// A small plotting helper on cairo for the report: line plots (axes, ticks,
// lines, legend) and stacked bar charts, rendered to PNG bytes in memory so
// that the caller writes them atomically.
#pragma once

#include <string>
#include <vector>

#include "sim/report/canvas.hpp"

namespace maniac::report {

struct Series {
  std::string label;
  std::vector<double> x, y;  // points with a non-finite y are skipped (the line breaks)
  Colour colour;
  bool dashed = false;
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  int width = 900, height = 560;
  bool log_y = false;  // decades on the y axis; points with y <= 0 are skipped
  bool legend_left = false;  // the legend in the upper left corner (else the upper right)
};

struct Bar {
  std::string label;           // under the bar
  std::vector<double> values;  // one per segment, stacked from the bottom
  double reference = -1;       // drawn as a dashed mark across the bar when >= 0
};

struct StackedBars {
  std::string title, y_label;
  std::vector<std::string> segments;  // legend labels, in stacking order
  std::string reference_label;        // the legend's entry for the bars' reference marks
  std::vector<Bar> bars;
  int width = 900, height = 560;
};

// "Nice" tick positions covering [lo, hi] (about `target` of them).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

// PNG file contents. Throws std::runtime_error if cairo fails.
std::string render_png(const LinePlot& plot);
std::string render_png(const StackedBars& chart);

}  // namespace maniac::report
