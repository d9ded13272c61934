#include "sim/report/report.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "emulator/atomic_file.hpp"
#include "emulator/orders.hpp"
#include "emulator/profile.hpp"
#include "sim/report/gas.hpp"
#include "sim/report/html.hpp"
#include "sim/report/plot.hpp"
#include "sim/report/runs.hpp"
#include "sim/report/statements.hpp"

namespace maniac::report {

namespace {

using namespace maniac::sim;

const std::vector<int> kSnapshotCycles = {0, 12, 24, 36, 100};

const CycleComparison* at_cycle(const Run& r, int cycle) {
  for (const CycleComparison& c : r.pc.cycles)
    if (c.cycle == cycle) return &c;
  return nullptr;
}

// The order mix of the timed cycles, per cycle: (multiply-like, add-type-like).
struct Mix {
  double multiply = 0, add = 0;
};
Mix mix_of(const Run& r) {
  Mix m;
  const double per = r.timed_cycles > 0 ? 1.0 / r.timed_cycles : 1.0;
  for (int c = 0; c < kTimeClassCount; ++c) {
    const auto tc = static_cast<TimeClass>(c);
    const double n = static_cast<double>(r.breakdown.class_orders[c]) * per;
    if (tc == TimeClass::Multiply || tc == TimeClass::Divide) {
      m.multiply += n;
    } else {
      m.add += n;
    }
  }
  return m;
}

std::string class_label(int c) { return std::string(time_class_name(static_cast<TimeClass>(c))); }

// A run stopped because another failed (or the caller's progress threw).
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

// The runs, `jobs` at a time (each run is independent). The first failure
// cancels the rest at their next cycle and is rethrown.
std::vector<Run> run_all(const std::vector<RunRequest>& work, const ReportOptions& o) {
  std::vector<Run> runs(work.size());
  std::vector<std::exception_ptr> errors(work.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> cancel{false};
  std::mutex progress_mutex;
  double total = 0, done = 0;
  for (const RunRequest& q : work) total += run_cost(q.scene, q.cycles);
  const auto worker = [&] {
    for (std::size_t i; (i = next++) < work.size() && !cancel;) {
      RunRequest q = work[i];
      const std::string what = fmt::format("{} ({})", q.scene, q.profile);
      q.advance = [&](double units) {
        if (cancel) throw Cancelled();
        std::lock_guard<std::mutex> lock(progress_mutex);
        done += units;
        if (o.progress) o.progress(std::min(1.0, done / total), what);
      };
      try {
        runs[i] = execute(q);
      } catch (...) {
        errors[i] = std::current_exception();
        cancel = true;
      }
    }
  };
  std::vector<std::thread> pool;
  const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(work.size())));
  for (int t = 1; t < jobs; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  // The first real failure, not a run cancelled because of it.
  for (const auto& e : errors) {
    if (!e) continue;
    try {
      std::rethrow_exception(e);
    } catch (const Cancelled&) {
    } catch (...) {
      throw;
    }
  }
  return runs;
}

struct Picture {
  std::string name, png;
  int width = 0, height = 0;
};

Picture picture(const std::string& name, const LinePlot& p) { return {name, render_png(p), p.width, p.height}; }
Picture picture(const std::string& name, const StackedBars& c) { return {name, render_png(c), c.width, c.height}; }

}  // namespace

ReportResult make_report(const ReportOptions& o) {
  std::vector<std::string> profiles;
  if (o.profile == "all") {
    profiles = {"maniac", "ias"};
  } else {
    profiles = {o.profile};
  }
  for (const std::string& p : profiles) (void)find_profile(p);  // a bad name fails before any work
  const std::vector<std::string> scenes = {"problem1", "problem2", "jacobian"};
  std::vector<RunRequest> work;
  std::vector<int> snapshot_cycles;
  for (int c : kSnapshotCycles)
    if (c <= o.cycles) snapshot_cycles.push_back(c);
  if (o.cycles < kSnapshotCycles.back()) snapshot_cycles.push_back(o.cycles);
  for (const std::string& p : profiles)
    for (const std::string& s : scenes) {
      RunRequest q;
      q.scene = s;
      q.profile = p;
      q.cycles = o.cycles;
      // The gas is the same under every profile (the words match the model's): pictures from the first.
      if (p == profiles.front()) q.snapshot_cycles = snapshot_cycles;
      work.push_back(q);
    }
  const std::vector<Run> runs = run_all(work, o);

  const auto find = [&](const std::string& scene, const std::string& profile) -> const Run& {
    for (const Run& r : runs)
      if (r.scene_name == scene && r.profile == profile) return r;
    throw std::logic_error("no such run");
  };
  const auto path = [&](const std::string& name) { return (std::filesystem::path(o.out) / name).string(); };
  ReportResult result;

  // ---- figures ----
  const Run& p1 = find("problem1", profiles.front());
  const Run& p2 = find("problem2", profiles.front());
  const Run& jc = find("jacobian", profiles.front());
  std::vector<Picture> images;
  for (int limit : {36, o.cycles}) {
    if (limit == 36 && o.cycles <= 36) continue;
    LinePlot plot;
    plot.title = fmt::format("Figure 1 again: E1/E2 against cycle, cycles 0-{} (profile {})", limit, profiles.front());
    plot.x_label = "cycle";
    plot.y_label = "E1 / E2";
    int k = 0;
    for (const Run* r : {&p1, &p2}) {
      for (bool emulated : {true, false}) {
        Series s;
        s.label = fmt::format("{} {}", r->scene_name, emulated ? "emulator" : "double");
        s.colour = palette(static_cast<std::size_t>(emulated ? 2 * k : 2 * k + 1));
        s.dashed = !emulated;
        const std::vector<double> v = ratios(*r, emulated);
        for (std::size_t i = 0; i < v.size() && r->pc.cycles[i].cycle <= limit; ++i) {
          s.x.push_back(r->pc.cycles[i].cycle);
          s.y.push_back(v[i]);
        }
        plot.series.push_back(std::move(s));
      }
      ++k;
    }
    images.push_back(picture(limit == 36 ? "figure1-36.png" : "figure1.png", plot));
  }
  {
    StackedBars chart;
    chart.title = "Machine time per cycle by order class (neighbour: mean of cycles 1-N; Jacobian: cycle 1)";
    chart.y_label = "minutes a cycle";
    for (int c = 0; c < kTimeClassCount; ++c) chart.segments.push_back(class_label(c));
    chart.segments.push_back("fetch");
    chart.reference_label = "reported (LA-1557)";
    for (const Run& r : runs) {
      Bar b;
      b.label = fmt::format("{} {}", r.scene_name, r.profile);
      const double per = r.timed_cycles > 0 ? 1.0 / r.timed_cycles / 60e9 : 0;
      for (int c = 0; c < kTimeClassCount; ++c) b.values.push_back(static_cast<double>(r.breakdown.class_time[c]) * per);
      b.values.push_back(static_cast<double>(r.breakdown.fetch_time) * per);
      b.reference = r.pc.reported_minutes_per_cycle;
      chart.bars.push_back(std::move(b));
    }
    images.push_back(picture("time-by-class.png", chart));
  }
  {
    StackedBars chart;
    chart.title = "Machine time per cycle by program section (neighbour: mean of cycles 1-N; Jacobian: cycle 1)";
    chart.y_label = "minutes a cycle";
    chart.reference_label = "reported (LA-1557)";
    for (const Run& r : runs)
      for (const SectionTime& s : r.sections)
        if (s.orders > 0 && std::find(chart.segments.begin(), chart.segments.end(), s.name) == chart.segments.end())
          chart.segments.push_back(s.name);
    for (const Run& r : runs) {
      Bar b;
      b.label = fmt::format("{} {}", r.scene_name, r.profile);
      b.values.assign(chart.segments.size(), 0.0);
      const double per = r.timed_cycles > 0 ? 1.0 / r.timed_cycles / 60e9 : 0;
      for (const SectionTime& s : r.sections)
        for (std::size_t k = 0; k < chart.segments.size(); ++k)
          if (chart.segments[k] == s.name) b.values[k] += static_cast<double>(s.time) * per;
      b.reference = r.pc.reported_minutes_per_cycle;
      chart.bars.push_back(std::move(b));
    }
    images.push_back(picture("time-by-section.png", chart));
  }
  std::map<std::string, GasPicture> gas;
  for (const Run* r : {&p1, &p2, &jc}) {
    const std::string name = fmt::format("gas-{}.png", r->scene_name);
    const std::string title = r->jacobian() ? fmt::format("{}: the Jacobian program's points and mesh (40-bit model = emulator)", r->scene_name)
                                            : fmt::format("{}: the neighbour program's points on the emulated machine", r->scene_name);
    GasPicture g = render_gas(r->scene, r->snapshots, title);
    images.push_back({name, g.png, g.width, g.height});
    gas.emplace(r->scene_name, std::move(g));
  }
  {
    LinePlot plot;
    plot.title = "Neighbour relations changed per cycle (of each point's eight; profile " + profiles.front() + ")";
    plot.x_label = "cycle";
    plot.y_label = "changed since the cycle before, mean a point";
    int k = 0;
    for (const Run* r : {&p1, &p2}) {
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
    images.push_back(picture("neighbour-changes.png", plot));
  }
  {
    LinePlot plot;
    plot.title = "Emulator against the double reference: the largest position gap each cycle";
    plot.x_label = "cycle";
    plot.y_label = "largest |emulator - double| (lattice spacings)";
    plot.log_y = true;
    plot.legend_left = true;  // the gaps grow with the cycles: the upper left stays clear
    int k = 0;
    for (const Run* r : {&p1, &p2, &jc}) {
      Series s;
      s.label = r->label();
      s.colour = palette(static_cast<std::size_t>(2 * k++));
      for (const CycleComparison& c : r->pc.cycles) s.x.push_back(c.cycle), s.y.push_back(c.max_position_gap);
      plot.series.push_back(std::move(s));
    }
    images.push_back(picture("deviation.png", plot));
  }

  // ---- report.md ----
  std::string md;
  const auto line = [&md](const std::string& s) { md += s + "\n"; };
  line("# The 1953 computation on an emulated MANIAC I");
  line("");
  line(fmt::format("Produced by `maniac reproduce --out {} --cycles {} --profile {}`: problem 1 and problem 2 (the neighbour program, "
                   "asm/programs/neighbour.mas) and the Jacobian scene (asm/programs/jacobian.mas), each run on the emulator under "
                   "each profile ({}) for {} cycles, beside the native 40-bit model (word for word) and the double-precision reference.",
                   o.out, o.cycles, o.profile, fmt::join(profiles, ", "), o.cycles));
  line("");
  line("## Machine time per cycle");
  line("");
  line("LA-1557 reports about 3 minutes a cycle for the neighbour method and 2 for the Jacobian method. The measured time a cycle is "
       "the mean of the machine time of cycles 1-N (cycle 0 holds the tape and the first forces); the total is of those cycles.");
  line("");
  line("| method | scene | profile | cycles run | min/cycle | reported | ratio | total of the cycles run (min) | 100 cycles at this rate (h) |");
  line("|---|---|---|---:|---:|---:|---:|---:|---:|");
  for (const Run& r : runs) {
    const double m = r.minutes_per_cycle();
    line(fmt::format("| {} | {} | {} | {} | {} | {:.0f} | {} | {} | {} |", r.pc.program, r.scene_name, r.profile, r.cycles_counted, num(m, 3),
                     r.pc.reported_minutes_per_cycle, num(m / r.pc.reported_minutes_per_cycle, 3),
                     num(static_cast<double>(r.cycles_time) / 60e9, 1), num(m * 100 / 60, 2)));
  }
  for (const Run& r : runs)
    if (!r.ended.empty()) line(""), line(fmt::format("{}: the program {} (the machine and the 40-bit model stop at the same sweep).", r.label(), r.ended));
  line("");
  line("![Machine time per cycle by order class, against the reported 3 and 2 minutes (dashed)](time-by-class.png)");
  line("");
  line("![Machine time per cycle by program section, against the reported 3 and 2 minutes (dashed)](time-by-section.png)");
  line("");
  line("## Where the time goes");
  line("");
  line("Seconds a cycle by order class (orders a cycle in brackets). Neighbour runs: the mean of cycles 1-N; Jacobian runs: cycle 1. "
       "\"fetch\" is the order-pair fetches.");
  line("");
  {
    std::string head = "| class |", rule = "|---|";
    for (const Run& r : runs) head += fmt::format(" {} |", r.label()), rule += "---:|";
    line(head);
    line(rule);
    for (int c = 0; c <= kTimeClassCount; ++c) {
      bool any = false;
      std::string row = fmt::format("| {} |", c < kTimeClassCount ? class_label(c) : std::string("fetch"));
      for (const Run& r : runs) {
        const double per = r.timed_cycles > 0 ? 1.0 / r.timed_cycles : 0;
        const std::uint64_t n = c < kTimeClassCount ? r.breakdown.class_orders[c] : r.breakdown.fetches;
        const Nanoseconds t = c < kTimeClassCount ? r.breakdown.class_time[c] : r.breakdown.fetch_time;
        any = any || n > 0;
        row += fmt::format(" {:.3f} ({:.0f}) |", static_cast<double>(t) * per / 1e9, static_cast<double>(n) * per);
      }
      if (any) line(row);
    }
    std::string total = "| total |";
    for (const Run& r : runs)
      total += fmt::format(" {:.3f} |", static_cast<double>(r.breakdown.total()) / std::max(1, r.timed_cycles) / 1e9);
    line(total);
  }
  line("");
  line("By program section (the programs' `sec_` labels):");
  line("");
  for (const Run& r : runs) {
    line(fmt::format("**{}**, {}:", r.label(), r.breakdown_of));
    line("");
    line("| section | s/cycle | orders/cycle | share |");
    line("|---|---:|---:|---:|");
    const double per = 1.0 / std::max(1, r.timed_cycles), total = static_cast<double>(r.breakdown.total());
    for (const SectionTime& s : r.sections) {
      if (s.orders == 0) continue;
      line(fmt::format("| {} | {:.3f} | {:.0f} | {:.1f}% |", s.name, static_cast<double>(s.time) * per / 1e9,
                       static_cast<double>(s.orders) * per, 100.0 * static_cast<double>(s.time) / total));
    }
    line("");
  }
  line("## What the two reported figures imply (an inference, not a measurement)");
  line("");
  {
    const Mix a = mix_of(p1), b = mix_of(jc);
    const double t1 = 180, t2 = 120;
    const double det = a.add * b.multiply - b.add * a.multiply;
    const double ta = (t1 * b.multiply - t2 * a.multiply) / det, tm = (a.add * t2 - b.add * t1) / det;
    line("Assumptions: the 1953 programs did per cycle what the emulated programs do (the measured order mixes below, problem 1 for the "
         "neighbour method, cycle 1 for the Jacobian method); every order but multiply and divide costs one add-type time t_a, multiply "
         "and divide one multiply time t_m; order-pair fetches, drum and printer waits are folded into those times (the drum, printer "
         "and tape orders count as add-type orders); the reported 3 and 2 minutes are exact. Then");
    line("");
    line("    180 s = n_a(neighbour) t_a + n_m(neighbour) t_m");
    line("    120 s = n_a(Jacobian)  t_a + n_m(Jacobian)  t_m");
    line("");
    line("| method | add-type-like orders/cycle n_a | multiply+divide orders/cycle n_m | reported s/cycle |");
    line("|---|---:|---:|---:|");
    line(fmt::format("| neighbour (problem 1) | {:.0f} | {:.0f} | 180 |", a.add, a.multiply));
    line(fmt::format("| Jacobian | {:.0f} | {:.0f} | 120 |", b.add, b.multiply));
    line("");
    line(fmt::format("Solution: **t_a = {:.1f} us, t_m = {:.1f} us** (determinant {:.4g}).", ta * 1e6, tm * 1e6, det));
    line("");
    line("| | add-type (us) | multiply (us) | operations a second (at the add time) | source |");
    line("|---|---:|---:|---:|---|");
    line(fmt::format("| implied by the two reported times | {:.1f} | {:.1f} | {} | this inference |", ta * 1e6, tm * 1e6,
                     ta > 0 ? num(1 / ta, 0) : "-"));
    line("| IAS machine | 62 | 713 | 16,129 | sourced: Wikipedia \"IAS machine\" |");
    line("| ORDVAC | 72 | 732 | 13,889 | secondary: Wikipedia \"ORDVAC\" |");
    line("| MANIAC I, as quoted (10,000 operations a second) | 100 | - | 10,000 | secondary: Grokipedia \"MANIAC I\" (no add or multiply time found) |");
    line("");
    if (!(ta > 0) || !(tm > 0) || tm < ta) {
      line(fmt::format(
          "**The system gives an absurd answer** ({}). The reason is in the mixes: the emulated neighbour program does {:.0f} times as "
          "many add-type orders a cycle as the Jacobian program but only {:.1f} times as many multiplies, while the reported times "
          "differ only by a factor 1.5. No pair of positive operation times fits both: if the 1953 Jacobian program did what ours does, "
          "2 minutes would be far too long for it relative to the 3 minutes of the neighbour method. So at least one of the assumptions "
          "fails: most likely the 1953 Jacobian code did much more work a cycle than ours (or the neighbour code much less, e.g. fewer "
          "candidates a point), or the two figures are rough round numbers that include other work (printing, tape, operator time).",
          ta <= 0 ? "a negative add time" : tm <= 0 ? "a negative multiply time" : "a multiply faster than an add", a.add / b.add,
          a.multiply / b.multiply));
    } else {
      line("Both times are positive; compare them with the IAS and ORDVAC figures above.");
    }
    line("");
    line("Each method alone, with the multiply/add ratio of the IAS machine (713/62) fixed, gives one add time and the implied rate:");
    line("");
    line("| method | t_a (us) | t_m (us) | orders a second |");
    line("|---|---:|---:|---:|");
    for (const auto& [name, mx, t] : {std::tuple{"neighbour (problem 1)", a, t1}, std::tuple{"Jacobian", b, t2}}) {
      const double k = 713.0 / 62.0;
      const double add = t / (mx.add + k * mx.multiply);
      line(fmt::format("| {} | {:.1f} | {:.1f} | {:.0f} |", name, add * 1e6, k * add * 1e6, (mx.add + mx.multiply) / t));
    }
    line("");
  }
  line("## Figure 1 again: E1/E2 per cycle");
  line("");
  line(fmt::format("E1/E2 as the emulated program printed it and as the double reference computes it (profile {}; the ratios do not "
                   "depend on the profile). At cycle 0 the gas is at rest and the ratio is undefined (-). Machine time is the cycle's "
                   "on the emulator, in seconds.",
                   profiles.front()));
  line("");
  for (const Picture& p : images)
    if (p.name.rfind("figure1", 0) == 0)
      line(fmt::format("![Figure 1 again: E1/E2 against cycle, emulator (solid) and double reference (dashed), {}]({})",
                       p.name == "figure1-36.png" ? "cycles 0-36 (the span of LA-1557's Figure 1)" : fmt::format("cycles 0-{}", o.cycles), p.name)),
          line("");
  line("| cycle | problem 1 emulator | problem 1 double | problem 1 machine time (s) | problem 2 emulator | problem 2 double | problem 2 machine time (s) |");
  line("|---:|---:|---:|---:|---:|---:|---:|");
  std::vector<int> rows;
  for (int c = 0; c <= std::min(36, o.cycles); ++c) rows.push_back(c);
  if (o.cycles > 36) rows.push_back(std::min(100, o.cycles));
  if (o.cycles > 100) rows.push_back(o.cycles);
  for (int c : rows) {
    const CycleComparison* a = at_cycle(p1, c);
    const CycleComparison* b = at_cycle(p2, c);
    const auto cells = [](const CycleComparison* x) {
      if (x == nullptr) return std::string("- | - | -");
      return fmt::format("{} | {} | {:.3f}", num(ratio(x->e1_emulated, x->e2_emulated), 6), num(ratio(x->e1_double, x->e2_double), 6),
                         static_cast<double>(x->machine_time) / 1e9);
    };
    line(fmt::format("| {} | {} | {} |", c, cells(a), cells(b)));
  }
  line("");
  line("### The report's three statements, checked (emulator's E1/E2)");
  line("");
  line("| statement | criterion | numbers | result |");
  line("|---|---|---|---|");
  for (const Check& c : check_statements(p1, p2)) line(fmt::format("| {} | {} | {} | **{}** |", c.statement, c.criterion, c.numbers, c.verdict));
  line("");

  line("## The gas");
  line("");
  bool all_mirror = true;
  for (const Run* r : {&p1, &p2, &jc})
    for (WallModel w : {r->scene.walls.left, r->scene.walls.right, r->scene.walls.bottom, r->scene.walls.top})
      all_mirror = all_mirror && w == WallModel::Mirror;
  line(fmt::format("Points at cycles {} of each run (profile {}; the positions are the same under every profile, word for word). The "
                   "walls are the vessel's ({}); the dashed line is the gas at cycle 0, "
                   "its flat surface with the triangular prominence below it; each point is coloured by its speed, on one scale for the "
                   "row. The double reference lies within the largest position gap of the table below of every point, far too close to "
                   "draw apart.",
                   fmt::join(snapshot_cycles, ", "), profiles.front(),
                   all_mirror ? "all four are mirror walls with a reflecting backstop" : "as each scene file gives them"));
  line("");
  for (const Run* r : {&p1, &p2, &jc}) {
    const GasPicture& g = gas.at(r->scene_name);
    std::string caption = fmt::format("{}: points coloured by speed at cycles {}", r->scene_name, fmt::join(snapshot_cycles, ", "));
    if (r->jacobian()) {
      std::vector<int> shown;
      for (const Snapshot& s : r->snapshots) shown.push_back(s.cycle);
      caption = fmt::format("{}: points and mesh at cycles {}; {} cell{} drawn tangled (2J <= 0, filled red) in these panels", r->scene_name,
                            fmt::join(shown, ", "), g.tangled_cells, g.tangled_cells == 1 ? "" : "s");
      for (const Snapshot& s : r->snapshots)
        if (!s.note.empty()) caption += fmt::format("; cycle {} is {}", s.cycle, s.note);
    }
    line(fmt::format("![{}](gas-{}.png)", caption, r->scene_name));
    line("");
  }
  line("The Jacobian method's pictures are the positions of its native 40-bit model after each sweep (the emulator's words equal "
       "the model's, 0 differing, table below); its mesh is sim/jacobian's, the cells of four lattice neighbours plus the cells "
       "closed by the mirror walls' images (drawn clipped to the vessel).");
  line("");
  line("### Neighbour relations changed per cycle");
  line("");
  line("For each point, how many of its eight nearest (as the program chose them, wall images included) were not among its eight of "
       "the cycle before. Boundary points: at cycle 0 one of the eight lattice places around the point holds no point (the place "
       "is in the vacuum, on the free surface and the prominence's edges, or beyond a wall); the rest are interior.");
  line("");
  line("![Neighbour relations changed per cycle, interior against boundary points](neighbour-changes.png)");
  line("");
  line("| run | interior points | boundary points | changed, interior (all cycles) | changed, boundary (all cycles) | a point a cycle, interior | a point a cycle, boundary |");
  line("|---|---:|---:|---:|---:|---:|---:|");
  for (const Run* r : {&p1, &p2}) {
    const NeighbourChanges& c = r->changes;
    const double cycles = std::max<std::size_t>(1, c.cycle.size());
    line(fmt::format("| {} | {} | {} | {} | {} | {} | {} |", r->label(), c.interior_points, c.boundary_points, c.interior_total, c.boundary_total,
                     num(c.interior_points ? static_cast<double>(c.interior_total) / c.interior_points / cycles : kNaN, 3),
                     num(c.boundary_points ? static_cast<double>(c.boundary_total) / c.boundary_points / cycles : kNaN, 3)));
  }
  line("");
  line("## Emulated against the 40-bit model and the double reference");
  line("");
  line("State words differing between the emulator and the native 40-bit model, summed over all cycles (must be 0), and the largest "
       "deviation from the double-precision reference over the run.");
  line("");
  line("| run | cycles compared | words differing | most in one cycle | max abs(dE1) | max abs(dE2) | max position gap (spacings) | machine stopped early |");
  line("|---|---:|---:|---:|---:|---:|---:|---|");
  for (const Run& r : runs) {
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
    line(fmt::format("| {} | {} | {} | {} | {:.3g} | {:.3g} | {:.3g} | {} |", r.label(), r.pc.cycles.size(), differing, worst, de1, de2, gap,
                     r.stopped.empty() ? "no" : r.stopped));
  }
  line("");
  line(fmt::format("**Check: {}** ({} words differ in all runs).", result.differing_words == 0 ? "PASS" : "FAIL", result.differing_words));
  line("");
  line(fmt::format("![The largest gap between the emulator's positions and the double reference's, per cycle (profile {}; log scale; "
                   "cycle 0 has none)](deviation.png)",
                   profiles.front()));
  line("");
  line("## Memory and read-around");
  line("");
  line("Williams words: of the 1,024, those the program's code, constants, storage and X, Y arrays take. Drum words: those the "
       "program's records use. Read-around: every run checks each access against the profile's limit and stops at the first failure.");
  line("");
  line("| run | Williams words | drum words | read-around failures | note |");
  line("|---|---:|---:|---:|---|");
  for (const Run& r : runs)
    line(fmt::format("| {} | {} | {} | {} | {} |", r.label(), r.pc.williams_words, r.pc.drum_words, r.pc.read_around_failures, r.note));
  line("");
  for (const Run& r : runs) {
    if (r.pc.read_around_report.empty()) continue;
    line(fmt::format("Read-around statistics, {} (the most disturbed spots):", r.label()));
    line("");
    std::size_t start = 0;
    const std::string& t = r.pc.read_around_report;
    while (start < t.size()) {
      const std::size_t end = t.find('\n', start);
      line("    " + t.substr(start, end == std::string::npos ? std::string::npos : end - start));
      if (end == std::string::npos) break;
      start = end + 1;
    }
    line("");
  }
  line("## Files");
  line("");
  line("- report.md, and report.html: the same, the pictures inline");
  for (const Picture& p : images) line(fmt::format("- [{}]({}) ({} x {})", p.name, p.name, p.width, p.height));

  std::map<std::string, std::string> by_name;
  for (const Picture& p : images) by_name[p.name] = p.png;
  const std::string html = markdown_to_html(md, by_name, "The 1953 computation on an emulated MANIAC I");

  // Everything is made; now the files: the pictures first, the reports that link them last.
  std::filesystem::create_directories(o.out);
  for (const Picture& p : images) {
    write_file_atomically(path(p.name), p.png);
    result.files.push_back(path(p.name));
    result.images.push_back({p.name, p.width, p.height});
  }
  write_file_atomically(path("report.html"), html);
  write_file_atomically(path("report.md"), md);
  result.files.insert(result.files.begin(), {path("report.md"), path("report.html")});
  result.markdown = std::move(md);
  return result;
}

}  // namespace maniac::report
