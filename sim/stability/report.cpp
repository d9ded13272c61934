#include "sim/stability/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "sim/report/plot.hpp"
#include "sim/state.hpp"
#include "sim/stability/encounters.hpp"
#include "sim/stability/ensemble.hpp"
#include "sim/stability/faults.hpp"
#include "sim/stability/long_run.hpp"
#include "sim/stability/stale.hpp"
#include "sim/stability/tangling.hpp"
#include "sim/stability/time_step.hpp"

namespace maniac::sim::stability {

namespace {

std::string dt_name(double dt) {
  const double inv = 1.0 / dt;
  if (std::fabs(inv - std::round(inv)) < 1e-9) return fmt::format("1/{}", std::lround(inv));
  return fmt::format("{:.4g}", dt);
}

std::vector<double> log10_of(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v) out.push_back(x > 0 ? std::log10(x) : NAN);
  return out;
}

std::string plot(StabilityReport& rep, const std::string& name, const report::LinePlot& p) {
  rep.files.push_back({name, report::render_png(p)});
  return fmt::format("![{}]({})\n\n", p.title, name);
}

report::Series series(const std::string& label, std::vector<double> x, std::vector<double> y, std::size_t colour, bool dashed = false) {
  return {label, std::move(x), std::move(y), report::palette(colour), dashed};
}

// ---- the cases ---------------------------------------------------------------

std::string long_runs_section(const Options& o, StabilityReport& rep, int emulated_cycles) {
  const Scene p1 = scene_named("problem1");
  const int native = o.quick ? 2000 : 100000, fixed = o.quick ? 500 : 10000;
  std::vector<Drift> runs(2);
  run_jobs(o.threads, 2, [&](int k) {
    Scene s = p1;
    s.precision = k == 0 ? Precision::Double : Precision::Fixed40;
    runs[static_cast<std::size_t>(k)] = long_run(s, k == 0 ? native : fixed, k == 0 ? native / 500 : fixed / 500);
  });
  std::string md = "### Long runs\n\nProblem 1 at dt = 1/16, run on far beyond the report's 100 cycles (the gas fills the vessel and "
                   "rings). Energy change per cycle, split exactly into the jump of the pair potential when lists switch and the "
                   "rest (integration under fixed lists, the work of the one-sided forces).\n\n";
  Table t{{"precision", "cycles run", "stopped", "E(0)", "E(end) - E(0)", "switching, per cycle", "rest, per cycle",
           "mean abs switching jump", "mean abs rest", "cycles with a switch", "momentum change px, py",
           "of it by switching"},
          {}};
  for (const Drift& d : runs)
    t.rows.push_back({d.precision, std::to_string(d.cycles_run), d.stopped.empty() ? "no" : d.stopped, fix(d.energy0, 4),
                      sci(d.energy_end - d.energy0), sci(d.per_cycle(d.switching)), sci(d.per_cycle(d.rest)),
                      sci(d.per_cycle(d.switching_abs)), sci(d.per_cycle(d.rest_abs)), std::to_string(d.switching_cycles),
                      fmt::format("{}, {}", sci(d.momentum_total[0]), sci(d.momentum_total[1])),
                      fmt::format("{}, {}", sci(d.momentum_switching[0]), sci(d.momentum_switching[1]))});
  md += t.markdown() + "\n";

  // The dt split: the same physical time at three steps, for the 1953
  // one-sided forces and for the symmetrised variant (forces the gradient of
  // the pair potential while the lists hold).
  // Short enough that the runs at the three steps are still the same flow
  // (separations grow about e^(2t), see Sensitivity).
  const double window = 3.0;
  const std::vector<double> dts = {1.0 / 16, 1.0 / 32, 1.0 / 64};
  const std::vector<ForceVariant> variants = {ForceVariant::OneSided, ForceVariant::Either};
  std::vector<Drift> split(dts.size() * variants.size());
  run_jobs(o.threads, static_cast<int>(split.size()), [&](int k) {
    Scene s = p1;
    s.variant = variants[static_cast<std::size_t>(k) / dts.size()];
    s.dt = dts[static_cast<std::size_t>(k) % dts.size()];
    split[static_cast<std::size_t>(k)] = long_run(s, static_cast<int>(std::lround(window / s.dt)), 0);
  });
  md += fmt::format("The same split per unit time, double precision, to t = {} at three steps, with the 1953 one-sided forces and "
                    "with the symmetrised `either` variant (a pair acts if either has the other among its eight; then the force is "
                    "the gradient of the pair potential while the lists hold, so the rest is the integrator's). The last column is "
                    "the abs rest per unit time over that of the next smaller dt: 4 for a second-order error, 1 for a part the step "
                    "does not control.\n\n", window);
  Table ts{{"forces", "dt", "cycles", "stopped", "switching / time", "rest / time", "abs switching / time", "abs rest / time",
            "abs rest / time against the next dt"},
           {}};
  const auto abs_rate = [&](std::size_t k) { return split[k].rest_abs / (split[k].cycles_run * split[k].dt); };
  for (std::size_t k = 0; k < split.size(); ++k) {
    const Drift& d = split[k];
    const double T = d.cycles_run * d.dt;
    const bool last = k % dts.size() == dts.size() - 1;
    ts.rows.push_back({k < dts.size() ? "one-sided" : "either", dt_name(d.dt), std::to_string(d.cycles_run), d.stopped.empty() ? "no" : d.stopped,
                       sci(d.switching / T), sci(d.rest / T), sci(d.switching_abs / T), sci(abs_rate(k)),
                       last ? "-" : fix(abs_rate(k) / abs_rate(k + 1), 2)});
  }
  md += ts.markdown() + "\n";

  if (emulated_cycles > 0) {
    const EmulatedLongRun e = emulated_long_run(p1, emulated_cycles, std::max(1, emulated_cycles / 10));
    md += fmt::format("On the emulated machine (`maniac` profile): {} cycles asked, {} printed (cycle 0 included); the machine: {} "
                      "(its cycle {}, point {}); the native 40-bit model: {}; E1, E2 differing from the model in {} cycles; {} position "
                      "dumps, {} words differing; {:.3g} orders, {:.1f} h of machine time. {}\n\n",
                      e.cycles_asked, e.cycles_printed, e.machine_stop, e.machine_cycle, e.machine_point,
                      e.model_stop.empty() ? "no overflow" : e.model_stop, e.e_differing, e.dumps, e.dump_words_differing,
                      static_cast<double>(e.orders), e.machine_seconds / 3600,
                      e.e_differing == 0 && e.dump_words_differing == 0 ? "Word for word the model's run, so its drift is the row above."
                                                                        : "The emulated run is NOT the model's.");
    if (e.e_differing != 0 || e.dump_words_differing != 0 || e.machine_cycle != e.model_cycle || e.machine_point != e.model_point)
      rep.failures.push_back("long run: the emulator differs from the 40-bit model");
  }
  report::LinePlot p{"Problem 1, double, dt = 1/16: energy change", "t", "E(t) - E(0)", {}};
  p.series.push_back(series("total", runs[0].t, runs[0].energy_change, 0));
  p.series.push_back(series("switching jumps (summed)", runs[0].t, runs[0].switching_change, 1, true));
  std::vector<double> rest(runs[0].t.size());
  for (std::size_t i = 0; i < rest.size(); ++i) rest[i] = runs[0].energy_change[i] - runs[0].switching_change[i];
  p.series.push_back(series("rest", runs[0].t, rest, 2));
  md += plot(rep, "stability-energy.png", p);
  return md;
}

std::string time_step_section(const Options& o, StabilityReport&) {
  const Scene lattice = scene_named("stress-lattice");
  const SoundSpeed c = calibrate_sound_speed(lattice, 0.01, 1.0 / 64);
  Scene manhattan = lattice;
  manhattan.metric = Metric::Manhattan;
  const SoundSpeed cm = calibrate_sound_speed(manhattan, 0.01, 1.0 / 64);
  const LatticeThreshold th = lattice_threshold(lattice, 1e-4, o.quick ? 40 : 200, o.quick ? 6 : 12);
  std::string md = "### Time step\n\n";
  md += fmt::format("Sound speed: a standing longitudinal wave (amplitude {}, wavelength {}) on the periodic lattice "
                    "(`stress-lattice`, Euclidean ranking), dt = {}: first zero of the mode at t = {:.4f}, so c = omega / k = "
                    "{:.4f} spacings per unit time (the long-wave estimate sqrt(a / m) in docs/method.md is {:.4f}). The same wave with the "
                    "1953 ranking (|dx| + |dy|) first crosses zero at t = {:.4f}: the deformation switches the diagonal and the "
                    "axial neighbours at once, and there is no wave to time.\n\n",
                    c.amplitude, c.wavelength, dt_name(c.dt), c.quarter_period, c.c, c.c_estimate, cm.quarter_period);
  md += fmt::format("Leapfrog threshold: the shortest longitudinal standing wave (rows alternately +-{} along y, the lattice's "
                    "highest frequency), held {} cycles, unstable once its amplitude passes 10 times the start: stable at dt = "
                    "{:.4f}, unstable at dt = {:.4f}: Courant number C = c dt / h between {:.3f} and {:.3f}.\n\n",
                    th.amplitude, th.cycles, th.stable_dt, th.unstable_dt, c.c * th.stable_dt, c.c * th.unstable_dt);
  const double g16 = noise_growth(lattice, 1e-8, 1.0 / 16, 12.0), g64 = noise_growth(lattice, 1e-8, 1.0 / 64, 12.0);
  md += fmt::format("Below that threshold the lattice is still not stable: random displacements of 1e-8 grow at {:.3f} per unit "
                    "time with dt = 1/16 and {:.3f} with dt = 1/64 (fitted while the largest lies between 1e-7 and 0.1): a "
                    "physical instability (a lattice held only by repulsion has no shear stiffness to spare), not the step's.\n\n",
                    g16, g64);
  const std::vector<double> energy_dts = o.quick ? std::vector<double>{1.0 / 16, 1.0 / 32}
                                                 : std::vector<double>{1.0 / 8, 1.0 / 16, 1.0 / 32, 1.0 / 64, 1.0 / 128};
  const auto energy = leapfrog_energy_error(lattice, 0.01, energy_dts, 16.0);
  md += "The leapfrog's own energy error, without switching or one-sided forces: the same standing wave (amplitude 0.01) to "
        "t = 16, about one period; the largest |E(t) - E(0)| over the run against the wave's energy, and the order between "
        "successive dt (2 for a second-order method).\n\n";
  Table et{{"dt", "C = c dt / h", "cycles", "max abs(E(t) - E(0)) / wave energy", "order against the previous dt",
            "points whose lists changed"},
           {}};
  for (std::size_t i = 0; i < energy.size(); ++i) {
    const EnergyErrorRow& r = energy[i];
    et.rows.push_back({dt_name(r.dt), fix(c.c * r.dt, 4), std::to_string(r.cycles), fmt::format("{:.3e}", r.error),
                       i == 0 ? "-" : fix(std::log2(energy[i - 1].error / r.error), 2), std::to_string(r.neighbour_changes)});
  }
  md += et.markdown() + "\n";
  const Scene p1 = scene_named("problem1");
  std::vector<double> dts;
  for (double m : {1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 20.0, 24.0, 32.0}) dts.push_back(m / 16);
  if (o.quick) dts = {1.0 / 16, 0.25, 1.0, 1.5};
  const auto rows = step_sweep(p1, dts, 6.25, o.threads);
  md += "Problem 1 to t = 6.25 (the report's 100 cycles at dt = 1/16) at larger steps; the energy error is measured against the "
        "kinetic energy the gas has gained by then.\n\n";
  Table t{{"dt", "C = c dt / h", "cycles", "double", "smallest distance", "abs(E(T) - E(0)) / (E1 + E2)", "E1/E2 at T", "40-bit model"}, {}};
  for (const StepRow& r : rows)
    t.rows.push_back({dt_name(r.dt), fix(c.c * r.dt, 3), std::to_string(r.cycles), r.double_stop.empty() ? "ran" : r.double_stop,
                      fix(r.rmin, 3), sci(r.energy_error), fix(r.ratio, 4), r.fixed40});
  md += t.markdown() + "\n";
  return md;
}

std::string encounters_section(const Options&, StabilityReport& rep) {
  std::string md = "### Close encounters\n\n";
  Table t{{"scene", "cycles", "double", "nearest neighbour (double)", "first cycle nearer than a/64 (double)", "40-bit model",
           "emulated program (stop on overflow)", "machine's cycle, point", "the program without the overflow stop"},
          {}};
  for (const char* name : {"stress-coincident", "stress-wall"}) {
    const Scene s = scene_named(name);
    const Encounter e = close_encounter(s, s.cycles, true);
    t.rows.push_back({name, std::to_string(e.cycles), e.double_stop.empty() ? "finite to the end" : e.double_stop, sci(e.double_rmin),
                      std::to_string(e.double_predicted), e.model_overflowed ? e.model_message : "no overflow", e.machine_stop,
                      fmt::format("{}, {}", e.machine_cycle, e.machine_point),
                      fmt::format("{} ({} orders overflowed, {} cycles printed)", e.unchecked_stop, e.unchecked_overflows, e.unchecked_cycles)});
    if (!e.model_overflowed || e.machine_cycle != e.model_cycle || e.machine_point != e.model_point)
      rep.failures.push_back(fmt::format("{}: the machine's stop (cycle {}, point {}) is not the model's (cycle {}, point {})", name,
                                         e.machine_cycle, e.machine_point, e.model_cycle, e.model_point));
  }
  md += t.markdown() + "\n";
  return md;
}

std::string sensitivity_section(const Options& o, StabilityReport& rep) {
  const Scene p1 = scene_named("problem1");
  const int members = o.quick ? 4 : 16, cycles = o.quick ? 100 : 300;
  std::vector<Ensemble> es(2);
  for (int k = 0; k < 2; ++k) {
    Scene s = p1;
    s.precision = k == 0 ? Precision::Double : Precision::Fixed40;
    es[static_cast<std::size_t>(k)] = sensitivity(s, members, cycles, o.threads, 1953);
  }
  std::string md = fmt::format("### Sensitivity\n\nProblem 1, {} members, each with one coordinate of one point (drawn with seed 1953) "
                               "moved by one unit in the last place (double: the next double; 40-bit: one bit of the position "
                               "word, 2^-33), {} cycles. Separation: the median over members of the largest coordinate "
                               "difference from the unperturbed run; the growth rate is fitted to its logarithm between 1e-12 "
                               "and 1e-3.\n\n",
                               members, cycles);
  Table t{{"precision", "growth rate (per unit time)", "fit window t", "separation at 36 / 100", "E1/E2 at 36", "spread at 36",
           "E1/E2 at 100", "spread at 100", "largest relative spread, cycles 1-36", "members stopped", "members rounded back onto the unperturbed run"},
          {}};
  for (const Ensemble& e : es) {
    double worst = 0;
    for (int c = 1; c <= 36 && c < static_cast<int>(e.spread.size()); ++c)
      worst = std::max(worst, e.at(e.spread, c) / std::fabs(e.at(e.ratio, c)));
    t.rows.push_back({e.precision, fix(e.lyapunov.rate, 3), fmt::format("{:.2f} - {:.2f}", e.lyapunov.from, e.lyapunov.to),
                      fmt::format("{} / {}", sci(e.at(e.separation, 36)), sci(e.at(e.separation, 100))), fix(e.at(e.ratio, 36), 6),
                      sci(e.at(e.spread, 36)), fix(e.at(e.ratio, 100), 6), sci(e.at(e.spread, 100)), sci(worst),
                      std::to_string(e.stops.size()), std::to_string(e.vanished)});
  }
  md += t.markdown() + "\n";
  report::LinePlot p{"Problem 1: separation of runs one last place apart", "t", "log10 separation (spacings)", {}};
  p.series.push_back(series("double", es[0].t, log10_of(es[0].separation), 0));
  p.series.push_back(series("40-bit", es[1].t, log10_of(es[1].separation), 1));
  md += plot(rep, "stability-separation.png", p);
  return md;
}

std::string symmetry_section(const Options& o, StabilityReport& rep) {
  const Scene p1 = scene_named("problem1");
  const int cycles = o.quick ? 100 : 300;
  std::vector<Scene> scenes(3, p1);
  scenes[1].precision = Precision::Fixed40;
  // The perturbed point: the left end of the surface row (x = -7.5). At the
  // apex (x = -0.5) one last place is below the rounding of the differences
  // the forces see and is rounded away.
  const Lattice lat = make_lattice(p1);
  std::size_t edge = 0;
  while (edge < lat.row.size() && !(lat.row[edge] == 0 && lat.column[edge] == 0)) ++edge;
  scenes[2].shifts.push_back({static_cast<int>(edge), last_place(p1, lat.state.x[edge]), 0.0, 0.0, 0.0, 0});
  const std::vector<std::string> labels = {"double", "40-bit", fmt::format("double, point {} moved one last place in x", edge)};
  std::vector<Asymmetry> as(3);
  run_jobs(o.threads, 3, [&](int k) { as[static_cast<std::size_t>(k)] = asymmetry(scenes[static_cast<std::size_t>(k)], labels[static_cast<std::size_t>(k)], cycles); });
  std::string md = fmt::format("### Symmetry\n\nProblem 1 (prominence centred on the axis), {} cycles: the largest mirror "
                               "asymmetry abs(x_i + x_mirror(i)) or abs(y_i - y_mirror(i)) over all points.\n\n", cycles);
  Table t{{"run", "cycle 20", "cycle 36", "cycle 100", cycles > 100 ? fmt::format("cycle {}", cycles) : "end", "growth rate (per unit time)",
           "fit window t"},
          {}};
  for (const Asymmetry& a : as) {
    const auto at = [&](int c) { return c < static_cast<int>(a.largest.size()) ? sci(a.largest[static_cast<std::size_t>(c)]) : "-"; };
    t.rows.push_back({a.label, at(20), at(36), at(100), at(cycles), fix(a.growth.rate, 3),
                      std::isnan(a.growth.from) ? "-" : fmt::format("{:.2f} - {:.2f}", a.growth.from, a.growth.to)});
  }
  md += t.markdown() + "\n";
  report::LinePlot p{"Problem 1: left-right asymmetry", "t", "log10 largest asymmetry (spacings)", {}};
  for (std::size_t k = 1; k < as.size(); ++k) p.series.push_back(series(as[k].label, as[k].t, log10_of(as[k].largest), k));
  md += plot(rep, "stability-asymmetry.png", p);
  return md;
}

std::string stale_section(const Options& o, StabilityReport&) {
  const Scene p1 = scene_named("problem1");
  const double time = 12.5;  // twice the report's 100 cycles: re-choosing costs tens of plain cycles each
  const std::vector<double> dts = o.quick ? std::vector<double>{1.0 / 16} : std::vector<double>{1.0 / 8, 1.0 / 16, 1.0 / 32};
  const auto rows = stale_candidates(p1, dts, time, o.threads);
  std::string md = fmt::format("### Stale candidates\n\nProblem 1 to t = {}, the 1953 rule (candidates never re-chosen) against "
                               "re-choosing them whenever a point has moved half a spacing since its last choice. "
                               "A point between two lattice neighbours: a triangle of three points that were corners of one "
                               "lattice square at cycle 0 (two sides and a diagonal) has turned over (signed area no longer "
                               "positive).\n\n", time);
  Table t{{"dt", "candidates", "first miss: cycle (t)", "first pair nearer than h/10: cycle (t)",
           "first point between two lattice neighbours: cycle (t)", "smallest distance", "points missing at the end",
           "inverted triangles at the end", "E1/E2 at t = 6.25", "stopped"},
          {}};
  const auto when = [](int c, double dt) { return c < 0 ? std::string("none") : fmt::format("{} ({:.2f})", c, c * dt); };
  for (const StaleRow& r : rows)
    t.rows.push_back({dt_name(r.dt), r.refresh, when(r.first_miss, r.dt), when(r.first_close, r.dt),
                      when(r.first_inverted, r.dt), fix(r.rmin, 3), std::to_string(r.misses_end),
                      fmt::format("{} of {}", r.inverted_end, r.triangles), fix(r.ratio_report, 5),
                      r.stopped.empty() ? "no" : r.stopped});
  md += t.markdown() + "\n";
  const RefreshCost cost = refresh_cost(p1, 200);
  md += fmt::format("Cost, measured in the same run ({} cycles each, no diagnostics, CPU of this shared machine): {:.0f} us a cycle "
                    "never re-choosing, {:.0f} us re-choosing ({} re-choices): a ratio of {:.2f}.\n\n",
                    cost.cycles, cost.never_us, cost.moved_us, cost.refreshes, cost.moved_us / cost.never_us);
  return md;
}

std::string jacobian_section(const Options& o, StabilityReport&) {
  const Scene j = scene_named("jacobian");
  const std::vector<double> spacings = o.quick ? std::vector<double>{1.0} : std::vector<double>{1.0, 0.5, 0.25};
  const std::vector<double> dts = o.quick ? std::vector<double>{1.0 / 16, 1.0 / 32} : std::vector<double>{1.0 / 8, 1.0 / 16, 1.0 / 32, 1.0 / 64, 1.0 / 128};
  const double time = 12.5;
  const auto rows = tangling(j, spacings, dts, time, o.threads);
  std::string md = fmt::format("### The Jacobian method\n\nThe `jacobian` scene (problem-1 vessel and gas, P0 = 2, gamma = 1) on "
                               "finer lattices (spacing h, point mass h^2), run to t = {} or to its first tangled cell.\n\n", time);
  Table t{{"spacing h", "points", "dt", "dt / h", "first tangled cycle", "t"}, {}};
  for (const TangleRow& r : rows)
    t.rows.push_back({fix(r.spacing, 2), std::to_string(r.points), dt_name(r.dt), fix(r.dt / r.spacing, 4),
                      r.cycle < 0 ? std::string("held") : std::to_string(r.cycle), r.cycle < 0 ? "-" : fix(r.time, 3)});
  md += t.markdown() + "\n";
  return md;
}

std::string faults_section(const Options& o, StabilityReport& rep) {
  const Scene p1 = scene_named("problem1");
  const int cycles = o.quick ? 5 : 100;
  const std::vector<double> rates = o.quick ? std::vector<double>{1e-7, 1e-5} : std::vector<double>{1e-9, 1e-8, 1e-7, 1e-6, 1e-5};
  const std::vector<std::uint64_t> seeds = o.quick ? std::vector<std::uint64_t>{1} : std::vector<std::uint64_t>{1, 2, 3};
  const FaultStudy f = fault_study(p1, cycles, rates, seeds, o.threads);
  std::string md = fmt::format("### Williams-tube faults\n\nProblem 1, {} cycles on the emulated machine (`maniac` profile), "
                               "read-around policy `inject`: a random bit error at the given rate per memory access (seeded). "
                               "The fault-free run takes {:.3g} orders; a faulty run is stopped at 1.5 times that.\n\n",
                               cycles, static_cast<double>(f.reference_orders));
  Table t{{"rate per access", "seed", "bit errors", "the run ended", "cycles printed", "first wrong E1/E2 at cycle",
           "relative error of the last E1/E2"},
          {}};
  for (const FaultRow& r : f.rows)
    t.rows.push_back({sci(r.rate, 0), std::to_string(r.seed), std::to_string(r.injected), r.stop, std::to_string(r.cycles_printed),
                      r.first_wrong < 0 ? std::string("none") : std::to_string(r.first_wrong), sci(r.ratio_error)});
  md += t.markdown() + "\n";
  for (const FaultRow& r : f.rows)
    if (r.stop.empty()) rep.failures.push_back("faults: a run ended without a named stop");
  return md;
}

}  // namespace

