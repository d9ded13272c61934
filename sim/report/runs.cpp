#include "sim/report/runs.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <optional>

#include "sim/neighbours.hpp"

namespace maniac::report {

namespace {

using namespace maniac::sim;

bool wanted(const RunRequest& q, int cycle) {
  return std::find(q.snapshot_cycles.begin(), q.snapshot_cycles.end(), cycle) != q.snapshot_cycles.end();
}

// Boundary points: at cycle 0, one of the eight lattice places around them is empty.
std::vector<char> boundary_points(const Scene& scene) {
  const Lattice lat = make_lattice(scene);
  std::map<std::pair<int, int>, int> at;
  for (std::size_t i = 0; i < lat.column.size(); ++i) at[{lat.column[i], lat.row[i]}] = static_cast<int>(i);
  std::vector<char> out(lat.column.size(), 0);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc)
        if ((dr != 0 || dc != 0) && !at.contains({lat.column[i] + dc, lat.row[i] + dr})) out[i] = 1;
  return out;
}

// Counts, per cycle, the sites of each point's eight that were not among its eight the cycle before.
class ChangeCounter {
 public:
  explicit ChangeCounter(const Scene& scene) : boundary_(boundary_points(scene)) {
    for (char b : boundary_) (b ? out.boundary_points : out.interior_points) += 1;
  }
  void cycle(int c, const SiteLists& chosen) {
    std::vector<std::int32_t> now = chosen.sites;
    const std::size_t w = static_cast<std::size_t>(chosen.width);
    for (std::size_t i = 0; i < boundary_.size(); ++i) std::sort(now.begin() + static_cast<std::ptrdiff_t>(i * w), now.begin() + static_cast<std::ptrdiff_t>((i + 1) * w));
    if (!last_.empty()) {
      std::uint64_t inner = 0, edge = 0;
      for (std::size_t i = 0; i < boundary_.size(); ++i) {
        const auto a = now.begin() + static_cast<std::ptrdiff_t>(i * w), b = last_.begin() + static_cast<std::ptrdiff_t>(i * w);
        std::vector<std::int32_t> kept;
        std::set_intersection(a, a + static_cast<std::ptrdiff_t>(w), b, b + static_cast<std::ptrdiff_t>(w), std::back_inserter(kept));
        (boundary_[i] ? edge : inner) += w - kept.size();
      }
      out.cycle.push_back(c);
      out.interior.push_back(out.interior_points ? static_cast<double>(inner) / out.interior_points : kNaN);
      out.boundary.push_back(out.boundary_points ? static_cast<double>(edge) / out.boundary_points : kNaN);
      out.interior_total += inner;
      out.boundary_total += edge;
    }
    last_ = std::move(now);
  }
  NeighbourChanges out;

 private:
  std::vector<char> boundary_;
  std::vector<std::int32_t> last_;
};

}  // namespace

double run_cost(const RunRequest& q) {
  const Scene scene = load_scene(resolve_scene_path(q.scene), q.sets);
  const HistoricalProgram& program = q.program.empty() ? program_for(scene) : historical_program(q.program);
  return program.info().cycle_cost * (q.cycles + 1.0);
}

Run execute(const RunRequest& q) {
  Run r;
  r.scene = load_scene(resolve_scene_path(q.scene), q.sets);
  const Scene& scene = r.scene;
  r.program = q.program.empty() ? &program_for(scene) : &historical_program(q.program);
  r.scene_name = scene.name;  // a file's scene by its name, as the pictures' files are named
  r.profile = q.profile;
  const double cost = r.program->info().cycle_cost;
  ChangeCounter changes(scene);
  bool chooses = false;
  std::optional<Snapshot> last;
  RunOptions o;
  o.cycles = q.cycles;
  o.with_double = q.with_double;
  o.checksums = false;  // the report reads no state checksum
  o.on_cycle = [&](const CycleView& v) {
    if (wanted(q, v.cycle)) r.snapshots.push_back({v.cycle, v.machine, ""});
    if (!q.snapshot_cycles.empty()) last = Snapshot{v.cycle, v.machine, ""};
    if (v.chosen) changes.cycle(v.cycle, *v.chosen), chooses = true;
    if (q.series) q.series->see(v.cycle, v.machine);
    if (q.advance) q.advance(cost);
  };
  ProgramRun run = r.program->run(scene, q.profile, o);
  // A program that ended before the last asked cycle (its own stop): its last whole cycle shown.
  if (!run.ended.empty() && last && last->cycle > 0 && (r.snapshots.empty() || r.snapshots.back().cycle != last->cycle) &&
      !q.snapshot_cycles.empty() && q.snapshot_cycles.back() > last->cycle) {
    last->note = fmt::format("the last whole sweep; the program stopped in sweep {}", last->cycle + 1);
    r.snapshots.push_back(std::move(*last));
  }
  r.pc = std::move(run.comparison);
  r.breakdown = run.timed;
  r.sections = std::move(run.timed_sections);
  r.timed_cycles = run.timed_cycles;
  r.breakdown_of = run.timed_of;
  r.note = run.note;
  r.stopped = run.stopped;
  r.ended = run.ended;
  r.counters = std::move(run.counters);
  if (chooses) r.changes = std::move(changes.out);
  for (const CycleComparison& c : r.pc.cycles)
    if (c.cycle >= 1) r.cycles_time += c.machine_time, ++r.cycles_counted;
  return r;
}

}  // namespace maniac::report
