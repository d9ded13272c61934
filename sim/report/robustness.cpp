#include "sim/report/robustness.hpp"

#include "sim/report/document.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <thread>

#include "emulator/files/home.hpp"
#include "sim/plan.hpp"

namespace maniac::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kFigureEnd = 2.25;  // Figure 1's 36 cycles at dt = 1/16
constexpr double kEarly = 0.25;      // "later": from 4 cycles of dt = 1/16 on

std::string dt_name(double dt) {
  const double inverse = 1.0 / dt;
  if (std::fabs(inverse - std::round(inverse)) < 1e-9) return fmt::format("1/{}", std::lround(inverse));
  return fmt::format("{}", dt);
}

sim::WallModel model(const std::string& walls) { return walls == "reflect" ? sim::WallModel::Reflect : sim::WallModel::Mirror; }

// The grid index of flow time t (t a multiple of kGridDt).
int at(double t) { return static_cast<int>(std::lround(t / kGridDt)) - 1; }

double ratio_of(double e1, double e2) { return e2 > 0 ? e1 / e2 : kNaN; }

}  // namespace

std::string Reading::label() const {
  return fmt::format("dt {}, {} walls, ranking {}, {} candidates, floor {}, wall images {}, free surface {}", dt_name(dt), walls, ranking,
                     candidates, floor, boundary, surface);
}

sim::Scene Reading::scene(const sim::Scene& base) const {
  sim::Scene s = base;
  s.dt = dt;
  s.walls.left = s.walls.right = s.walls.bottom = s.walls.top = model(walls);
  if (walls == "side-only") s.walls.bottom = s.walls.top = sim::WallModel::Open;
  s.bottom = floor;
  if (ranking == "r") {
    s.metric = sim::Metric::Euclidean;
  } else {
    s.metric = sim::Metric::Manhattan;
    s.ties = ranking == "index" ? sim::TieRule::Index : ranking == "euclidean" ? sim::TieRule::Euclidean : sim::TieRule::Max;
  }
  s.refresh = candidates == "moved" ? sim::Refresh::Moved : sim::Refresh::Never;
  s.walls.neighbours = boundary == "kept" ? sim::WallNeighbours::Kept : sim::WallNeighbours::Searched;
  s.free_surface = surface == "excluded" ? sim::FreeSurface::Excluded : sim::FreeSurface::None;
  s.record.clear();  // E1 and E2 are always there; the centre-of-mass parts come from the state
  s.precision = sim::Precision::Double;
  return s;
}