StabilityReport make_stability_report(const Options& o, const std::vector<std::string>& cases, const std::string& command,
                                      int emulated_cycles) {
  StabilityReport rep;
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  rep.markdown = fmt::format("## Measured\n\nProduced by `{}` on {}{}.\n\n", command, date, o.quick ? " (the reduced version)" : "");
  const auto wants = [&](const char* c) { return std::find(cases.begin(), cases.end(), c) != cases.end(); };
  const auto timed = [&](const char* name, auto&& fn) {
    if (!wants(name)) return;
    const auto t0 = std::chrono::steady_clock::now();
    std::string md = fn();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rep.markdown += md + fmt::format("*({} s of real time)*\n\n", std::lround(s));
  };
  timed("long", [&] { return long_runs_section(o, rep, emulated_cycles); });
  timed("step", [&] { return time_step_section(o, rep); });
  timed("encounter", [&] { return encounters_section(o, rep); });
  timed("sensitivity", [&] { return sensitivity_section(o, rep); });
  timed("symmetry", [&] { return symmetry_section(o, rep); });
  timed("stale", [&] { return stale_section(o, rep); });
  timed("jacobian", [&] { return jacobian_section(o, rep); });
  timed("faults", [&] { return faults_section(o, rep); });
  return rep;
}

}  // namespace maniac::sim::stability
