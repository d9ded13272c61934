#include "sim/stability/ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "sim/simulation.hpp"
#include "sim/stability/stress.hpp"

namespace maniac::sim::stability {

Growth fit_growth(const std::vector<double>& t, const std::vector<double>& y, double low, double high) {
  double n = 0, st = 0, sl = 0, stt = 0, stl = 0;
  Growth g;
  for (std::size_t i = 0; i < t.size() && i < y.size(); ++i) {
    if (!(y[i] >= low && y[i] <= high)) continue;
    const double l = std::log(y[i]);
    n += 1;
    st += t[i];
    sl += l;
    stt += t[i] * t[i];
    stl += t[i] * l;
    if (std::isnan(g.from)) g.from = t[i];
    g.to = t[i];
  }
  g.points = static_cast<int>(n);
  if (n >= 3) g.rate = (n * stl - st * sl) / (n * stt - st * st);
  return g;
}

double last_place(const Scene& scene, double x) {
  if (scene.precision == Precision::Fixed40) return std::ldexp(1.0, 6 - 39);
  return std::nextafter(x, std::numeric_limits<double>::infinity()) - x;
}

namespace {

struct Trace {
  std::vector<double> ratio;
  std::vector<State> states;
  std::string stopped;
};

Trace trace(const Scene& s, int cycles) {
  Trace out;
  auto sim = make_simulation(s);
  out.ratio.push_back(sim->record().ratio());
  out.states.push_back(sim->state());
  for (int c = 1; c <= cycles; ++c) {
    sim->step();
    if (sim->failed()) {
      out.stopped = sim->stopped();
      break;
    }
    out.ratio.push_back(sim->record().ratio());
    out.states.push_back(sim->state());
  }
  return out;
}

}  // namespace

Ensemble sensitivity(const Scene& scene_in, int members, int cycles, int threads, std::uint64_t seed) {
  Scene scene = scene_in;
  scene.record.clear();
  const Lattice lat = make_lattice(scene);
  const int n = static_cast<int>(lat.state.size());
  std::vector<Scene> scenes(static_cast<std::size_t>(members) + 1, scene);
  std::mt19937_64 rng(seed);
  for (int k = 1; k <= members; ++k) {
    const int p = static_cast<int>(rng() % static_cast<std::uint64_t>(n));
    const bool along_x = rng() % 2 == 0;
    const double v = along_x ? lat.state.x[static_cast<std::size_t>(p)] : lat.state.y[static_cast<std::size_t>(p)];
    const double d = last_place(scene, v);
    scenes[static_cast<std::size_t>(k)].shifts.push_back({p, along_x ? d : 0.0, along_x ? 0.0 : d, 0.0, 0.0, 0});
  }
  std::vector<Trace> traces(scenes.size());
  run_jobs(threads, static_cast<int>(scenes.size()),
           [&](int k) { traces[static_cast<std::size_t>(k)] = trace(scenes[static_cast<std::size_t>(k)], cycles); });

  Ensemble e;
  e.precision = scene.precision == Precision::Fixed40 ? "fixed40" : "double";
  e.members = members;
  e.cycles = cycles;
  const Trace& ref = traces[0];
  e.ratio = ref.ratio;
  for (std::size_t k = 1; k < traces.size(); ++k)
    if (!traces[k].stopped.empty()) e.stops.push_back(traces[k].stopped);
  for (std::size_t c = 0; c < ref.states.size(); ++c) {
    e.t.push_back(static_cast<double>(c) * scene.dt);
    std::vector<double> seps;
    double lo = ref.ratio[c], hi = ref.ratio[c];
    for (std::size_t k = 1; k < traces.size(); ++k) {
      if (c >= traces[k].states.size()) continue;
      const State& a = ref.states[c];
      const State& b = traces[k].states[c];
      double worst = 0;
      for (std::size_t i = 0; i < a.size(); ++i) worst = std::max({worst, std::fabs(a.x[i] - b.x[i]), std::fabs(a.y[i] - b.y[i])});
      seps.push_back(worst);
      lo = std::min(lo, traces[k].ratio[c]);
      hi = std::max(hi, traces[k].ratio[c]);
    }
    if (seps.empty()) break;
    std::nth_element(seps.begin(), seps.begin() + static_cast<std::ptrdiff_t>(seps.size() / 2), seps.end());
    e.separation.push_back(seps[seps.size() / 2]);
    e.spread.push_back(hi - lo);
  }
  e.t.resize(e.separation.size());
  for (std::size_t k = 1; k < traces.size(); ++k) {
    const State& a = ref.states.back();
    const State& b = traces[k].states.back();
    if (traces[k].states.size() == ref.states.size() && a.x == b.x && a.y == b.y && a.vx == b.vx && a.vy == b.vy) ++e.vanished;
  }
  // The exponential phase: from well above the first perturbation's size to
  // well below the spacing, where the separation saturates.
  e.lyapunov = fit_growth(e.t, e.separation, 1e-12, 1e-3);
  return e;
}

Asymmetry asymmetry(const Scene& scene_in, const std::string& label, int cycles) {
  Scene scene = scene_in;
  scene.record.clear();
  const Lattice lat = make_lattice(scene);
  std::map<std::pair<int, int>, std::size_t> at;
  for (std::size_t i = 0; i < lat.column.size(); ++i) at[{lat.column[i], lat.row[i]}] = i;
  std::vector<std::size_t> partner(lat.column.size());
  for (std::size_t i = 0; i < lat.column.size(); ++i) partner[i] = at.at({lat.columns - 1 - lat.column[i], lat.row[i]});
  const double axis2 = 2 * scene.axis();
  Asymmetry a;
  a.label = label;
  auto sim = make_simulation(scene);
  for (int c = 0; c <= cycles; ++c) {
    if (c > 0) {
      sim->step();
      if (sim->failed()) break;
    }
    const State s = sim->state();
    double worst = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      worst = std::max({worst, std::fabs(s.x[i] + s.x[partner[i]] - axis2), std::fabs(s.y[i] - s.y[partner[i]])});
    a.t.push_back(c * scene.dt);
    a.largest.push_back(worst);
  }
  // From ten times the first asymmetry the run shows (the 40-bit floor or a
  // last place of double) to well below the spacing.
  double first = 0;
  for (double v : a.largest)
    if (v > 0) {
      first = v;
      break;
    }
  if (first > 0) a.growth = fit_growth(a.t, a.largest, 10 * first, 1e-3);
  return a;
}

}  // namespace maniac::sim::stability
