#include "sim/plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/cell_list.hpp"
#include "sim/memory.hpp"
#include "sim/parallel.hpp"
#include "sim/surface.hpp"

namespace maniac::sim {

namespace {

constexpr double kGhostMargin = 4.0;  // lattice spacings; only speed depends on it

double ghost_margin(const Scene& s) { return kGhostMargin * s.spacing; }

void choose_candidates(NeighbourRun& r) {
  // The cell list ranks as the brute-force search does and gives the same
  // lists (sim/cell_list.hpp), in O(N) instead of O(N^2) (issue #20, D9).
  // The ghost margin grown with the count-th candidate's reach (the area
  // holding `count` points grows as count, its radius as the square root), so
  // that few points near a wall need the search past the margin: only the
  // speed depends on it.
  const double margin = ghost_margin(r.scene) * std::max(1.0, std::sqrt(r.scene.candidates / 8.0));
  r.search_work += nearest_by_cell_list(r.geometry, r.state, r.scene.candidates, r.candidates, 1, margin).looked_at;
  r.x_at_choice = r.state.x;
  r.y_at_choice = r.state.y;
  ++r.refreshes;
}

// ---- stages ---------------------------------------------------------------

// v += h (F / m) [+ h g]: half a step for the leapfrog, a whole one for Euler.
template <bool Gravity>
class Kick final : public Stage {
 public:
  Kick(double h, double gx, double gy) : h_(h), gx_(h * gx), gy_(h * gy) {}
  void run(NeighbourRun& r) override {
    State& s = r.state;
    const double k = h_ / s.mass;
    const std::size_t n = s.size();
    for (std::size_t i = 0; i < n; ++i) {
      s.vx[i] += k * s.fx[i];
      s.vy[i] += k * s.fy[i];
      if constexpr (Gravity) {
        s.vx[i] += gx_;
        s.vy[i] += gy_;
      }
    }
  }
  const char* name() const override { return Gravity ? "kick+gravity" : "kick"; }

 private:
  double h_, gx_, gy_;
};

class Drift final : public Stage {
 public:
  explicit Drift(double dt) : dt_(dt) {}
  void run(NeighbourRun& r) override {
    State& s = r.state;
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.x[i] += dt_ * s.vx[i];
      s.y[i] += dt_ * s.vy[i];
    }
  }
  const char* name() const override { return "drift"; }

 private:
  double dt_;
};

// The reflecting backstop of mirror and reflect walls: a point that crossed a
// wall is put back at its mirror position with its normal velocity reversed.
class Bounce final : public Stage {
 public:
  explicit Bounce(const Scene& sc) {
    auto has = [](WallModel m) { return m == WallModel::Mirror || m == WallModel::Reflect; };
    if (has(sc.walls.left)) walls_.push_back({true, sc.left, -1});
    if (has(sc.walls.right)) walls_.push_back({true, sc.right, +1});
    if (has(sc.walls.bottom)) walls_.push_back({false, sc.bottom, -1});
    if (has(sc.walls.top)) walls_.push_back({false, sc.top, +1});
  }
  void run(NeighbourRun& r) override {
    State& s = r.state;
    r.bounces = 0;
    for (const Wall& w : walls_) {
      std::vector<double>& pos = w.along_x ? s.x : s.y;
      std::vector<double>& vel = w.along_x ? s.vx : s.vy;
      for (std::size_t i = 0; i < s.size(); ++i) {
        const bool crossed = w.side < 0 ? pos[i] < w.position : pos[i] > w.position;
        if (crossed) {
          pos[i] = 2.0 * w.position - pos[i];
          vel[i] = -vel[i];
          ++r.bounces;
        }
      }
    }
  }
  const char* name() const override { return "bounce"; }
  bool empty() const { return walls_.empty(); }

 private:
  struct Wall {
    bool along_x;
    double position;
    int side;  // -1: the gas is above/right of it; +1: below/left
  };
  std::vector<Wall> walls_;
};

class Wrap final : public Stage {
 public:
  void run(NeighbourRun& r) override {
    State& s = r.state;
    const Geometry& g = r.geometry;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (g.periodic_x) {
        if (s.x[i] < g.left) s.x[i] += g.period_x;
        else if (s.x[i] >= g.right) s.x[i] -= g.period_x;
      }
      if (g.periodic_y) {
        if (s.y[i] < g.bottom) s.y[i] += g.period_y;
        else if (s.y[i] >= g.top) s.y[i] -= g.period_y;
      }
    }
  }
  const char* name() const override { return "wrap"; }
};

class RefreshEvery final : public Stage {
 public:
  void run(NeighbourRun& r) override {
    if ((r.cycle + 1) % r.scene.refresh_every == 0) choose_candidates(r);
  }
  const char* name() const override { return "refresh-every"; }
};

