// Figure 1 again with the statements, the gas, the neighbour changes, the
// comparison with the models, and memory and read-around.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "sim/report/figure_data.hpp"
#include "sim/report/gas.hpp"
#include "sim/report/plot.hpp"
#include "sim/report/robustness.hpp"
#include "sim/report/sections.hpp"
#include "sim/report/statements.hpp"

namespace maniac::report {

namespace {

using namespace maniac::sim;

const CycleComparison* at_cycle(const Run& r, int cycle) {
  for (const CycleComparison& c : r.pc.cycles)
    if (c.cycle == cycle) return &c;
  return nullptr;
}

Picture picture(const std::string& name, const LinePlot& p) { return {name, render_png(p), p.width, p.height, figure_csv(p)}; }

// Each scene once, under the first profile, as its first program ran it.
std::vector<const Run*> scenes_shown(const ReportInput& in) {
  std::vector<const Run*> out;
  for (const Run& r : in.runs)
    if (r.profile == in.profiles.front() &&
        std::none_of(out.begin(), out.end(), [&](const Run* o) { return o->scene_name == r.scene_name; }))
      out.push_back(&r);
  return out;
}

}  // namespace

std::vector<Figure1Row> figure1_rows(const Run& p1, const Run& p2, int cycles) {
  std::vector<int> rows;
  for (int c = 0; c <= std::min(36, cycles); ++c) rows.push_back(c);
  if (cycles > 36) rows.push_back(std::min(100, cycles));
  if (cycles > 100) rows.push_back(cycles);
  std::vector<Figure1Row> out;
  for (int c : rows) {
    Figure1Row row;
    row.cycle = c;
    int k = 0;
    for (const Run* r : {&p1, &p2}) {
      const CycleComparison* x = at_cycle(*r, c);
      row.ratio_emulated[k] = x ? ratio(x->e1_emulated, x->e2_emulated) : kNaN;
      row.ratio_double[k] = x ? ratio(x->e1_double, x->e2_double) : kNaN;
      row.seconds[k] = x ? static_cast<double>(x->machine_time) / 1e9 : kNaN;
      ++k;
    }
    out.push_back(row);
  }
  return out;
}

namespace {

std::string step_name(double dt) {
  const double inverse = 1.0 / dt;
  return std::fabs(inverse - std::round(inverse)) < 1e-9 ? fmt::format("1/{}", std::lround(inverse)) : fmt::format("{}", dt);
}

// Figure 1's band: E1/E2 of problem k over every reading of the robustness
// study that ran (the grid of flow time), as cycles of the report's run.
Shade figure1_shade(const Robustness& rob, int problem, double dt, int limit, Colour colour) {
  const Band b = ratio_band(rob, problem);
  Shade sh;
  sh.label = fmt::format("problem {}, range over the {} readings", problem, rob.runs.size());
  sh.colour = colour;
  for (std::size_t i = 0; i < b.t.size(); ++i) {
    const double cycle = b.t[i] / dt;
    if (cycle > limit + 1e-9) break;
    sh.x.push_back(cycle), sh.low.push_back(b.low[i]), sh.high.push_back(b.high[i]);
  }
  return sh;
}

bool band_above_one(const Robustness& rob) {
  for (int k : {1, 2})
    for (double v : ratio_band(rob, k).high)
      if (std::isfinite(v) && v > 1) return true;
  return false;
}

// figure1.csv: every cycle's E1/E2 as the emulator printed it and as the
// double reference computes it, and the band where the study's grid has the cycle.
std::string figure1_csv(const Run& p1, const Run& p2, const Robustness& rob) {
  const double dt = p1.scene.dt;
  const Band b1 = ratio_band(rob, 1), b2 = ratio_band(rob, 2);
  std::string out =
      "cycle,t,problem1_emulator,problem1_double,problem2_emulator,problem2_double,problem1_band_low,problem1_band_high,"
      "problem2_band_low,problem2_band_high\n";
  const auto cell = [](double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string(); };
  const int last = p1.pc.cycles.empty() ? 0 : p1.pc.cycles.back().cycle;
  for (int c = 0; c <= last; ++c) {
    const double t = c * dt;
    std::string row = fmt::format("{},{}", c, cell(t));
    for (const Run* r : {&p1, &p2}) {
      const CycleComparison* x = at_cycle(*r, c);
      row += fmt::format(",{},{}", cell(x ? ratio(x->e1_emulated, x->e2_emulated) : kNaN), cell(x ? ratio(x->e1_double, x->e2_double) : kNaN));
    }
    std::string band = ",,,";
    for (std::size_t g = 0; g < b1.t.size(); ++g)
      if (std::fabs(b1.t[g] - t) < 1e-9 && g < b2.t.size())
        band = fmt::format("{},{},{},{}", cell(b1.low[g]), cell(b1.high[g]), cell(b2.low[g]), cell(b2.high[g]));
    out += row + "," + band + "\n";
  }
  return out;
}

}  // namespace

std::vector<Picture> figure1_pictures(const ReportInput& in, const Robustness& rob) {
  const Run& p1 = in.find("problem1", in.profiles.front());
  const Run& p2 = in.find("problem2", in.profiles.front());
  const int cycles = in.options.cycles;
  const double dt = p1.scene.dt;
  std::vector<Picture> out;
  for (int limit : {36, cycles}) {
    if (limit == 36 && cycles <= 36) continue;
    LinePlot plot;
    plot.title = fmt::format("Figure 1 again: E1/E2, cycles 0-{} (profile {})", limit, in.profiles.front());
    plot.x_label = fmt::format("cycle (dt = {})", step_name(dt));
    plot.x2_label = "flow time t = cycle x dt";
    plot.x2_per_x = dt;
    plot.y_label = "E1 / E2";
    plot.y_max = 1;  // the statements' bound; a reading above it is cut off (the caption says so)
    int k = 0;
    for (const Run* r : {&p1, &p2}) {
      plot.shades.push_back(figure1_shade(rob, k + 1, dt, limit, palette(static_cast<std::size_t>(2 * k))));
      for (bool emulated : {false, true}) {  // the dots over the line
        Series s;
        s.label = fmt::format("{}, {}", r->scene_name, emulated ? "emulated program" : "double reference");
        s.colour = palette(static_cast<std::size_t>(emulated ? 2 * k : 2 * k + 1));
        s.markers = emulated;
        const std::vector<double> v = ratios(*r, emulated);
        for (std::size_t i = 0; i < v.size() && r->pc.cycles[i].cycle <= limit; ++i) {
          s.x.push_back(r->pc.cycles[i].cycle);
          s.y.push_back(v[i]);
        }
        plot.series.push_back(std::move(s));
      }
      ++k;
    }
    out.push_back(picture(limit == 36 ? "figure1-36.png" : "figure1.png", plot));
  }
  // figure1.png's numbers: the whole run's, with the band (figure1-36.png's are its own plot's).
  for (Picture& p : out)
    if (p.name == "figure1.png") p.csv = figure1_csv(p1, p2, rob);
  return out;
}

void figure1_section(const ReportInput& in, Document& doc, const std::vector<Picture>& pictures, const Robustness& rob, ReportResult& result) {
  const Run& p1 = in.find("problem1", in.profiles.front());
  const Run& p2 = in.find("problem2", in.profiles.front());
  const int cycles = in.options.cycles;
  const double dt = p1.scene.dt;
  doc.heading(2, "Figure 1 again: E1/E2 per cycle");
  doc.paragraph(fmt::format(
      "E1/E2 as the emulated program printed it (dots) and as the double reference computes it (lines), profile {} (the ratios do not "
      "depend on the profile), against the cycle (dt = {}) and the flow time t = cycle x dt. The shaded band is the range of E1/E2 over "
      "the {} readings of the robustness study below (time step, walls, ranking, candidates, floor, the walls' and the free surface's "
      "treatment), sampled every {} of flow time. LA-1557 appends a graph of the ratio for the first 36 cycles (its Fig. 1), but the "
      "graph itself is not in the text we have, so it is not drawn here and nothing is compared with it. At cycle 0 the gas is at rest "
      "and the ratio is undefined (-). Machine time is the cycle's on the emulator, in seconds. The numbers of the figures, band "
      "included: [figure1.csv](figure1.csv).",
      in.profiles.front(), step_name(dt), rob.runs.size(), kGridDt));
  const std::string cut = band_above_one(rob) ? "; the axis ends at E1/E2 = 1, and a reading above it is cut off" : "";
  for (const Picture& p : pictures)
    if (p.name.rfind("figure1", 0) == 0)
      doc.figure(fmt::format("Figure 1 again: E1/E2 against cycle and flow time, emulated program (dots), double reference (lines) and the "
                             "range over the robustness study's readings (shaded), {}{}",
                             p.name == "figure1-36.png" ? "cycles 0-36 (the span of LA-1557's Figure 1, not reproduced: not in our text)"
                                                        : fmt::format("cycles 0-{}", cycles),
                             cut),
                 p.name);
  result.figure1 = figure1_rows(p1, p2, cycles);
  doc.table({"cycle", "problem 1 emulator", "problem 1 double", "problem 1 machine time (s)", "problem 2 emulator", "problem 2 double",
             "problem 2 machine time (s)"},
            "rrrrrrr");
  for (const Figure1Row& row : result.figure1) {
    std::vector<std::string> cells = {fmt::format("{}", row.cycle)};
    for (int k = 0; k < 2; ++k) {
      if (std::isnan(row.seconds[k])) {
        cells.insert(cells.end(), {"-", "-", "-"});
      } else {
        cells.insert(cells.end(), {num(row.ratio_emulated[k], 6), num(row.ratio_double[k], 6), fmt::format("{:.3f}", row.seconds[k])});
      }
    }
    doc.row(cells);
  }
  doc.heading(3, "The report's statements, checked on the emulator's E1/E2 (this reading only; the robustness study below takes every reading)");
  doc.table({"statement", "criterion", "numbers", "result"}, "llll");
  for (const Check& c : check_statements(p1, p2)) doc.row({c.statement, c.criterion, c.numbers, "**" + c.verdict + "**"});
}

std::vector<const Run*> gas_scenes(const ReportInput& in) { return scenes_shown(in); }

Picture gas_picture(const Run& r, int& tangled_cells) {
  const std::vector<MeshCell> mesh = r.program->mesh(r.scene);
  GasPicture g = render_gas(r.scene, r.program->frame(r.scene), mesh, r.snapshots, fmt::format("{}: {}", r.scene_name, r.program->info().picture.title));
  tangled_cells = mesh.empty() ? -1 : g.tangled_cells;
  return {fmt::format("gas-{}.png", r.scene_name), g.png, g.width, g.height, figure_csv(r.snapshots)};
}

std::vector<Picture> gas_plots(const ReportInput& in) {
  std::vector<Picture> out;
  const std::vector<const Run*> shown = scenes_shown(in);
  {
    LinePlot plot;
    plot.title = "Neighbour relations changed per cycle (of each point's eight; profile " + in.profiles.front() + ")";
    plot.x_label = "cycle";
    plot.y_label = "changed since the cycle before, mean a point";
    int k = 0;
    for (const Run* r : shown) {
      if (r->changes.cycle.empty()) continue;
      for (bool edge : {true, false}) {
        Series s;
        s.label = fmt::format("{} {} ({} points)", r->scene_name, edge ? "boundary" : "interior",
                              edge ? r->changes.boundary_points : r->changes.interior_points);
        s.colour = palette(static_cast<std::size_t>(2 * k + (edge ? 0 : 1)));
        s.dashed = !edge;
        for (std::size_t i = 0; i < r->changes.cycle.size(); ++i) {
          s.x.push_back(r->changes.cycle[i]);
          s.y.push_back(edge ? r->changes.boundary[i] : r->changes.interior[i]);
        }
        plot.series.push_back(std::move(s));
      }
      ++k;
    }
    out.push_back(picture("neighbour-changes.png", plot));
  }
  {
    LinePlot plot;
    plot.title = "Emulator against the double reference: the largest position gap each cycle";
    plot.x_label = "cycle";
    plot.y_label = "largest |emulator - double| (lattice spacings)";
    plot.log_y = true;
    plot.legend_left = true;  // the gaps grow with the cycles: the upper left stays clear
    int k = 0;
    for (const Run* r : shown) {
      Series s;
      s.label = r->label();
      s.colour = palette(static_cast<std::size_t>(2 * k++));
      for (const CycleComparison& c : r->pc.cycles) s.x.push_back(c.cycle), s.y.push_back(c.max_position_gap);
      plot.series.push_back(std::move(s));
    }
    out.push_back(picture("deviation.png", plot));
  }
  return out;
}

void gas_section(const ReportInput& in, Document& doc, const std::map<std::string, int>& tangled_cells) {
  const std::vector<const Run*> shown = scenes_shown(in);
  doc.heading(2, "The gas");
  doc.paragraph(fmt::format("Points at cycles {} of each run (profile {}; the positions are the same under every profile, word for word); "
                            "each caption says what the sides, lines and colours of its picture mean. The double reference lies within the "
                            "largest position gap of the table below of every point, far too close to draw apart.",
                            fmt::join(in.snapshot_cycles, ", "), in.profiles.front()));
  std::vector<const HistoricalProgram*> noted;  // each program's note once, in the pictures' order
  for (const Run* r : shown) {
    std::vector<int> cycles;  // the panels drawn: fewer than asked when the program ended early
    for (const Snapshot& s : r->snapshots) cycles.push_back(s.cycle);
    std::string caption = fmt::format("{}: {} at cycles {}; {}", r->scene_name, r->program->info().picture.shows, fmt::join(cycles, ", "),
                                      gas_key(r->program->frame(r->scene)));
    if (const auto t = tangled_cells.find(r->scene_name); t != tangled_cells.end())
      caption += fmt::format("; {} cell{} drawn tangled (2J <= 0, filled red) in these panels", t->second, t->second == 1 ? "" : "s");
    for (const Snapshot& s : r->snapshots)
      if (!s.note.empty()) caption += fmt::format("; cycle {} is {}", s.cycle, s.note);
    doc.figure(caption, fmt::format("gas-{}.png", r->scene_name));
    if (std::find(noted.begin(), noted.end(), r->program) == noted.end()) noted.push_back(r->program);
  }
  for (const HistoricalProgram* p : noted)
    if (!p->info().picture.note.empty()) doc.paragraph(p->info().picture.note);
  doc.heading(3, "Neighbour relations changed per cycle");
  doc.paragraph("For each point, how many of its eight nearest (as the program chose them, wall images included) were not among its eight of "
                "the cycle before. Boundary points: at cycle 0 one of the eight lattice places around the point holds no point (the place "
                "is in the vacuum, on the free surface and the prominence's edges, or beyond a wall); the rest are interior.");
  doc.figure("Neighbour relations changed per cycle, interior against boundary points", "neighbour-changes.png");
  doc.table({"run", "interior points", "boundary points", "changed, interior (all cycles)", "changed, boundary (all cycles)",
             "a point a cycle, interior", "a point a cycle, boundary"},
            "lrrrrrr");
  for (const Run* r : shown) {
    const NeighbourChanges& c = r->changes;
    if (c.cycle.empty()) continue;
    const double cycles = static_cast<double>(std::max<std::size_t>(1, c.cycle.size()));
    doc.row({r->label(), fmt::format("{}", c.interior_points), fmt::format("{}", c.boundary_points), fmt::format("{}", c.interior_total),
             fmt::format("{}", c.boundary_total),
             num(c.interior_points ? static_cast<double>(c.interior_total) / c.interior_points / cycles : kNaN, 3),
             num(c.boundary_points ? static_cast<double>(c.boundary_total) / c.boundary_points / cycles : kNaN, 3)});
  }
}

void comparison_section(const ReportInput& in, Document& doc, ReportResult& result) {
  doc.heading(2, "Emulated against the 40-bit model and the double reference");
  doc.paragraph("State words differing between the emulator and the native 40-bit model, summed over all cycles (must be 0), and the largest "
                "deviation from the double-precision reference over the run.");
  doc.table({"run", "cycles compared", "words differing", "most in one cycle", "max abs(dE1)", "max abs(dE2)", "max position gap (spacings)",
             "machine stopped early"},
            "lrrrrrrl");
  for (const Run& r : in.runs) {
    std::size_t differing = 0, worst = 0;
    double gap = 0, de1 = 0, de2 = 0;
    for (const CycleComparison& c : r.pc.cycles) {
      differing += c.differing_words;
      worst = std::max(worst, c.differing_words);
      gap = std::max(gap, c.max_position_gap);
      de1 = std::max(de1, std::fabs(c.e1_emulated - c.e1_double));
      de2 = std::max(de2, std::fabs(c.e2_emulated - c.e2_double));
    }
    result.differing_words += differing;
    result.stopped = result.stopped || !r.stopped.empty();
    doc.row({r.label(), fmt::format("{}", r.pc.cycles.size()), fmt::format("{}", differing), fmt::format("{}", worst), fmt::format("{:.3g}", de1),
             fmt::format("{:.3g}", de2), fmt::format("{:.3g}", gap), r.stopped.empty() ? "no" : r.stopped});
  }
  std::vector<std::string> readings;
  for (const HistoricalProgram* p : historical_programs())
    if (!p->info().reading.empty()) readings.push_back(fmt::format("{}: {}", p->info().name, p->info().reading));
  if (!readings.empty()) {
    doc.paragraph("Where a program reads the method otherwise than the double reference runs it, its deviation from double is that "
                  "reading's difference, not round-off:");
    doc.list(readings);
  }
  doc.paragraph(fmt::format("**Check: {}** ({} words differ in all runs).", result.differing_words == 0 ? "PASS" : "FAIL", result.differing_words));
  doc.figure(fmt::format("The largest gap between the emulator's positions and the double reference's, per cycle (profile {}; log scale; "
                         "cycle 0 has none)",
                         in.profiles.front()),
             "deviation.png");
}

void memory_section(const ReportInput& in, Document& doc) {
  doc.heading(2, "Memory and read-around");
  doc.paragraph("Williams words: of the 1,024, those the program's code, constants, storage and X, Y arrays take. Drum words: those the "
                "program's records use. Read-around: every run checks each access against the profile's limit and stops at the first failure.");
  doc.table({"run", "Williams words", "drum words", "read-around failures", "note"}, "lrrrl");
  for (const Run& r : in.runs)
    doc.row({r.label(), fmt::format("{}", r.pc.williams_words), fmt::format("{}", r.pc.drum_words), fmt::format("{}", r.pc.read_around_failures),
             r.note});
  for (const Run& r : in.runs) {
    if (r.pc.read_around_report.empty()) continue;
    doc.paragraph(fmt::format("Read-around statistics, {} (the most disturbed spots):", r.label()));
    std::vector<std::string> lines;
    std::size_t start = 0;
    const std::string& t = r.pc.read_around_report;
    while (start < t.size()) {
      const std::size_t end = t.find('\n', start);
      lines.push_back(t.substr(start, end == std::string::npos ? std::string::npos : end - start));
      if (end == std::string::npos) break;
      start = end + 1;
    }
    doc.code(lines);
  }
}

}  // namespace maniac::report