namespace {

// Problem k's E1/E2 both ways on the grid; false (and why) if the run blew up.
bool run_problem(const sim::Scene& scene, double flow_time, std::vector<double>& ratio, std::vector<double>& internal,
                 bool& positive, std::string& error) {
  const int cycles = static_cast<int>(std::lround(flow_time / scene.dt));
  const int every = static_cast<int>(std::lround(kGridDt / scene.dt));
  positive = true;
  try {
    sim::NeighbourPlan plan(scene);
    for (int c = 1; c <= cycles; ++c) {
      plan.step();
      // E1 and E2 as the scene's reading counts them (every point, or those off the free surface).
      const sim::Record rec = plan.record();
      const sim::State& s = plan.run().state;
      const std::vector<char>& counted = plan.run().counted;
      double px = 0, py = 0, mass = 0;
      for (std::size_t i = 0; i < s.size(); ++i)
        if (counted.empty() || counted[i]) px += s.vx[i], py += s.vy[i], mass += 1;
      const double m = scene.mass, e1 = rec.e1, e2 = rec.e2;
      px *= m, py *= m, mass *= m;
      if (!std::isfinite(e1) || !std::isfinite(e2)) {
        error = fmt::format("the motion became infinite at cycle {}", c);
        return false;
      }
      positive = positive && e1 > 0;
      if (c % every == 0) {
        ratio.push_back(ratio_of(e1, e2));
        internal.push_back(mass > 0 ? ratio_of(e1 - px * px / (2 * mass), e2 - py * py / (2 * mass)) : kNaN);
      }
    }
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  return true;
}

// Turning points of a series: sign changes of its steps (flat steps skipped).
int turning_points(const std::vector<double>& r, int from, int to) {
  int turns = 0, last_sign = 0;
  for (int i = from + 1; i <= to; ++i) {
    const double d = r[static_cast<std::size_t>(i)] - r[static_cast<std::size_t>(i - 1)];
    const int sign = d > 0 ? 1 : d < 0 ? -1 : 0;
    if (sign != 0 && last_sign != 0 && sign != last_sign) ++turns;
    if (sign != 0) last_sign = sign;
  }
  return turns;
}

// The share of grid steps from t = 0.25 to 2.25 in which E1/E2 falls.
double falling_share(const std::vector<double>& r) {
  const int from = at(kEarly), to = at(kFigureEnd);
  if (static_cast<int>(r.size()) <= to) return kNaN;
  int falls = 0;
  for (int i = from + 1; i <= to; ++i) falls += r[static_cast<std::size_t>(i)] < r[static_cast<std::size_t>(i - 1)];
  return static_cast<double>(falls) / (to - from);
}

bool mostly_downward(const std::vector<double>& r) {
  const int from = at(kEarly), to = at(kFigureEnd);
  if (static_cast<int>(r.size()) <= to) return false;
  int falls = 0;
  for (int i = from; i <= to; ++i)
    if (!(r[static_cast<std::size_t>(i)] < 1)) return false;
  for (int i = from + 1; i <= to; ++i) falls += r[static_cast<std::size_t>(i)] < r[static_cast<std::size_t>(i - 1)];
  return r[static_cast<std::size_t>(to)] < r[static_cast<std::size_t>(from)] && 3 * falls >= 2 * (to - from);
}

void evaluate(ReadingRun& run, double flow_time, bool positive1, bool positive2) {
  const auto& r = run.ratio1;
  const int n = static_cast<int>(r.size()) - 1;
  int imin = 0;
  for (int i = 0; i <= n; ++i)
    if (r[static_cast<std::size_t>(i)] < r[static_cast<std::size_t>(imin)]) imin = i;
  run.t_min = run.t[static_cast<std::size_t>(imin)];
  run.ratio_min = r[static_cast<std::size_t>(imin)];
  run.at_36 = r[static_cast<std::size_t>(at(kFigureEnd))];
  run.at_end = r[static_cast<std::size_t>(n)];
  // 1. Positive from the start: E1 > 0 at every cycle, both problems.
  run.pass[0] = positive1 && positive2;
  // 2. Later mostly downward, both problems.
  run.pass[1] = mostly_downward(run.ratio1) && mostly_downward(run.ratio2);
  // 3. Problem 1 rises again toward a constant below one.
  const int tail = std::max(1, static_cast<int>(std::lround(0.1 * flow_time / kGridDt)));
  if (imin <= n - tail) {
    const double last = run.at_end, before = r[static_cast<std::size_t>(n - tail)];
    const double rise = imin < n - tail ? (before - run.ratio_min) / (n - tail - imin) : kNaN;
    const double level = std::fabs(last - before) / tail;
    run.pass[2] = last >= 1.1 * run.ratio_min && last < 1 && std::isfinite(rise) && rise > 0 && level < rise;
  }
  // 4. Extremely regular over Figure 1's 36 cycles: problem 1's E1/E2 turns
  //    at most once on the grid (it falls, or rises then falls, without a wiggle).
  run.pass[3] = turning_points(r, 0, at(kFigureEnd)) <= 1;
  // What each verdict rests on.
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto* series : {&run.ratio1, &run.ratio2})
    for (double v : *series) smallest = std::min(smallest, v);
  run.measure[0] = smallest;
  run.measure[1] = std::min(falling_share(run.ratio1), falling_share(run.ratio2));
  run.measure[2] = run.ratio_min > 0 ? run.at_end / run.ratio_min : kNaN;
  run.measure[3] = turning_points(r, 0, at(kFigureEnd));
}

std::vector<Reading> readings_of(bool full) {
  const Reading base;
  std::vector<Reading> out;
  if (!full) {
    out.push_back(base);
    for (double dt : {1.0 / 32, 1.0 / 8}) out.push_back(base), out.back().dt = dt;
    for (const char* w : {"reflect", "side-only"}) out.push_back(base), out.back().walls = w;
    for (const char* k : {"euclidean", "index", "r"}) out.push_back(base), out.back().ranking = k;
    out.push_back(base), out.back().candidates = "moved";
    out.push_back(base), out.back().floor = -30.5;
    out.push_back(base), out.back().boundary = "kept";
    out.push_back(base), out.back().surface = "excluded";
    return out;
  }
  for (double dt : {1.0 / 64, 1.0 / 32, 1.0 / 16, 1.0 / 8})
    for (const char* w : {"mirror", "reflect", "side-only"})
      for (const char* k : {"max", "euclidean", "index", "r"})
        for (const char* c : {"fixed", "moved"})
          for (double f : {-17.5, -30.5})
            for (const char* b : {"searched", "kept"})
              for (const char* fs : {"none", "excluded"}) {
                const std::string walls = w;
                if (walls == "side-only" && f != -17.5) continue;  // no floor: its depth is moot
                if (walls == "reflect" && std::string(b) == "kept") continue;  // no images to keep
                out.push_back({dt, w, k, c, f, b, fs});
              }
  return out;
}

// The factors and their values, as the readings hold them.
struct Factor {
  const char* name;
  std::string (*value)(const Reading&);
};
const std::vector<Factor>& factors() {
  static const std::vector<Factor> f = {
      {"dt", [](const Reading& r) { return dt_name(r.dt); }},
      {"walls", [](const Reading& r) { return r.walls; }},
      {"ranking", [](const Reading& r) { return r.ranking == "r" ? std::string("Euclidean r") : "L1, ties " + r.ranking; }},
      {"candidates", [](const Reading& r) { return r.candidates; }},
      {"floor", [](const Reading& r) { return r.walls == "side-only" ? std::string("none") : fmt::format("{}", r.floor); }},
      {"wall images", [](const Reading& r) { return r.walls == "reflect" ? std::string("none") : r.boundary; }},
      {"free surface", [](const Reading& r) { return r.surface; }},
  };
  return f;
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Finding find(const std::string& quantity, const std::vector<ReadingRun>& runs, double (*of)(const ReadingRun&)) {
  Finding f{quantity, 0, 0, 0, ""};
  std::vector<double> all;
  for (const auto& r : runs)
    if (r.error.empty() && std::isfinite(of(r))) all.push_back(of(r));
  if (all.empty()) return f;
  f.median = median(all);
  f.low = *std::min_element(all.begin(), all.end());
  f.high = *std::max_element(all.begin(), all.end());
  double widest = -1;
  for (const Factor& fac : factors()) {
    std::map<std::string, std::vector<double>> by;
    for (const auto& r : runs)
      if (r.error.empty() && std::isfinite(of(r))) by[fac.value(r.reading)].push_back(of(r));
    if (by.size() < 2) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    std::string lo_v, hi_v;
    for (const auto& [v, xs] : by) {
      const double m = median(xs);
      if (m < lo) lo = m, lo_v = v;
      if (m > hi) hi = m, hi_v = v;
    }
    if (hi - lo > widest) {
      widest = hi - lo;
      f.spread = fmt::format("{}: median {:.3g} ({}) to {:.3g} ({})", fac.name, lo, lo_v, hi, hi_v);
    }
  }
  return f;
}

}  // namespace

RobustnessStudy::RobustnessStudy(const RobustnessOptions& o)
    : p1_(sim::load_scene(home_path("sim/scenes/problem1.toml"))), p2_(sim::load_scene(home_path("sim/scenes/problem2.toml"))) {
  out_.flow_time = o.flow_time > 0 ? o.flow_time : (o.full ? 12.5 : 6.25);
  out_.command = o.command;
  const std::vector<Reading> rs = readings_of(o.full);
  out_.runs.resize(rs.size());
  for (std::size_t k = 0; k < rs.size(); ++k) out_.runs[k].reading = rs[k];
}

double RobustnessStudy::cycles(std::size_t k) const {
  // A reading that chooses the candidates again when a point has moved does
  // so nearly every cycle: about four cycles' work a cycle (reproduce --timings).
  const Reading& r = out_.runs[k].reading;
  return 2 * out_.flow_time / r.dt * (r.candidates == "moved" ? 4 : 1);
}

void RobustnessStudy::run(std::size_t k) {
  ReadingRun& run = out_.runs[k];
  const Reading& reading = run.reading;
  bool pos1 = false, pos2 = false;
  if (run_problem(reading.scene(p1_), out_.flow_time, run.ratio1, run.internal1, pos1, run.error) &&
      run_problem(reading.scene(p2_), out_.flow_time, run.ratio2, run.internal2, pos2, run.error)) {
    for (std::size_t i = 0; i < run.ratio1.size(); ++i) run.t.push_back(kGridDt * static_cast<double>(i + 1));
    evaluate(run, out_.flow_time, pos1, pos2);
  }
}

Robustness RobustnessStudy::finish() {
  Robustness out = std::move(out_);
  out.statements = {
      {"One expects the ratio to be positive from the start: sidewise motions ensue (the initial irregularity of the boundary).",
       "E1 > 0 at every cycle from cycle 1 on, problems 1 and 2 (a flat surface keeps E1 = 0 for 18 cycles under the default tie rule, "
       "so this tests the prominence)",
       "smallest E1/E2 on the grid, either problem"},
      {"Later the motion is predominantly downward.",
       "E1/E2 < 1 at every grid time from t = 0.25 to 2.25, lower at 2.25 than at 0.25, and falling in at least two thirds of the grid "
       "steps, problems 1 and 2",
       "share of falling grid steps, t = 0.25 to 2.25 (the smaller of the two problems)"},
      {"In problem 1 the ratio increases again and approaches a constant less than unity.",
       "problem 1's minimum of E1/E2 comes at least a tenth of the run (T/10) before its end; the last value is at least 10% above it "
       "and below 1; over the last T/10 it changes less per grid step than on average from the minimum to T - T/10",
       "problem 1's last E1/E2 over its minimum"},
      {"The time behaviour of the ratio was extremely regular (Figure 1, the first 36 cycles).",
       "measure of regularity: the number of turning points of problem 1's E1/E2 on the grid (every 1/8 of flow time) over t <= 2.25 "
       "(Figure 1's 36 cycles at dt = 1/16); regular = at most one (it falls, or rises then falls, with no wiggle)",
       "turning points of problem 1's E1/E2 to t = 2.25"},
  };
  const std::size_t ns = out.statements.size();
  out.overall.assign(ns, {});
  for (const auto& r : out.runs)
    for (std::size_t s = 0; s < ns; ++s) out.overall[s].total++, out.overall[s].pass += r.pass[s];
  for (const Factor& fac : factors()) {
    FactorShares fs{fac.name, {}, {}};
    for (const auto& r : out.runs) {
      const std::string v = fac.value(r.reading);
      auto it = std::find(fs.values.begin(), fs.values.end(), v);
      if (it == fs.values.end()) fs.values.push_back(v), fs.shares.emplace_back(ns), it = fs.values.end() - 1;
      auto& row = fs.shares[static_cast<std::size_t>(it - fs.values.begin())];
      for (std::size_t s = 0; s < ns; ++s) row[s].total++, row[s].pass += r.pass[s];
    }
    out.factors.push_back(fs);
  }
  out.findings = {
      find("time of problem 1's minimum of E1/E2", out.runs, [](const ReadingRun& r) { return r.t_min; }),
      find("problem 1's smallest E1/E2", out.runs, [](const ReadingRun& r) { return r.ratio_min; }),
      find("problem 1's E1/E2 at t = 2.25 (cycle 36 of dt = 1/16)", out.runs, [](const ReadingRun& r) { return r.at_36; }),
      find("the same without the centre-of-mass motion", out.runs,
           [](const ReadingRun& r) { return r.internal1.empty() ? kNaN : r.internal1[static_cast<std::size_t>(at(kFigureEnd))]; }),
      find("problem 1's E1/E2 at the end", out.runs, [](const ReadingRun& r) { return r.at_end; }),
  };
  return out;
}

Robustness study_robustness(const RobustnessOptions& o) {
  RobustnessStudy study(o);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k; (k = next++) < study.readings();) study.run(k);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, o.threads); ++t) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  return study.finish();
}