class RefreshMoved final : public Stage {
 public:
  void run(NeighbourRun& r) override {
    const State& s = r.state;
    const double limit = r.scene.refresh_distance * r.scene.refresh_distance;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double dx = s.x[i] - r.x_at_choice[i], dy = s.y[i] - r.y_at_choice[i];
      if (dx * dx + dy * dy > limit) {
        choose_candidates(r);
        return;
      }
    }
  }
  const char* name() const override { return "refresh-moved"; }
};

class ChooseFromCandidates final : public Stage {
 public:
  void run(NeighbourRun& r) override { choose_neighbours(r); }
  const char* name() const override { return "choose-8-of-50"; }
};

class ChooseByCellList final : public Stage {
 public:
  void run(NeighbourRun& r) override {
    nearest_by_cell_list(r.geometry, r.state, r.scene.neighbours, r.chosen, r.scene.threads, ghost_margin(r.scene));
  }
  const char* name() const override { return "cell-list-knn"; }
};

class Symmetrise final : public Stage {
 public:
  void run(NeighbourRun& r) override { build_symmetric(r.geometry, r.state, r.chosen, r.scene.variant, r.pairs); }
  const char* name() const override { return "symmetrise"; }
};

class ListForces final : public Stage {
 public:
  ListForces(ListForceKernel k, int threads) : kernel_(k), threads_(threads) {}
  void run(NeighbourRun& r) override {
    parallel_for(threads_, static_cast<int>(r.state.size()),
                 [&](int b, int e) { kernel_(r.geometry, r.law, r.state, r.chosen, b, e); });
  }
  const char* name() const override { return "forces"; }

 private:
  ListForceKernel kernel_;
  int threads_;
};

class PairForces final : public Stage {
 public:
  PairForces(PairForceKernel k, int threads) : kernel_(k), threads_(threads) {}
  void run(NeighbourRun& r) override {
    parallel_for(threads_, static_cast<int>(r.state.size()),
                 [&](int b, int e) { kernel_(r.geometry, r.law, r.state, r.pairs, b, e); });
  }
  const char* name() const override { return "forces-symmetric"; }

 private:
  PairForceKernel kernel_;
  int threads_;
};

class Clock final : public Stage {
 public:
  void run(NeighbourRun& r) override {
    ++r.cycle;
    r.time = r.cycle * r.scene.dt;  // a product, not a running sum: no drift
  }
  const char* name() const override { return "clock"; }
};

// ---- probes ---------------------------------------------------------------

class EnergyProbe final : public Probe {
 public:
  void measure(const NeighbourRun& r, Record& out) override {
    const State& s = r.state;
    double gravity = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) gravity -= s.mass * (r.scene.gravity_x * s.x[i] + r.scene.gravity_y * s.y[i]);
    const double pair = r.symmetric ? potential_energy(r.geometry, r.law, s, r.pairs) : potential_energy(r.geometry, r.law, s, r.chosen);
    // The whole gas's kinetic energy, also when E1 and E2 leave the surface points out.
    double e1 = out.e1, e2 = out.e2;
    if (!r.counted.empty()) {
      double sx = 0, sy = 0;
      for (std::size_t i = 0; i < s.size(); ++i) sx += s.vx[i] * s.vx[i], sy += s.vy[i] * s.vy[i];
      e1 = 0.5 * s.mass * sx, e2 = 0.5 * s.mass * sy;
    }
    out.energy = e1 + e2 + pair + gravity;
  }
};

class MomentumProbe final : public Probe {
 public:
  void measure(const NeighbourRun& r, Record& out) override {
    double px = 0, py = 0;
    for (std::size_t i = 0; i < r.state.size(); ++i) {
      px += r.state.vx[i];
      py += r.state.vy[i];
    }
    out.momentum_x = r.state.mass * px;
    out.momentum_y = r.state.mass * py;
    const double total = r.state.mass * static_cast<double>(r.state.size());
    out.e1_bulk = out.momentum_x * out.momentum_x / (2 * total);
    out.e2_bulk = out.momentum_y * out.momentum_y / (2 * total);
    if (!r.counted.empty()) {
      // The centre-of-mass parts of what E1 and E2 count: the counted points' own.
      double cx = 0, cy = 0, n = 0;
      for (std::size_t i = 0; i < r.state.size(); ++i)
        if (r.counted[i]) cx += r.state.vx[i], cy += r.state.vy[i], n += 1;
      const double m = r.state.mass * n;
      out.e1_bulk = m > 0 ? (r.state.mass * cx) * (r.state.mass * cx) / (2 * m) : 0.0;
      out.e2_bulk = m > 0 ? (r.state.mass * cy) * (r.state.mass * cy) / (2 * m) : 0.0;
    }
    // The pair forces' impulse over a cycle (gravity's is external): zero
    // for forces equal and opposite. From the state alone, so a resumed run
    // records what an uninterrupted one does.
    double fx = 0, fy = 0;
    for (std::size_t i = 0; i < r.state.size(); ++i) {
      fx += r.state.fx[i];
      fy += r.state.fy[i];
    }
    out.momentum_error_x = r.scene.dt * fx;
    out.momentum_error_y = r.scene.dt * fy;
  }
};

