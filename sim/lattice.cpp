#include <fmt/format.h>

#include <cmath>

#include "emulator/files/input_error.hpp"
#include "sim/state.hpp"

namespace maniac::sim {

Lattice make_lattice(const Scene& s) {
  Lattice lat;
  const double width = s.right - s.left;
  // A tiny allowance so that 16 / 1.0 counts 16 columns despite rounding.
  lat.columns = static_cast<int>(std::floor(width / s.spacing + 1e-9));
  const double centre = s.axis();
  const double half_columns = 0.5 * lat.columns;
  const int rows_above = static_cast<int>(std::floor((s.gas_top - s.surface) / s.spacing + 0.5 - 1e-9));
  const int rows_below = s.prominence_height > 0 ? static_cast<int>(std::ceil(s.prominence_height / s.spacing)) : 0;

  auto inside = [&](double x, int row) {
    if (row >= 0) return true;
    const double y = s.surface + s.spacing * (row + 0.5);
    const double depth = s.surface - y;
    if (s.prominence_height <= 0 || depth >= s.prominence_height) return false;
    const double half_width = 0.5 * s.prominence_base * (1.0 - depth / s.prominence_height);
    return std::fabs(x - s.prominence_centre) < half_width;
  };
  std::vector<double> xs, ys;
  for (int row = -rows_below; row < rows_above; ++row) {
    const double y = s.surface + s.spacing * (row + 0.5);
    if (y >= s.gas_top || y <= s.bottom || y >= s.top) continue;
    for (int c = 0; c < lat.columns; ++c) {
      // Offsets are exact half-integers, symmetric about the axis, so mirror
      // partners get exactly negated coordinates when the axis is at 0.
      const double x = centre + s.spacing * (c + 0.5 - half_columns);
      if (!inside(x, row)) continue;
      xs.push_back(x);
      ys.push_back(y);
      lat.column.push_back(c);
      lat.row.push_back(row);
    }
  }
  const Location where{s.file, s.expected_points_line, 0};
  if (xs.empty()) throw InputError(where, "the gas region holds no lattice points", "a gas region larger than the spacing");
  if (s.expected_points != 0 && static_cast<int>(xs.size()) != s.expected_points)
    throw InputError(where,
                     fmt::format("the gas region holds {} lattice points but 'gas.points' {} {}", xs.size(),
                                 s.expected_points_line > 0 ? "says" : "is by default", s.expected_points),
                     "gas.points equal to the count (or 0 for no check)");
  lat.state.resize(xs.size());
  lat.state.x = xs;
  lat.state.y = ys;
  lat.state.vx.assign(xs.size(), s.velocity_x);
  lat.state.vy.assign(xs.size(), s.velocity_y);
  lat.state.mass = s.mass;
  for (const PointShift& sh : s.shifts) {
    if (sh.point < 0 || sh.point >= static_cast<int>(xs.size()))
      throw InputError({s.file, sh.line, 0}, fmt::format("gas.shift names point {}, but the gas has {} points", sh.point, xs.size()),
                       "a point index from 0");
    lat.state.x[static_cast<std::size_t>(sh.point)] += sh.dx;
    lat.state.y[static_cast<std::size_t>(sh.point)] += sh.dy;
    lat.state.vx[static_cast<std::size_t>(sh.point)] += sh.dvx;
    lat.state.vy[static_cast<std::size_t>(sh.point)] += sh.dvy;
  }
  return lat;
}

}  // namespace maniac::sim
