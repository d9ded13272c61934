// Sensitivity and symmetry: runs whose initial positions differ by one unit
// in the last place. How fast the separation grows (a Lyapunov estimate),
// how widely E1/E2 spreads at cycles 36 and 100 (is the report's "extremely
// regular" ratio a property of the flow or of one run?), and how the
// left-right asymmetry of the centred prominence grows.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace maniac::sim::stability {

// A slope fitted to ln(y) against t where y lies in [low, high].
struct Growth {
  double rate = NAN;  // per unit time
  double from = NAN, to = NAN;  // the window's times
  int points = 0;
};
Growth fit_growth(const std::vector<double>& t, const std::vector<double>& y, double low, double high);

// One last place of a position: the next double above x, or one bit of the
// 40-bit model's position word (2^-33 at its scale 2^6).
double last_place(const Scene& scene, double x);

struct Ensemble {
  std::string precision;
  int members = 0, cycles = 0;
  std::vector<double> t;
  std::vector<double> ratio;  // E1/E2 of the unperturbed run
  std::vector<double> separation;  // per cycle: the median over members of the largest position difference
  std::vector<double> spread;      // per cycle: (max - min) of E1/E2 over the members and the unperturbed run
  std::vector<std::string> stops;  // members that stopped early
  int vanished = 0;  // members the rounding brought back onto the unperturbed run (separation 0 at the end)
  Growth lyapunov;
  double at(const std::vector<double>& v, int cycle) const {
    return cycle < static_cast<int>(v.size()) ? v[static_cast<std::size_t>(cycle)] : NAN;
  }
};
// Member k moves one coordinate of one point (drawn from `seed`) by one last place.
Ensemble sensitivity(const Scene& scene, int members, int cycles, int threads, std::uint64_t seed);

struct Asymmetry {
  std::string label;
  std::vector<double> t, largest;  // max over points of |x_i + x_mirror(i) - 2 axis| and |y_i - y_mirror(i)|
  Growth growth;
};
// The scene as given (its precision, its shifts).
Asymmetry asymmetry(const Scene& scene, const std::string& label, int cycles);

}  // namespace maniac::sim::stability