class CentreProbe final : public Probe {
 public:
  void measure(const NeighbourRun& r, Record& out) override {
    double cx = 0, cy = 0;
    for (std::size_t i = 0; i < r.state.size(); ++i) {
      cx += r.state.x[i];
      cy += r.state.y[i];
    }
    out.centre_x = cx / static_cast<double>(r.state.size());
    out.centre_y = cy / static_cast<double>(r.state.size());
  }
};

class MinDistanceProbe final : public Probe {
 public:
  void measure(const NeighbourRun& r, Record& out) override {
    const State& s = r.state;
    const Geometry& g = r.geometry;
    double best = std::numeric_limits<double>::infinity();
    if (s.size() <= 5000) {
      for (std::size_t i = 0; i < s.size(); ++i)
        for (std::size_t j = i + 1; j < s.size(); ++j) {
          double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
          if (g.periodic_x) dx = wrap_difference(dx, g.period_x);
          if (g.periodic_y) dy = wrap_difference(dy, g.period_y);
          best = std::min(best, dx * dx + dy * dy);
        }
    } else {
      // Large runs: the nearest point is among the exact k nearest (modern mode).
      for (int i = 0; i < static_cast<int>(s.size()); ++i)
        for (int k = 0; k < r.chosen.width; ++k) {
          const std::int32_t site = r.chosen.of(i)[k];
          if (site < 0 || g.image_of(site) != 0) continue;
          best = std::min(best, make_key(g, s, i, site).r2);
        }
    }
    out.min_distance = std::sqrt(best);
  }
};

class NeighbourChangeProbe final : public Probe {
 public:
  void measure(const NeighbourRun& r, Record& out) override {
    int changed = 0, replaced = 0;
    const int w = r.chosen.width;
    std::vector<std::int32_t> now(static_cast<std::size_t>(w)), first(static_cast<std::size_t>(w));
    for (int i = 0; i < static_cast<int>(r.state.size()); ++i) {
      std::copy(r.chosen.of(i), r.chosen.of(i) + w, now.begin());
      std::copy(r.first_chosen.of(i), r.first_chosen.of(i) + w, first.begin());
      std::sort(now.begin(), now.end());
      std::sort(first.begin(), first.end());
      std::vector<std::int32_t> common;
      std::set_intersection(now.begin(), now.end(), first.begin(), first.end(), std::back_inserter(common));
      const int lost = w - static_cast<int>(common.size());
      replaced += lost;
      changed += lost > 0;
    }
    out.neighbour_changes = changed;
    out.neighbours_replaced = replaced;
  }
};

class CandidateMissProbe final : public Probe {
 public:
  void measure(const NeighbourRun& r, Record& out) override {
    out.candidate_misses = count_candidate_misses(r.geometry, r.state, r.candidates, r.chosen);
  }
};

class WallContactProbe final : public Probe {
 public:
  void measure(const NeighbourRun& r, Record& out) override {
    int contacts = 0;
    for (int i = 0; i < static_cast<int>(r.state.size()); ++i)
      for (int k = 0; k < r.chosen.width; ++k) {
        const std::int32_t site = r.chosen.of(i)[k];
        if (site >= 0 && r.geometry.image_of(site) != 0) {
          ++contacts;
          break;
        }
      }
    out.wall_contacts = contacts;
    out.bounces = r.bounces;
  }
};

}  // namespace

void choose_neighbours(NeighbourRun& r) {
  if (r.scene.precision == Precision::Modern)
    nearest_by_cell_list(r.geometry, r.state, r.scene.neighbours, r.chosen, r.scene.threads, ghost_margin(r.scene));
  else
    choose_from_candidates(r.geometry, r.state, r.candidates, r.scene.neighbours, r.chosen,
                           r.scene.walls.neighbours == WallNeighbours::Kept && !r.first_chosen.sites.empty() ? &r.first_chosen : nullptr);
}

