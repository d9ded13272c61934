#include "sim/accuracy/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iterator>
#include <map>
#include <numeric>

#include "emulator/files/atomic_file.hpp"
#include "sim/accuracy/scatter.hpp"
#include "sim/accuracy/sweep.hpp"

namespace maniac::accuracy {

std::vector<std::size_t> pareto_front(const std::vector<double>& seconds, const std::vector<double>& error) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < seconds.size(); ++i)
    if (std::isfinite(seconds[i]) && std::isfinite(error[i])) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return seconds[a] != seconds[b] ? seconds[a] < seconds[b] : error[a] < error[b];
  });
  std::vector<std::size_t> front;
  double best = INFINITY;
  for (std::size_t i : order)
    if (error[i] < best) {
      front.push_back(i);
      best = error[i];
    }
  return front;
}

namespace {

// A reference's rule as the report shows it: its scene file by name, not by
// the folder the sweep happened to run in (the rule, a cache key, keeps the
// whole path).
std::string shown_rule(const std::string& rule) {
  const std::size_t end = rule.find(' ');
  const std::string scene = rule.substr(0, end);
  if (scene.empty() || scene.front() != '/') return rule;
  return std::filesystem::path(scene).filename().string() + (end == std::string::npos ? "" : rule.substr(end));
}

struct Measure {
  const char* key;    // e_<key> in the results
  const char* title;  // for people
  const char* axis;   // the y axis
  const char* file;   // the diagram's name part
};

// At fixed flow time (cycle C of the base dt = 1/16 is t = C / 16), the
// quantities a converged reference can be had for: positions and second
// moments first; E1/E2 and the energy drift last, drawn only where their
// reference converges (with the 1953 ranking it does not).
const Measure kMeasures[] = {
    {"positions_12", "positions at t = 0.75 (cycle 12), rms gap to the reference", "rms position gap (spacings)", "positions12"},
    {"positions_36", "positions at t = 2.25 (cycle 36), rms gap to the reference", "rms position gap (spacings)", "positions36"},
    {"moments_12", "second moments at t = 0.75, relative error", "relative error of sxx + syy", "moments12"},
    {"moments_36", "second moments at t = 2.25, relative error", "relative error of sxx + syy", "moments36"},
    {"centre_36", "centre of mass at t = 2.25, error", "error (spacings)", "centre36"},
    {"front_36", "front position at t = 2.25, error", "error (spacings)", "front36"},
    {"ratio_12", "E1/E2 at t = 0.75, relative error", "relative error of E1/E2", "ratio12"},
    {"ratio_36", "E1/E2 at t = 2.25, relative error", "relative error of E1/E2", "ratio36"},
    {"energy_drift", "energy drift to t = 6.25, error against the reference's drift", "relative error of the drift", "energy"},
};

// The reference of a point converged for measure `key` when its successive
// differences shrink by at least 1.5 a halving of dt, d(dt/32, dt/64) >=
// 1.5 d(dt/64, dt/128) (an observed order of at least log2 1.5 = 0.58): its
// own error is then at most the geometric tail d / (2^order - 1), twice d at
// worst (own_error below). A looser bound would let a reference that barely
// moves with dt rank runs by its own error.
constexpr double kConvergedOrder = 0.5849625007211562;  // log2(1.5)
bool converged(const Result& r, const std::string& key) {
  const double order = r.num("p_" + key);
  return std::isfinite(order) && order >= kConvergedOrder;
}
double own_error(const Result& r, const std::string& key) {
  return r.num("r_" + key) / (std::exp2(r.num("p_" + key)) - 1);
}

std::string dt_text(double dt) { return fmt::format("1/{:.0f}", 1.0 / dt); }

std::string today() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", std::gmtime(&t));
  return buf;
}

std::string num(double v, const char* f = "{:.3g}") { return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : "-"; }

std::vector<const Result*> in_panel(const std::vector<Result>& rs, const std::string& panel) {
  std::vector<const Result*> out;
  for (const auto& fam : families())
    if (panel == fam.panel)
      for (const auto& r : rs)
        if (r.get("family") == fam.name) out.push_back(&r);
  return out;
}

std::string panel_title(const std::string& panel) {
  return panel == "rule" ? "integration and arithmetic (against double, dt/64, same rule)"
                         : "neighbour selection (against exact k nearest, double, dt/64)";
}

}  // namespace

void check_report_outputs(const std::string& dir, Outputs& outputs) {
  make_output_folder(dir);
  outputs.check(dir + "/report.md");
  outputs.check(dir + "/work-precision.csv");
}

