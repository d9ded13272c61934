#include "sim/stability/stress.hpp"

#include <fmt/format.h>

#include <cmath>

namespace maniac::sim::stability {

std::string Table::markdown() const {
  std::string out = "|";
  for (const auto& h : header) out += " " + h + " |";
  out += "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& row : rows) {
    out += "|";
    for (const auto& c : row) out += " " + c + " |";
    out += "\n";
  }
  return out;
}

Scene scene_named(const std::string& name) { return load_scene(resolve_scene_path(name)); }

std::string sci(double v, int digits) {
  if (std::isnan(v)) return "-";
  return fmt::format("{:.{}e}", v, digits);
}
std::string fix(double v, int digits) {
  if (std::isnan(v)) return "-";
  return fmt::format("{:.{}f}", v, digits);
}

}  // namespace maniac::sim::stability