std::vector<std::unique_ptr<Probe>> make_probes(const Scene& scene) {
  std::vector<std::unique_ptr<Probe>> probes_;
  const bool modern = scene.precision == Precision::Modern;
  for (Diagnostic d : scene.record) {
    switch (d) {
      case Diagnostic::Energy: probes_.push_back(std::make_unique<EnergyProbe>()); break;
      case Diagnostic::Momentum: probes_.push_back(std::make_unique<MomentumProbe>()); break;
      case Diagnostic::Centre: probes_.push_back(std::make_unique<CentreProbe>()); break;
      case Diagnostic::MinDistance: probes_.push_back(std::make_unique<MinDistanceProbe>()); break;
      case Diagnostic::NeighbourChanges: probes_.push_back(std::make_unique<NeighbourChangeProbe>()); break;
      case Diagnostic::CandidateMisses:
        if (!modern) probes_.push_back(std::make_unique<CandidateMissProbe>());
        break;
      case Diagnostic::WallContacts: probes_.push_back(std::make_unique<WallContactProbe>()); break;
      case Diagnostic::MinJacobian:
      case Diagnostic::MeshNeighbours: break;  // the Jacobian method's own
    }
  }
  return probes_;
}

NeighbourPlan::NeighbourPlan(const Scene& scene) {
  NeighbourRun& r = run_;
  r.scene = scene;
  r.geometry = make_geometry(scene);
  r.law = {scene.a, scene.alpha};
  r.state = make_lattice(scene).state;
  check_fits(scene, r.state.size());  // before any list is made
  r.symmetric = scene.variant != ForceVariant::OneSided;
  const bool modern = scene.precision == Precision::Modern;
  const int threads = modern ? scene.threads : 1;

  if (!modern) choose_candidates(r);
  r.refreshes = 0;
  choose_neighbours(r);
  r.first_chosen = r.chosen;
  if (r.symmetric) {
    build_symmetric(r.geometry, r.state, r.chosen, scene.variant, r.pairs);
    select_pair_kernel(r.geometry, r.law)(r.geometry, r.law, r.state, r.pairs, 0, static_cast<int>(r.state.size()));
  } else {
    select_list_kernel(r.geometry, r.law)(r.geometry, r.law, r.state, r.chosen, 0, static_cast<int>(r.state.size()));
  }

  // The step, stage by stage; each feature appears only if the scene has it.
  const bool gravity = scene.gravity_x != 0.0 || scene.gravity_y != 0.0;
  auto kick = [&](double h) -> std::unique_ptr<Stage> {
    if (gravity) return std::make_unique<Kick<true>>(h, scene.gravity_x, scene.gravity_y);
    return std::make_unique<Kick<false>>(h, 0.0, 0.0);
  };
  const bool leapfrog = scene.integrator == Integrator::Leapfrog;
  stages_.push_back(kick(leapfrog ? 0.5 * scene.dt : scene.dt));
  stages_.push_back(std::make_unique<Drift>(scene.dt));
  if (auto bounce = std::make_unique<Bounce>(scene); !bounce->empty()) stages_.push_back(std::move(bounce));
  if (r.geometry.periodic_x || r.geometry.periodic_y) stages_.push_back(std::make_unique<Wrap>());
  if (!modern && scene.refresh == Refresh::Every) stages_.push_back(std::make_unique<RefreshEvery>());
  if (!modern && scene.refresh == Refresh::Moved) stages_.push_back(std::make_unique<RefreshMoved>());
  if (modern) stages_.push_back(std::make_unique<ChooseByCellList>());
  else stages_.push_back(std::make_unique<ChooseFromCandidates>());
  if (r.symmetric) {
    stages_.push_back(std::make_unique<Symmetrise>());
    stages_.push_back(std::make_unique<PairForces>(select_pair_kernel(r.geometry, r.law), threads));
  } else {
    stages_.push_back(std::make_unique<ListForces>(select_list_kernel(r.geometry, r.law), threads));
  }
  if (leapfrog) stages_.push_back(kick(0.5 * scene.dt));
  stages_.push_back(std::make_unique<Clock>());

  probes_ = make_probes(scene);
}

void NeighbourPlan::step() {
  for (auto& stage : stages_) stage->run(run_);
}

Record NeighbourPlan::record() {
  Record out;
  out.cycle = run_.cycle;
  out.time = run_.time;
  const State& s = run_.state;
  double sx = 0, sy = 0;
  if (run_.scene.free_surface == FreeSurface::None) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      sx += s.vx[i] * s.vx[i];
      sy += s.vy[i] * s.vy[i];
    }
  } else {
    counted_points(run_.scene, run_.geometry, s, run_.chosen, run_.counted);
    for (std::size_t i = 0; i < s.size(); ++i)
      if (run_.counted[i]) {
        sx += s.vx[i] * s.vx[i];
        sy += s.vy[i] * s.vy[i];
      }
  }
  out.e1 = 0.5 * s.mass * sx;
  out.e2 = 0.5 * s.mass * sy;
  for (auto& p : probes_) p->measure(run_, out);
  return out;
}

std::vector<std::string> NeighbourPlan::stage_names() const {
  std::vector<std::string> names;
  for (const auto& s : stages_) names.emplace_back(s->name());
  return names;
}

}  // namespace maniac::sim
