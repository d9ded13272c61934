#include "sim/accuracy/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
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

struct Measure {
  const char* key;    // e_<key> in the results
  const char* title;  // for people
  const char* file;   // the diagram's name part
};

const Measure kMeasures[] = {
    {"ratio_36", "E1/E2 at cycle 36, relative error", "ratio36"},
    {"ratio_max", "E1/E2, largest relative error at cycles 12, 24, 36, 100", "ratio"},
    {"centre_36", "centre of mass at cycle 36, error (spacings)", "centre36"},
    {"moments_36", "second moments at cycle 36, relative error", "moments36"},
    {"front_36", "front position at cycle 36, error (spacings)", "front36"},
    {"energy_drift", "energy drift to cycle 100, error against the reference's drift (relative)", "energy"},
};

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

void write_report(const std::string& merged, const std::string& dir, const std::string& command) {
  const std::vector<Result> rs = parse_results(read_file(merged), merged);
  std::filesystem::create_directories(dir);
  const std::string date = today();

  // The CSV behind every diagram.
  const std::vector<std::string> cols = {"e_ratio_12", "e_ratio_24", "e_ratio_36", "e_ratio_100", "e_ratio_max", "e_centre_36",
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
  write_file_atomically(dir + "/work-precision.csv", csv);

  std::string md = fmt::format("# Run time against error\n\nMade by `{}` on {} (run time: CPU seconds of the run alone on this "
                               "machine, the smallest of up to 5 repeats).\n\n",
                               command, date);

  for (const std::string panel : {"rule", "selection"}) {
    const auto pts = in_panel(rs, panel);
    if (pts.empty()) continue;
    md += fmt::format("## {}\n\n", panel_title(panel));
    md += "| configuration | points | dt | run time (s) | E1/E2 err | centre err @36 | moments err @36 | front err @36 | energy drift err | "
          "divergence time |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Result* r : pts)
      md += fmt::format("| {} | {} | 1/{} | {} | {} | {} | {} | {} | {} | {} |\n", r->get("label"), r->num("points"),
                        num(1.0 / r->num("dt"), "{:.0f}"), num(r->num("seconds"), "{:.4f}"), num(r->num("e_ratio_max")),
                        num(r->num("e_centre_36")), num(r->num("e_moments_36")), num(r->num("e_front_36")),
                        num(r->num("e_energy_drift")), r->get("stopped").empty() ? num(r->num("e_divergence"), "{:.3f}") : "stopped");
    // The reference's Richardson check (from any point measured against it).
    std::map<std::string, const Result*> refs;
    for (const Result* r : pts)
      if (!r->get("reference_rule").empty()) refs.emplace(r->get("reference_rule"), r);
    md += "\nReferences (Richardson: d(dt/64, dt/128) bounds the reference's own error; observed order log2(d(dt/32, dt/64) / "
          "d(dt/64, dt/128))):\n\n| reference rule | E1/E2: d, order | centre @36: d, order | front @36: d, order | own divergence time "
          "(dt/64 against dt/128) |\n|---|---|---|---|---|\n";
    for (const auto& [rule, r] : refs)
      md += fmt::format("| `{}` | {}, {} | {}, {} | {}, {} | {} |\n", rule, num(r->num("r_ratio_max")), num(r->num("p_ratio_max"), "{:.2f}"),
                        num(r->num("r_centre_36")), num(r->num("p_centre_36"), "{:.2f}"), num(r->num("r_front_36")),
                        num(r->num("p_front_36"), "{:.2f}"), num(r->num("ref_divergence"), "{:.3f}"));
    md += "\n";

    for (const Measure& m : kMeasures) {
      std::vector<double> secs, errs;
      for (const Result* r : pts) {
        secs.push_back(r->num("seconds"));
        errs.push_back(r->num(std::string("e_") + m.key));
      }
      const auto front = pareto_front(secs, errs);
      Scatter plot;
      plot.title = fmt::format("{}: {}", panel == "rule" ? "Integration, arithmetic" : "Neighbour selection", m.title);
      plot.x_label = "run time on this machine (CPU s)";
      plot.y_label = m.title;
      std::size_t colour = 0;
      for (const auto& fam : families()) {
        if (panel != fam.panel) continue;
        ScatterSeries s{fam.name, {}, {}, report::palette(colour++)};
        for (std::size_t i = 0; i < pts.size(); ++i)
          if (pts[i]->get("family") == fam.name) {
            s.x.push_back(secs[i]);
            s.y.push_back(errs[i]);
          }
        if (!s.x.empty()) plot.series.push_back(std::move(s));
      }
      for (std::size_t i : front) {
        plot.front_x.push_back(secs[i]);
        plot.front_y.push_back(errs[i]);
      }
      for (const auto& [rule, r] : refs) plot.floor_y.push_back(r->num(std::string("r_") + m.key));
      plot.floor_label = "reference's own error (Richardson)";
      const std::string png = fmt::format("wp-{}-{}.png", panel, m.file);
      write_file_atomically(dir + "/" + png, render_scatter_png(plot));
      md += fmt::format("**{}** (`{}`). Pareto front, from the fastest: ", m.title, png);
      std::string list;
      for (std::size_t i : front)
        list += (list.empty() ? "" : "; ") + fmt::format("{} ({} s, {})", pts[i]->get("label"), num(secs[i], "{:.4f}"), num(errs[i]));
      md += list + ".\n\n";
    }
    // Divergence time: larger is better.
    Scatter div;
    div.title = fmt::format("{}: divergence time (rms position gap above {} spacing)", panel == "rule" ? "Integration, arithmetic" : "Neighbour selection", 0.1);
    div.x_label = "run time on this machine (CPU s)";
    div.y_label = "time until positions leave the reference's";
    div.log_y = false;
    std::size_t colour = 0;
    for (const auto& fam : families()) {
      if (panel != fam.panel) continue;
      ScatterSeries s{fam.name, {}, {}, report::palette(colour++)};
      for (const Result* r : pts)
        if (r->get("family") == fam.name) {
          s.x.push_back(r->num("seconds"));
          s.y.push_back(r->num("e_divergence"));
        }
      if (!s.x.empty()) div.series.push_back(std::move(s));
    }
    for (const auto& [rule, r] : refs) div.floor_y.push_back(r->num("ref_divergence"));
    div.floor_label = "the reference's own (dt/64 vs dt/128)";
    write_file_atomically(dir + fmt::format("/wp-{}-divergence.png", panel), render_scatter_png(div));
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
    for (int k = 0; k < 4; ++k) plot.series.push_back({names[k], {}, {}, report::palette(static_cast<std::size_t>(k))});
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
    write_file_atomically(dir + "/wp-n-study.png", render_scatter_png(plot));
    md += fmt::format("\nDiagram: `wp-n-study.png`. Dotted, in each measure's colour: the change of the last doubling of the vessel "
                      "(N = {} to {}). With k = 8 fixed, refining N need not converge (method-notes fact 6): a measure whose "
                      "differences stay at its dotted line as N grows has reached that floor (to be reported, not chased); one whose "
                      "differences fall below it is still converging in N.\n",
                      coarse.num("points"), fine.num("points"));
  }
  write_file_atomically(dir + "/report.md", md);
}

}  // namespace maniac::accuracy
