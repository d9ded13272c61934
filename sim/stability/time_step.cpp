#include "sim/stability/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "sim/plan.hpp"
#include "sim/simulation.hpp"
#include "sim/stability/ensemble.hpp"
#include "sim/stability/stress.hpp"

namespace maniac::sim::stability {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Displacement of each point from its lattice site (minimum image when periodic).
double displacement(const Geometry& g, double now, double site, bool along_x) {
  double d = now - site;
  if (along_x && g.periodic_x) d = wrap_difference(d, g.period_x);
  if (!along_x && g.periodic_y) d = wrap_difference(d, g.period_y);
  return d;
}

}  // namespace

SoundSpeed calibrate_sound_speed(const Scene& lattice_scene, double amplitude, double dt) {
  Scene s = lattice_scene;
  s.dt = dt;
  s.record.clear();
  const Lattice lat = make_lattice(s);
  const double height = s.top - s.bottom;
  const double k = 2 * std::numbers::pi / height;
  s.shifts.clear();
  for (std::size_t i = 0; i < lat.state.size(); ++i)
    s.shifts.push_back({static_cast<int>(i), 0.0, amplitude * std::sin(k * (lat.state.y[i] - s.bottom)), 0.0, 0.0, 0});
  NeighbourPlan plan(s);
  const Geometry& g = plan.run().geometry;
  const auto mode = [&] {
    const State& st = plan.run().state;
    double sum = 0;
    for (std::size_t i = 0; i < st.size(); ++i)
      sum += displacement(g, st.y[i], lat.state.y[i], false) * std::sin(k * (lat.state.y[i] - s.bottom));
    return 2 * sum / static_cast<double>(st.size());
  };
  SoundSpeed out;
  out.amplitude = amplitude;
  out.wavelength = height;
  out.dt = dt;
  out.c_estimate = std::sqrt(s.a / s.mass);  // the long-wave limit: the diagonal bonds cancel for a longitudinal wave (docs/method.md)
  double before = mode();
  for (int c = 1; c < 100000; ++c) {
    plan.step();
    const double now = mode();
    if (now <= 0) {
      out.quarter_period = dt * (c - 1 + before / (before - now));  // linear between the two cycles
      break;
    }
    before = now;
  }
  out.c = out.quarter_period > 0 ? (std::numbers::pi / (2 * out.quarter_period)) / k : NAN;
  return out;
}

std::vector<EnergyErrorRow> leapfrog_energy_error(const Scene& lattice_scene, double amplitude, const std::vector<double>& dts,
                                                  double time) {
  Scene s = lattice_scene;
  s.record = {Diagnostic::Energy, Diagnostic::NeighbourChanges};
  s.shifts.clear();
  const double at_rest = NeighbourPlan(s).record().energy;
  const Lattice lat = make_lattice(s);
  const double k = 2 * std::numbers::pi / (s.top - s.bottom);
  for (std::size_t i = 0; i < lat.state.size(); ++i)
    s.shifts.push_back({static_cast<int>(i), 0.0, amplitude * std::sin(k * (lat.state.y[i] - s.bottom)), 0.0, 0.0, 0});
  std::vector<EnergyErrorRow> rows;
  for (double dt : dts) {
    s.dt = dt;
    NeighbourPlan plan(s);
    const double e0 = plan.record().energy;
    EnergyErrorRow row{dt, static_cast<int>(std::lround(time / dt)), 0.0, 0};
    for (int c = 0; c < row.cycles; ++c) {
      plan.step();
      const Record r = plan.record();
      row.error = std::max(row.error, std::abs(r.energy - e0));
      row.neighbour_changes = r.neighbour_changes;
    }
    row.error /= e0 - at_rest;
    rows.push_back(row);
  }
  return rows;
}

