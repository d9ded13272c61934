#include "sim/report/figure_data.hpp"

#include <fmt/format.h>

#include <cmath>

namespace maniac::report {

namespace {

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Shortest text that reads back as the same double; an empty field for none.
std::string number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

}  // namespace

std::string figure_csv(const LinePlot& plot) {
  std::string out = "series,x,y\n";
  for (const Series& s : plot.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) out += fmt::format("{},{},{}\n", field(s.label), number(s.x[i]), number(s.y[i]));
  return out;
}

std::string figure_csv(const StackedBars& chart) {
  std::string out = "bar,segment,value,reference\n";
  for (const Bar& b : chart.bars)
    for (std::size_t k = 0; k < b.values.size(); ++k)
      out += fmt::format("{},{},{},{}\n", field(b.label), field(k < chart.segments.size() ? chart.segments[k] : std::string()),
                         number(b.values[k]), b.reference >= 0 ? number(b.reference) : std::string());
  return out;
}

std::string figure_csv(const std::vector<Snapshot>& snapshots) {
  std::string out = "cycle,point,x,y,vx,vy\n";
  for (const Snapshot& s : snapshots)
    for (std::size_t i = 0; i < s.state.size(); ++i)
      out += fmt::format("{},{},{},{},{},{}\n", s.cycle, i, number(s.state.x[i]), number(s.state.y[i]), number(s.state.vx[i]),
                         number(s.state.vy[i]));
  return out;
}

std::string csv_name(const std::string& png_name) {
  const std::size_t dot = png_name.rfind('.');
  return (dot == std::string::npos ? png_name : png_name.substr(0, dot)) + ".csv";
}

}  // namespace maniac::report
