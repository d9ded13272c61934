#include "sim/programs/picture_frame.hpp"

#include <fmt/format.h>

#include <map>

namespace maniac::sim {

const char* side_name(WallModel w) {
  switch (w) {
    case WallModel::Mirror: return "mirror (solid line)";
    case WallModel::Reflect: return "reflecting (solid line)";
    case WallModel::Open: return "open (dashed: no wall)";
    case WallModel::Periodic: return "periodic (dotted: joined to the opposite side)";
  }
  return "?";
}

std::string PictureFrame::key() const {
  // The sides grouped by kind, each kind where it first comes in the order left, right, bottom, top.
  const std::pair<const char*, WallModel> named[] = {{"left", sides.left}, {"right", sides.right}, {"bottom", sides.bottom}, {"top", sides.top}};
  std::vector<WallModel> kinds;
  std::map<WallModel, std::vector<std::string>> which;
  for (const auto& [name, w] : named) {
    if (which[w].empty()) kinds.push_back(w);
    which[w].push_back(name);
  }
  std::vector<std::string> groups;
  for (WallModel w : kinds) {
    const std::vector<std::string>& n = which[w];
    std::string names = n.size() == 4 ? "all four" : n.back();
    if (n.size() > 1 && n.size() < 4) names = fmt::format("{} and {}", fmt::join(n.begin(), n.end() - 1, ", "), n.back());
    groups.push_back(fmt::format("{} {}", names, side_name(w)));
  }
  std::string out = fmt::format("sides: {}", fmt::join(groups, ", "));
  if (!outline.empty()) out += fmt::format("; grey dashes: the {}", outline_is);
  if (!by_speed && !point_is.empty()) out += "; each a " + point_is;
  out += "; " + colour_is;
  return out;
}

PictureFrame vessel_frame(const Scene& s) {
  PictureFrame f;
  f.left = s.left, f.right = s.right, f.bottom = s.bottom, f.top = s.top;
  f.sides = s.walls;
  // The outline of the gas at the start, where it has one: none when the
  // lattice fills the vessel (a periodic block), the triangle only when there is one.
  const bool prominence = s.prominence_base > 0 && s.prominence_height > 0;
  if (prominence || s.surface > s.bottom || s.gas_top < s.top) {
    const double half = 0.5 * s.prominence_base, c = s.prominence_centre;
    f.outline = {{s.left, s.gas_top}, {s.left, s.surface}};
    if (prominence) f.outline.insert(f.outline.end(), {{c - half, s.surface}, {c, s.surface - s.prominence_height}, {c + half, s.surface}});
    f.outline.insert(f.outline.end(), {{s.right, s.surface}, {s.right, s.gas_top}});
    f.outline_is = prominence ? "gas at cycle 0 (its flat surface and the triangular prominence below it)" : "gas at cycle 0 (its flat surface)";
  }
  f.x_ticks = {s.left, s.axis(), s.right};
  f.y_ticks = {s.bottom, s.surface, s.top};
  return f;
}

}  // namespace maniac::sim
