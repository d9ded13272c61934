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
  bool markers = false;  // a dot at each point, no line (measured values beside a computed curve)
};

// A shaded range between two curves (a band of readings), drawn under the series.
struct Shade {
  std::string label;
  std::vector<double> x, low, high;  // points with a non-finite bound are skipped (the shade breaks)
  Colour colour;
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  int width = 900, height = 560;
  bool log_y = false;  // decades on the y axis; points with y <= 0 are skipped
  bool legend_left = false;  // the legend in the upper left corner (else the upper right)
  std::vector<Shade> shades{};
  // A second x axis along the top, in other units: x2 = x * x2_per_x (e.g. flow time from cycles).
  std::string x2_label{};
  double x2_per_x = 0;  // 0: no second axis
  double y_max = 0;     // > 0: the y axis ends there (what lies above is clipped; linear axes only)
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

// A tick's label on a linear axis whose ticks are `step` apart.
std::string tick_label(double v, double step);

// "Nice" tick positions covering [lo, hi] (about `target` of them).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

// PNG file contents. Throws std::runtime_error if cairo fails.
std::string render_png(const LinePlot& plot);
std::string render_png(const StackedBars& chart);

}  // namespace maniac::report
