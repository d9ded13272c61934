#include "sim/report/runs.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "sim/fixed40.hpp"
#include "sim/programs/jacobian40.hpp"
#include "sim/programs/jacobian_program.hpp"
#include "sim/programs/neighbour_program.hpp"

namespace maniac::report {

namespace {

using namespace maniac::sim;

constexpr double kJacobianCycleCost = 0.05;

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

// The Jacobian program's positions at the asked cycles, from its native
// 40-bit model (the emulator matches it word for word; the comparison checks
// that): after sweep c, as the comparison reads them.
std::vector<Snapshot> jacobian_snapshots(const Scene& scene, const RunRequest& q) {
  using namespace jac40;
  Jacobian40 model(jacobian_layout(scene, q.cycles));
  const int n = model.layout().points;
  const auto take = [&](int cycle, const std::string& note) {
    Snapshot s;
    s.cycle = cycle;
    s.note = note;
    s.state.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      s.state.x[k] = std::ldexp(to_fraction(model.x()[k]), kPosition);
      s.state.y[k] = std::ldexp(to_fraction(model.y()[k]), kPosition);
      if (cycle > 0) {
        s.state.vx[k] = std::ldexp(to_fraction(model.drum()[kRecord * k]), kVelocity);
        s.state.vy[k] = std::ldexp(to_fraction(model.drum()[kRecord * k + 1]), kVelocity);
      }
    }
    return s;
  };
  std::vector<Snapshot> out;
  if (wanted(q, 0)) out.push_back(take(0, ""));
  int last = 0;
  try {
    for (int c = 0; c <= q.cycles; ++c) {
      model.sweep();
      last = c;
      if (c > 0 && wanted(q, c)) out.push_back(take(c, ""));
    }
  } catch (const std::exception& e) {
    // The program's own stop: show the last whole sweep, where the mesh already failed.
    if (last > 0 && (out.empty() || out.back().cycle != last))
      out.push_back(take(last, fmt::format("the last whole sweep; the program stopped in sweep {}", last + 1)));
  }
  return out;
}

}  // namespace

double run_cost(const std::string& scene, int cycles) {
  return load_scene(resolve_scene_path(scene)).method == Method::Jacobian ? kJacobianCycleCost * cycles : cycles + 1.0;
}

Run execute(const RunRequest& q) {
  Run r;
  r.scene = load_scene(resolve_scene_path(q.scene));
  const Scene& scene = r.scene;
  r.scene_name = q.scene;
  r.profile = q.profile;
  if (scene.method == Method::Jacobian) {
    JacobianRunResult jr = run_jacobian(scene, q.profile, q.cycles);
    r.pc = std::move(jr.comparison);
    r.breakdown = jr.cycle_breakdown;
    r.sections = jr.cycle_sections;
    r.timed_cycles = 1;
    r.breakdown_of = "cycle 1";
    // The program's own stop (T: the mesh tangled; P: pressure out of range),
    // made by the machine and the model at the same sweep, ends the run; it is a result, not a failure.
    if (!jr.model_stop.empty()) r.ended = fmt::format("ended at cycle {}: {}", jr.model_stop_cycle, jr.model_stop);
    if (jr.stop.reason != StopReason::Halt) r.stopped = fmt::format("the machine stopped: {}", stop_name(jr.stop.reason));
    if (!q.snapshot_cycles.empty()) r.snapshots = jacobian_snapshots(scene, q);
    if (q.advance) q.advance(kJacobianCycleCost * q.cycles);
  } else {
    NeighbourExtras ex;
    ChangeCounter changes(scene);
    ex.on_cycle = [&](int c, const State& machine, const SiteLists& chosen) {
      if (wanted(q, c)) r.snapshots.push_back({c, machine, ""});
      changes.cycle(c, chosen);
      if (q.advance) q.advance(1);
    };
    r.pc = compare_neighbour(scene, q.profile, q.cycles, &ex, q.with_double);
    r.breakdown = ex.cycles_breakdown;
    r.sections = ex.cycles_sections;
    r.timed_cycles = ex.cycles_run;
    r.breakdown_of = fmt::format("the mean of cycles 1-{}", ex.cycles_run);
    r.note = ex.profile_note;
    r.stopped = ex.stopped;
    r.changes = std::move(changes.out);
  }
  for (const CycleComparison& c : r.pc.cycles)
    if (c.cycle >= 1) r.cycles_time += c.machine_time, ++r.cycles_counted;
  return r;
}

}  // namespace maniac::report