void write_report(const std::string& merged, const std::string& merged_name, const std::string& dir, const std::string& command,
                  Outputs& outputs) {
  const std::vector<Result> rs = parse_results(merged, merged_name);
  const std::string date = today();

  // The CSV behind every diagram.
  const std::vector<std::string> cols = {"e_positions_12", "e_positions_36", "e_positions_100", "r_positions_12", "p_positions_12",
                                         "r_positions_36", "p_positions_36", "e_moments_12", "r_moments_36", "p_moments_36",
                                         "p_ratio_12", "p_ratio_36",
                                         "e_ratio_12", "e_ratio_24", "e_ratio_36", "e_ratio_100", "e_ratio_max", "e_centre_36",
                                         "e_centre_100", "e_moments_36", "e_moments_100", "e_front_36", "e_front_100",
                                         "e_energy_drift", "e_divergence", "r_ratio_max", "p_ratio_max", "r_centre_36",
                                         "r_front_36", "ref_divergence", "v_ratio_36", "v_cy_36", "v_front_36", "v_moments_36"};
  std::string csv = "family,label,engine,precision,reference,points,dt,steps,seconds";
  for (const auto& c : cols) csv += "," + c;
  csv += ",stopped\n";
  for (const auto& r : rs) {
    csv += fmt::format("\"{}\",\"{}\",{},{},{},{},{:.17g},{},{:.6g}", r.get("family"), r.get("label"), r.get("engine"), r.get("precision"),
                       r.get("reference"), r.num("points"), r.num("dt"), r.num("steps"), r.num("seconds"));
    for (const auto& c : cols) csv += "," + (std::isfinite(r.num(c)) ? fmt::format("{:.6g}", r.num(c)) : std::string());
    csv += ",\"" + r.get("stopped") + "\"\n";
  }
  outputs.put(dir + "/work-precision.csv", csv);

  std::string md = fmt::format("# Run time against error\n\nMade by `{}` on {} (run time: CPU seconds of the run alone on this "
                               "machine, the smallest of up to 5 repeats).\n\n",
                               command, date);

  for (const std::string panel : {"rule", "selection"}) {
    const auto pts = in_panel(rs, panel);
    if (pts.empty()) continue;
    md += fmt::format("## {}\n\n", panel_title(panel));
    md += "| configuration | points | dt | run time (s) | positions @12 | positions @36 | moments @12 | moments @36 | centre @36 | "
          "front @36 | E1/E2 @12 | E1/E2 @36 | energy drift | divergence time |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Result* r : pts) {
      std::string row = fmt::format("| {} | {} | 1/{} | {} ", r->get("label"), r->num("points"), num(1.0 / r->num("dt"), "{:.0f}"),
                                    num(r->num("seconds"), "{:.4f}"));
      // An error against a reference that has not converged is marked: it measures the reference as much as the run.
      for (const char* k : {"positions_12", "positions_36", "moments_12", "moments_36", "centre_36", "front_36", "ratio_12", "ratio_36",
                            "energy_drift"})
        row += fmt::format("| {}{} ", num(r->num(std::string("e_") + k)), converged(*r, k) || !std::isfinite(r->num(std::string("e_") + k)) ? "" : " (n)");
      md += row + fmt::format("| {} |\n", r->get("stopped").empty() ? num(r->num("e_divergence"), "{:.3f}") : "stopped");
    }
    md += "\n(n): the reference has not converged for that measure (Richardson order below 0.58, table below); not drawn.\n";
    // The reference's Richardson check (from any point measured against it).
    std::map<std::string, const Result*> refs;
    for (const Result* r : pts)
      if (!r->get("reference_rule").empty()) refs.emplace(r->get("reference_rule"), r);
    md += "\nReferences (Richardson: d = d(dt/64, dt/128) and the observed order p = log2(d(dt/32, dt/64) / d(dt/64, dt/128)); "
          "a reference counts as converged for a measure when p >= log2 1.5 = 0.58, its own error then at most d / (2^p - 1), "
          "the dotted line of the diagrams; (n): not converged; each cell is d, p):\n\n| reference rule |";
    for (const Measure& m : kMeasures) md += fmt::format(" {} |", m.key);
    md += " own divergence time (dt/64 against dt/128) |\n|---|";
    for (std::size_t k = 0; k < std::size(kMeasures); ++k) md += "---|";
    md += "---|\n";
    // One row a reference: rules whose numbers are all the same, in full
    // precision, are one reference run under several names (results written
    // before job.cpp dropped the refresh keys modern mode ignores), merged
    // with their count rather than listed (and drawn) once each.
    struct Reference {
      std::vector<std::string> rules;
      const Result* r;
      std::string cells;
    };
    std::vector<Reference> distinct;
    std::map<std::string, std::size_t> row_of;
    for (const auto& [rule, r] : refs) {
      std::string cells;
      for (const Measure& m : kMeasures)
        cells += fmt::format(" {}, {}{} |", num(r->num(std::string("r_") + m.key)), num(r->num(std::string("p_") + m.key), "{:.2f}"),
                             converged(*r, m.key) ? "" : " (n)");
      cells += fmt::format(" {} |\n", num(r->num("ref_divergence"), "{:.3f}"));
      std::string exact;  // every number of the row in full: equal only for the same reference
      for (const Measure& m : kMeasures)
        exact += fmt::format("{:.17g} {:.17g} ", r->num(std::string("r_") + m.key), r->num(std::string("p_") + m.key));
      exact += fmt::format("{:.17g}", r->num("ref_divergence"));
      const auto [at, fresh] = row_of.emplace(exact, distinct.size());
      if (fresh) distinct.push_back({{}, r, cells});
      distinct[at->second].rules.push_back(rule);
    }
    for (const Reference& d : distinct) {
      std::string names;
      for (const std::string& rule : d.rules) names += (names.empty() ? "" : ", ") + fmt::format("`{}`", shown_rule(rule));
      if (d.rules.size() > 1) names += fmt::format(" ({} rules, one reference: the same numbers)", d.rules.size());
      md += fmt::format("| {} |", names) + d.cells;
    }
    md += "\n";

    for (const Measure& m : kMeasures) {
      // Only the points whose reference converged for this measure.
      std::vector<double> secs, errs;
      std::vector<std::string> left_out;
      for (const Result* r : pts) {
        const double e = r->num(std::string("e_") + m.key);
        const bool drawn = converged(*r, m.key) && std::isfinite(e);
        if (!drawn && std::isfinite(e)) left_out.push_back(r->get("label"));
        secs.push_back(r->num("seconds"));
        errs.push_back(drawn ? e : NAN);
      }
      const auto front = pareto_front(secs, errs);
      const std::string png = fmt::format("wp-{}-{}.png", panel, m.file);
      if (front.empty()) {
        md += fmt::format("**{}**: not drawn; no reference converged for it ({} points left out).\n\n", m.title, left_out.size());
        continue;
      }
      Scatter plot;
      plot.title = fmt::format("{}: {}", panel == "rule" ? "Integration, arithmetic" : "Neighbour selection", m.title);
      plot.x_label = "run time on this machine (CPU s); each point labelled with its dt";
      plot.y_label = m.axis;
      std::size_t colour = 0;
      for (const auto& fam : families()) {
        if (panel != fam.panel) continue;
        ScatterSeries s{fam.name, {}, {}, report::palette(colour++), {}};
        for (std::size_t i = 0; i < pts.size(); ++i)
          if (pts[i]->get("family") == fam.name && std::isfinite(errs[i])) {
            s.x.push_back(secs[i]);
            s.y.push_back(errs[i]);
            s.labels.push_back(dt_text(pts[i]->num("dt")));
          }
        if (!s.x.empty()) plot.series.push_back(std::move(s));
      }
      for (std::size_t i : front) {
        plot.front_x.push_back(secs[i]);
        plot.front_y.push_back(errs[i]);
      }
      for (const Reference& d : distinct)
        if (converged(*d.r, m.key)) plot.floor_y.push_back(own_error(*d.r, m.key));
      plot.floor_label = "reference's own error (Richardson bound)";
      outputs.put(dir + "/" + png, render_scatter_png(plot));
      md += fmt::format("**{}** (`{}`). Pareto front, from the fastest: ", m.title, png);
      std::string list;
      for (std::size_t i : front)
        list += (list.empty() ? "" : "; ") + fmt::format("{} ({} s, {})", pts[i]->get("label"), num(secs[i], "{:.4f}"), num(errs[i]));
      md += list + ".";
      if (!left_out.empty()) md += fmt::format(" Not drawn (reference not converged): {}.", fmt::join(left_out, ", "));
      md += "\n\n";
    }
    // Divergence time: larger is better.
    Scatter div;
    div.title = fmt::format("{}: divergence time (rms position gap above {} spacing)", panel == "rule" ? "Integration, arithmetic" : "Neighbour selection", 0.1);
    div.x_label = "run time on this machine (CPU s); each point labelled with its dt";
    div.y_label = "time until positions leave the reference's";
    div.log_y = false;
    std::size_t colour = 0;
    for (const auto& fam : families()) {
      if (panel != fam.panel) continue;
      ScatterSeries s{fam.name, {}, {}, report::palette(colour++), {}};
      for (const Result* r : pts)
        if (r->get("family") == fam.name) {
          s.x.push_back(r->num("seconds"));
          s.y.push_back(r->num("e_divergence"));
          s.labels.push_back(dt_text(r->num("dt")));
        }
      if (!s.x.empty()) div.series.push_back(std::move(s));
    }
    for (const Reference& d : distinct) div.floor_y.push_back(d.r->num("ref_divergence"));
    div.floor_label = "the reference's own (dt/64 vs dt/128)";
    outputs.put(dir + fmt::format("/wp-{}-divergence.png", panel), render_scatter_png(div));
    md += fmt::format("Divergence times: `wp-{}-divergence.png`.\n\n", panel);
  }

  // The N study: modern mode, the same flow in vessels scaled s times.
  std::vector<const Result*> ns = in_panel(rs, "n");
  std::sort(ns.begin(), ns.end(), [](const Result* a, const Result* b) { return a->num("points") < b->num("points"); });
  if (ns.size() >= 2) {
    const Result& top = *ns.back();
    md += fmt::format("## N study (modern mode, exact 8 nearest, dt = 1/16; differences from the largest, N = {})\n\n", top.num("points"));
    md += "Run time per point per cycle: the run's CPU seconds / (N x steps); about constant when the search scales linearly "
          "(a vessel s times larger runs s times more steps, so the whole run costs N^1.5).\n\n";
    md += "| N | steps | run time (s) | us / point / cycle | energy / N @36 | E1/E2 @36 | |diff| | centre y @36 | |diff| | front @36 | |diff| | "
          "moments @36 | |diff| |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    Scatter plot;
    plot.title = fmt::format("Modern mode, N study: difference from N = {} (fixed k = 8)", top.num("points"));
    plot.x_label = "points N (x axis: N, not run time)";
    plot.y_label = "|Q(N) - Q(N max)| at cycle 36 (scaled)";
    const char* keys[] = {"v_ratio_36", "v_cy_36", "v_front_36", "v_moments_36"};
    const char* names[] = {"E1/E2 (relative)", "centre y / s", "front / s", "moments / s^2 (relative)"};
    auto difference = [&](const Result& a, const Result& b, int k) {
      const double d = std::fabs(a.num(keys[k]) - b.num(keys[k]));
      return (k == 0 || k == 3) ? d / std::fabs(b.num(keys[k])) : d;
    };
    for (int k = 0; k < 4; ++k) plot.series.push_back({names[k], {}, {}, report::palette(static_cast<std::size_t>(k)), {}});
    for (const Result* r : ns) {
      const double per_point = r->num("seconds") / (r->num("points") * r->num("steps")) * 1e6;
      std::string row = fmt::format("| {} | {} | {} | {} | {} ", r->num("points"), r->num("steps"), num(r->num("seconds"), "{:.3f}"),
                                    num(per_point, "{:.2f}"), num(r->num("v_energy_36"), "{:.4g}"));
      for (int k = 0; k < 4; ++k) {
        const double d = difference(*r, top, k);
        row += fmt::format("| {} | {} ", num(r->num(keys[k]), "{:.5g}"), r == &top ? "-" : num(d));
        if (r != &top) {
          plot.series[static_cast<std::size_t>(k)].x.push_back(r->num("points"));
          plot.series[static_cast<std::size_t>(k)].y.push_back(d);
        }
      }
      md += row + "|\n";
    }
    // The floor (method-notes fact 6): with k fixed, refining N need not make
    // the answer settle. Drawn for each measure at what the last doubling of
    // the vessel (4 times the points) still changed: a difference from the
    // largest N that stays at that level as N grows is the floor; one that
    // falls below it is still converging.
    std::size_t last = ns.size() - 2;
    for (std::size_t i = 0; i + 1 < ns.size(); ++i)
      if (ns[i + 1]->num("time_scale") == 2 * ns[i]->num("time_scale")) last = i;
    const Result &coarse = *ns[last], &fine = *ns[last + 1];
    md += fmt::format("\nChange between successive N (|Q(N) - Q(next N)|, same scaling), from N = {} up:\n\n", ns.front()->num("points"));
    for (int k = 0; k < 4; ++k) {
      std::string steps;
      for (std::size_t i = 0; i + 1 < ns.size(); ++i) steps += (i ? ", " : "") + num(difference(*ns[i], *ns[i + 1], k));
      plot.floor_y.push_back(difference(coarse, fine, k));
      plot.floor_colours.push_back(report::palette(static_cast<std::size_t>(k)));
      md += fmt::format("* {}: {}\n", names[k], steps);
    }
    plot.floor_label = fmt::format("floor: change N {} -> {}", coarse.num("points"), fine.num("points"));
    outputs.put(dir + "/wp-n-study.png", render_scatter_png(plot));
    md += fmt::format("\nDiagram: `wp-n-study.png`. Dotted, in each measure's colour: the change of the last doubling of the vessel "
                      "(N = {} to {}). With k = 8 fixed, refining N need not converge (method-notes fact 6): a measure whose "
                      "differences stay at its dotted line as N grows has reached that floor (to be reported, not chased); one whose "
                      "differences fall below it is still converging in N.\n",
                      coarse.num("points"), fine.num("points"));
  }
  outputs.put(dir + "/report.md", md);
}

}  // namespace maniac::accuracy
