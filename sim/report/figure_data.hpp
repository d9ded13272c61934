// The numbers behind each of the report's pictures as CSV, written beside
// the PNG (NAME.csv beside NAME.png) so that a figure can be redrawn or
// checked with other tools: a line plot as one row a point of a series, a
// bar chart as one row a segment of a bar, a gas picture as one row a point
// of a snapshot.
#pragma once

#include <string>
#include <vector>

#include "sim/report/plot.hpp"
#include "sim/report/runs.hpp"

namespace maniac::report {

std::string figure_csv(const LinePlot& plot);      // series,x,y
std::string figure_csv(const StackedBars& chart);  // bar,segment,value,reference
std::string figure_csv(const std::vector<Snapshot>& snapshots);  // cycle,point,x,y,vx,vy

// NAME.png -> NAME.csv
std::string csv_name(const std::string& png_name);

}  // namespace maniac::report