LatticeThreshold lattice_threshold(const Scene& lattice_scene, double amplitude, int cycles, int bisections) {
  Scene s = lattice_scene;
  s.record.clear();
  const Lattice lat = make_lattice(s);
  s.shifts.clear();
  for (std::size_t i = 0; i < lat.state.size(); ++i)
    s.shifts.push_back({static_cast<int>(i), 0.0, lat.row[i] % 2 == 0 ? amplitude : -amplitude, 0.0, 0.0, 0});
  LatticeThreshold out;
  out.amplitude = amplitude;
  out.cycles = cycles;
  const auto growth = [&](double dt) {
    s.dt = dt;
    NeighbourPlan plan(s);
    const Geometry& g = plan.run().geometry;
    double worst = 0;
    for (int c = 0; c < cycles; ++c) {
      plan.step();
      const State& st = plan.run().state;
      double sum = 0;
      for (std::size_t i = 0; i < st.size(); ++i)
        sum += displacement(g, st.y[i], lat.state.y[i], false) * (lat.row[i] % 2 == 0 ? 1.0 : -1.0);
      const double a = std::fabs(sum / static_cast<double>(st.size())) / amplitude;
      if (!(a < 1e6)) return kInf;
      worst = std::max(worst, a);
    }
    return worst;
  };
  const auto unstable = [](double g) { return !(g < 10); };
  double lo = 0.5, hi = 1.5;
  out.tried.push_back({lo, growth(lo)});
  out.tried.push_back({hi, growth(hi)});
  if (unstable(out.tried[0].second) || !unstable(out.tried[1].second)) {
    out.stable_dt = NAN;
    out.unstable_dt = NAN;
    return out;
  }
  for (int b = 0; b < bisections; ++b) {
    const double mid = 0.5 * (lo + hi);
    const double g = growth(mid);
    out.tried.push_back({mid, g});
    (unstable(g) ? hi : lo) = mid;
  }
  out.stable_dt = lo;
  out.unstable_dt = hi;
  std::sort(out.tried.begin(), out.tried.end());
  return out;
}

double noise_growth(const Scene& lattice_scene, double noise, double dt, double time) {
  Scene s = lattice_scene;
  s.record.clear();
  s.dt = dt;
  const Lattice lat = make_lattice(s);
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(-noise, noise);
  s.shifts.clear();
  for (std::size_t i = 0; i < lat.state.size(); ++i) {
    const double dx = u(rng), dy = u(rng);
    s.shifts.push_back({static_cast<int>(i), dx, dy, 0.0, 0.0, 0});
  }
  NeighbourPlan plan(s);
  const Geometry& g = plan.run().geometry;
  std::vector<double> t, worst;
  const int cycles = static_cast<int>(std::lround(time / dt));
  for (int c = 1; c <= cycles; ++c) {
    plan.step();
    const State& st = plan.run().state;
    double w = 0;
    for (std::size_t i = 0; i < st.size(); ++i)
      w = std::max(w, std::hypot(displacement(g, st.x[i], lat.state.x[i], true), displacement(g, st.y[i], lat.state.y[i], false)));
    t.push_back(c * dt);
    worst.push_back(w);
  }
  return fit_growth(t, worst, 10 * noise, 0.1).rate;
}

std::vector<StepRow> step_sweep(const Scene& scene, const std::vector<double>& dts, double time, int threads) {
  std::vector<StepRow> rows(dts.size());
  run_jobs(threads, static_cast<int>(dts.size()), [&](int k) {
    StepRow& row = rows[static_cast<std::size_t>(k)];
    Scene s = scene;
    s.dt = dts[static_cast<std::size_t>(k)];
    s.precision = Precision::Double;
    s.record = {Diagnostic::Energy, Diagnostic::MinDistance};
    row.dt = s.dt;
    row.cycles = static_cast<int>(std::lround(time / s.dt));
    const RunSummary r = run_scene(s, row.cycles);
    row.double_stop = r.stopped;
    row.rmin = kInf;
    for (const Record& rec : r.records) row.rmin = std::min(row.rmin, rec.min_distance);
    const Record& end = r.records.back();
    row.energy_error = std::fabs(end.energy - r.records.front().energy) / (end.e1 + end.e2);
    row.ratio = end.ratio();
    if (!r.stopped.empty()) row.energy_error = NAN;
    Scene f = s;
    f.precision = Precision::Fixed40;
    f.record.clear();
    try {
      const RunSummary r40 = run_scene(f, row.cycles);
      row.fixed40 = r40.failed ? r40.stopped : "ran";
    } catch (const std::exception& e) {
      row.fixed40 = e.what();  // a value that does not fit its scale
    }
  });
  return rows;
}

}  // namespace maniac::sim::stability
