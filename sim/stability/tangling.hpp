// The Jacobian method: the time of the first tangled cell (J <= 0) against
// dt and against the number of points (the same vessel, gas and pressure on
// a finer lattice: spacing h, point mass h^2, so the density stays 1).
#pragma once

#include <cmath>
#include <vector>

#include "sim/scene.hpp"

namespace maniac::sim::stability {

struct TangleRow {
  double spacing = 0, dt = 0;
  int points = 0;
  int cycle = -1;  // first tangled cycle (-1: held to the end)
  double time = NAN;
  int cycles_run = 0;
};
std::vector<TangleRow> tangling(const Scene& jacobian, const std::vector<double>& spacings, const std::vector<double>& dts,
                                double time, int threads);

}  // namespace maniac::sim::stability
