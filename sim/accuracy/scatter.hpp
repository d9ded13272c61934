// Work-precision diagrams: log-log scatter plots on cairo (marker per point,
// a thin line through each family, a dashed step line for the Pareto front),
// rendered to PNG bytes so the caller writes them atomically. The report's
// line plots are sim/report/plot.hpp; this adds what they do not draw.
#pragma once

#include <string>
#include <vector>

#include "sim/report/plot.hpp"

namespace maniac::accuracy {

struct ScatterSeries {
  std::string label;
  std::vector<double> x, y;  // non-positive or non-finite points are left out (log axes)
  report::Colour colour;
  std::vector<std::string> labels{};  // one per point, written beside it (e.g. its dt); may be empty
};

struct Scatter {
  std::string title, x_label, y_label;
  std::vector<ScatterSeries> series;
  std::vector<double> front_x, front_y;  // the Pareto front, drawn as steps; may be empty
  std::vector<double> floor_y;           // horizontal dotted lines (a reference's own error); may be empty
  std::vector<report::Colour> floor_colours;  // one per floor line; empty: all grey
  std::string floor_label;
  bool log_y = true;
  int width = 980, height = 620;
};

std::string render_scatter_png(const Scatter& plot);  // throws std::runtime_error if cairo fails

}  // namespace maniac::accuracy