void robustness_section(const Robustness& r, Document& doc) {
  doc.heading(2, "How robust the statements are");
  doc.paragraph(fmt::format(
      "Each statement of LA-1557 about E1/E2, evaluated on problems 1 and 2 under {} readings of what the report leaves open "
      "(double precision, a = 1 and the lattice fixed, so dt alone sets the step; every run {} units of flow time long, "
      "E1/E2 sampled every {} of flow time){}. L1 is the 1953 ranking by |dx| + |dy| with the tie rule named; "
      "walls: mirror (all four), reflect (backstops only), side-only (mirror sides, no floor or lid); candidates: fixed "
      "(1953) or moved (re-chosen when a point has moved half a spacing); wall images: searched like points or kept "
      "(walls.neighbours, a reading of the report's special treatment of wall points); free surface: none (every point counted) or "
      "excluded (the points whose eight leave a half-plane about them empty are left out of E1 and E2: gas.free_surface, a reading "
      "of its special treatment of the points on the boundary of the gas).",
      r.runs.size(), r.flow_time, kGridDt, r.command.empty() ? "" : fmt::format(" (`{}`)", r.command)));
  doc.heading(3, "Robust findings");
  doc.table({"quantity", "median", "range over the readings", "the factor that moves it most"}, "lrrl");
  for (const Finding& f : r.findings)
    doc.row({f.quantity, fmt::format("{:.3g}", f.median), fmt::format("{:.3g} to {:.3g}", f.low, f.high), f.spread.empty() ? "-" : f.spread});
  doc.heading(3, "Verdicts");
  doc.table({"statement", "criterion", "readings passing", "where it holds (every reading with that value passes)",
             "measured: range over the readings (the default reading)"},
            "llrll");
  for (std::size_t s = 0; s < r.statements.size(); ++s) {
    std::string holds;
    for (const FactorShares& f : r.factors)
      for (std::size_t v = 0; v < f.values.size(); ++v)
        if (f.shares[v][s].total > 0 && f.shares[v][s].pass == f.shares[v][s].total)
          holds += fmt::format("{}{} {}", holds.empty() ? "" : "; ", f.factor, f.values[v]);
    if (r.overall[s].pass == r.overall[s].total) holds = "every reading";
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, base = kNaN;
    for (const ReadingRun& run : r.runs) {
      if (!run.error.empty() || !std::isfinite(run.measure[s])) continue;
      lo = std::min(lo, run.measure[s]), hi = std::max(hi, run.measure[s]);
      if (run.reading.label() == Reading{}.label()) base = run.measure[s];
    }
    const std::string range = lo <= hi ? fmt::format("{}: {:.3g} to {:.3g}{}", r.statements[s].measure, lo, hi,
                                                     std::isfinite(base) ? fmt::format(" ({:.3g})", base) : std::string())
                                       : "-";
    doc.row({r.statements[s].text, r.statements[s].criterion,
             fmt::format("{} of {} ({:.0f} %)", r.overall[s].pass, r.overall[s].total, 100 * r.overall[s].fraction()),
             holds.empty() ? "no value of any factor" : holds, range});
  }
  doc.heading(3, "Share passing, by factor");
  std::vector<std::string> head = {"factor", "value", "readings"};
  std::string align = "llr";
  for (std::size_t s = 0; s < r.statements.size(); ++s) head.push_back(fmt::format("statement {}", s + 1)), align += 'r';
  doc.table(head, align);
  for (const FactorShares& f : r.factors)
    for (std::size_t v = 0; v < f.values.size(); ++v) {
      std::vector<std::string> row = {f.factor, f.values[v], fmt::format("{}", f.shares[v].empty() ? 0 : f.shares[v][0].total)};
      for (const Share& sh : f.shares[v]) row.push_back(fmt::format("{:.0f} %", 100 * sh.fraction()));
      doc.row(row);
    }
  std::vector<std::string> failed;
  for (const auto& run : r.runs)
    if (!run.error.empty()) failed.push_back(fmt::format("{}: {}", run.reading.label(), run.error));
  if (!failed.empty()) {
    doc.paragraph("Runs that stopped (they fail every statement):");
    doc.list(failed);
  }
}

std::string robustness_markdown(const Robustness& r) {
  Document doc;
  robustness_section(r, doc);
  return to_markdown(doc);
}

Band ratio_band(const Robustness& r, int problem, const std::function<bool(const Reading&)>& keep) {
  Band b;
  for (const ReadingRun& run : r.runs) {
    if (!run.error.empty() || (keep && !keep(run.reading))) continue;
    const std::vector<double>& ratio = problem == 2 ? run.ratio2 : run.ratio1;
    if (b.t.empty()) b.t = run.t, b.low.assign(run.t.size(), std::numeric_limits<double>::infinity()), b.high.assign(run.t.size(), -b.low[0]);
    for (std::size_t i = 0; i < std::min(ratio.size(), b.t.size()); ++i)
      if (std::isfinite(ratio[i])) b.low[i] = std::min(b.low[i], ratio[i]), b.high[i] = std::max(b.high[i], ratio[i]);
  }
  return b;
}

bool differs_in_dt_alone(const Reading& r) {
  Reading d;
  d.dt = r.dt;
  return d.label() == r.label();
}

}  // namespace maniac::report
