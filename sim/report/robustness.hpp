// How far LA-1557's statements about E1/E2 depend on what the report leaves
// open: each statement evaluated on problems 1 and 2 under every plausible
// reading of the method (time step, walls, ranking, candidates, floor depth,
// the "special treatment" of the walls and the free surface), in double precision, over the same flow
// time. Plain data, and its Markdown.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace maniac::report {

// One way of reading the report: the choices that differ between readings.
struct Reading {
  double dt = 0.0625;
  std::string walls = "mirror";      // mirror | reflect | side-only (sides mirror, no floor or lid)
  std::string ranking = "max";       // the tie rule of |dx| + |dy| (max | euclidean | index), or "r" (Euclidean ranking)
  std::string candidates = "fixed";  // fixed (1953) | moved (re-chosen when a point has moved half a spacing)
  double floor = -17.5;              // the floor's height (the surface is at -0.5)
  std::string boundary = "searched"; // walls.neighbours: searched | kept
  std::string surface = "none";      // gas.free_surface: none | excluded (the surface points left out of E1 and E2)
  std::string label() const;
  sim::Scene scene(const sim::Scene& base) const;  // base: problem1 or problem2 as read
};

// E1/E2 sampled on a common flow-time grid (every `kGridDt`, from one grid
// step), for both problems; "internal" removes the centre-of-mass motion
// (E1 - Px^2 / 2M over E2 - Py^2 / 2M).
inline constexpr double kGridDt = 0.125;
struct ReadingRun {
  Reading reading;
  std::vector<double> t;                      // the grid
  std::vector<double> ratio1, ratio2;         // E1/E2, problems 1 and 2
  std::vector<double> internal1, internal2;   // the same without the centre-of-mass motion
  std::string error;                          // a run that blew up: why (it then counts as failing every statement)
  bool pass[4] = {false, false, false, false};  // the statements, in Robustness::statements order
  double measure[4] = {0, 0, 0, 0};             // each statement's measured quantity (Statement::measure)
  double t_min = 0, ratio_min = 0;            // problem 1's minimum of E1/E2
  double at_36 = 0, at_end = 0;               // problem 1's E1/E2 at t = 2.25 (36 cycles of dt = 1/16) and at the end
};

struct Statement {
  std::string text;       // LA-1557's words, shortened
  std::string criterion;  // what is tested
  std::string measure;    // the quantity behind the verdict, whose range the verdicts table gives
};

// A share of readings: how many pass of how many.
struct Share {
  int pass = 0, total = 0;
  double fraction() const { return total > 0 ? static_cast<double>(pass) / total : 0.0; }
};

// A factor of the readings and, per value, the share passing each statement.
struct FactorShares {
  std::string factor;
  std::vector<std::string> values;
  std::vector<std::vector<Share>> shares;  // [value][statement]
};

// A quantity measured on every reading: its median and range.
struct Finding {
  std::string quantity;
  double median = 0, low = 0, high = 0;
  std::string spread;  // which factor moves it most, and how far
};

struct Robustness {
  double flow_time = 0;
  std::vector<Statement> statements;
  std::vector<ReadingRun> runs;
  std::vector<Share> overall;          // per statement
  std::vector<FactorShares> factors;
  std::vector<Finding> findings;       // robust quantities first
  std::string command;                 // what produced it
};

struct RobustnessOptions {
  bool full = false;       // every combination of the factors (else one factor at a time about the default)
  double flow_time = 0;    // 0: 12.5 (full) or 6.25 (reduced)
  int threads = 2;
  std::string command;
};

// Runs the study. Reduced (full = false): the default reading and each
// factor varied alone, dt from 1/32 to 1/8 (about 3 s of CPU).
Robustness study_robustness(const RobustnessOptions& o);

// The same study a reading at a time, for a caller that runs the readings
// among its own jobs (maniac reproduce's pool): run(k) for every k, on any
// threads (each reading writes only its own run), then finish() once.
class RobustnessStudy {
 public:
  explicit RobustnessStudy(const RobustnessOptions& o);  // o.threads unused
  std::size_t readings() const { return out_.runs.size(); }
  double cycles(std::size_t k) const;  // reading k's work in cycles of the double model, both problems
  void run(std::size_t k);
  Robustness finish();

 private:
  sim::Scene p1_, p2_;
  Robustness out_;
};

struct Document;  // sim/report/document.hpp
void robustness_section(const Robustness& r, Document& doc);  // the report's section
std::string robustness_markdown(const Robustness& r);         // the same, alone (maniac bench robustness)

// The band of E1/E2 over the readings `keep` accepts (all that ran when
// empty), on the grid: for Figure 1, e.g. the dt band is the readings that
// differ from the default in dt alone.
struct Band {
  std::vector<double> t, low, high;
};
Band ratio_band(const Robustness& r, int problem, const std::function<bool(const Reading&)>& keep = {});
bool differs_in_dt_alone(const Reading& r);  // true for the default too

}  // namespace maniac::report
