#include "sim/jacobian.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "sim/cell_list.hpp"
#include "sim/neighbours.hpp"

namespace maniac::sim {

namespace {

int find_image(const Geometry& g, bool mx, double ox, bool my, double oy) {
  for (int m = 0; m < g.image_count; ++m) {
    const Image& im = g.images[static_cast<std::size_t>(m)];
    if (im.mirror_x == mx && im.mirror_y == my && (!mx || im.offset_x == ox) && (!my || im.offset_y == oy)) return m;
  }
  return -1;
}

}  // namespace

JacobianRun::JacobianRun(const Scene& scene) : scene_(scene), geometry_(make_geometry(scene)) {
  const Lattice lat = make_lattice(scene);
  state_ = lat.state;
  const int n = static_cast<int>(state_.size());
  std::map<std::pair<int, int>, int> at;
  int row_min = std::numeric_limits<int>::max(), row_max = std::numeric_limits<int>::min();
  for (int i = 0; i < n; ++i) {
    at[{lat.column[static_cast<std::size_t>(i)], lat.row[static_cast<std::size_t>(i)]}] = i;
    row_min = std::min(row_min, lat.row[static_cast<std::size_t>(i)]);
    row_max = std::max(row_max, lat.row[static_cast<std::size_t>(i)]);
  }
  const int columns = lat.columns;
  const Walls& w = scene.walls;
  const int T = geometry_.image_count;
  auto real = [&](int c, int r) {
    auto it = at.find({c, r});
    return it == at.end() ? -1 : it->second;
  };
  // Lattice places as make_lattice lays them out (the mesh's topology is the
  // lattice's, whatever the points' own starting positions).
  const double h = scene.spacing;
  auto place_x = [&](int c) { return scene.axis() + h * (c + 0.5 - 0.5 * columns); };
  auto place_y = [&](int r) { return scene.surface + h * (r + 0.5); };
  // The site standing at lattice place (c, r): a point; at the first place
  // beyond a mirror wall, the image of the point at the last place before it
  // (the mirror gas's lattice, as the neighbour method's images); otherwise
  // none (vacuum). A place inside the vessel is never an image place: a point
  // that is not within a spacing of a wall gets no wall cell.
  auto site_at = [&](int c, int r) -> std::int32_t {
    bool mx = false, my = false;
    double ox = 0, oy = 0;
    if (geometry_.periodic_x) c = (c % columns + columns) % columns;
    if (geometry_.periodic_y) {
      const int rows = row_max - row_min + 1;
      r = ((r - row_min) % rows + rows) % rows + row_min;
    }
    if (w.left == WallModel::Mirror && place_x(c) < scene.left && place_x(c + 1) > scene.left) ++c, mx = true, ox = 2 * scene.left;
    else if (w.right == WallModel::Mirror && place_x(c) > scene.right && place_x(c - 1) < scene.right)
      --c, mx = true, ox = 2 * scene.right;
    if (w.bottom == WallModel::Mirror && place_y(r) < scene.bottom && place_y(r + 1) > scene.bottom)
      ++r, my = true, oy = 2 * scene.bottom;
    else if (w.top == WallModel::Mirror && place_y(r) > scene.top && place_y(r - 1) < scene.top) --r, my = true, oy = 2 * scene.top;
    const int j = real(c, r);
    if (j < 0) return -1;
    const int m = find_image(geometry_, mx, ox, my, oy);
    return m < 0 ? -1 : j * T + m;
  };

  const double rho0 = scene.mass / (scene.spacing * scene.spacing);
  const int c_first = geometry_.periodic_x ? 0 : -1, c_last = columns;
  const int r_first = geometry_.periodic_y ? row_min : row_min - 1, r_last = row_max + 1;
  for (int r = r_first; r < r_last; ++r)
    for (int c = c_first; c < c_last; ++c) {
      Cell cell{};
      const std::int32_t s[4] = {site_at(c, r), site_at(c + 1, r), site_at(c + 1, r + 1), site_at(c, r + 1)};
      bool whole = true, any_real = false;
      int real_corners = 0;
      for (int k = 0; k < 4; ++k) {
        cell.corner[k] = s[k];
        whole = whole && s[k] >= 0;
        if (s[k] >= 0 && geometry_.image_of(s[k]) == 0) any_real = true, ++real_corners;
      }
      if (!whole || !any_real) continue;
      cell.initial_area = area(cell);
      cell.mass = rho0 * cell.initial_area;
      cell.gas_share = real_corners == 4 ? 1.0 : (real_corners == 2 ? 0.5 : 0.25);
      cells_.push_back(cell);
    }

  // A point's mass: a quarter of each cell it is a real corner of.
  point_mass_.assign(static_cast<std::size_t>(n), 0.0);
  for (const Cell& c : cells_)
    for (std::int32_t s : c.corner)
      if (geometry_.image_of(s) == 0) point_mass_[static_cast<std::size_t>(geometry_.point_of(s))] += 0.25 * c.mass;
  for (double& m : point_mass_)
    if (m == 0.0) m = 0.25 * scene.mass;  // a point on no cell (a lone tip): still moves ballistically

  mesh_neighbours_.resize(static_cast<std::size_t>(n));
  on_surface_.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i)
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if (dr == 0 && dc == 0) continue;
        const int c = lat.column[static_cast<std::size_t>(i)] + dc, r = lat.row[static_cast<std::size_t>(i)] + dr;
        const int j = real(c, r);
        if (j >= 0) mesh_neighbours_[static_cast<std::size_t>(i)].push_back(j);
        // An empty place that is not a wall's mirror side is vacuum: i is on the free surface.
        else if (site_at(c, r) < 0) on_surface_[static_cast<std::size_t>(i)] = 1;
      }
  Scene points_only = scene;
  points_only.walls = {WallModel::Open, WallModel::Open, WallModel::Open, WallModel::Open};
  search_ = make_geometry(points_only);
  search_.periodic_x = geometry_.periodic_x;
  search_.periodic_y = geometry_.periodic_y;

  pressure_.assign(cells_.size(), 0.0);
  compute_forces();
}

// A cell's corners, each the nearest image to corner 0 when periodic.
void JacobianRun::corners(const Cell& c, double (&x)[4], double (&y)[4]) const {
  for (int k = 0; k < 4; ++k) {
    x[k] = site_x(geometry_, state_, c.corner[k]);
    y[k] = site_y(geometry_, state_, c.corner[k]);
    if (k > 0) {
      if (geometry_.periodic_x) x[k] = x[0] + wrap_difference(x[k] - x[0], geometry_.period_x);
      if (geometry_.periodic_y) y[k] = y[0] + wrap_difference(y[k] - y[0], geometry_.period_y);
    }
  }
}

double JacobianRun::area(const Cell& c) const {
  // Half the cross product of the diagonals.
  double x[4], y[4];
  corners(c, x, y);
  return 0.5 * ((x[2] - x[0]) * (y[3] - y[1]) - (x[3] - x[1]) * (y[2] - y[0]));
}

void JacobianRun::compute_forces() {
  std::fill(state_.fx.begin(), state_.fx.end(), 0.0);
  std::fill(state_.fy.begin(), state_.fy.end(), 0.0);
  for (std::size_t ci = 0; ci < cells_.size(); ++ci) {
    const Cell& c = cells_[ci];
    const double j = area(c);
    if (!(j > 0.0)) {
      if (tangled_cycle_ < 0) {
        tangled_cycle_ = cycle_;
        tangled_cell_ = static_cast<int>(ci);
      }
      pressure_[ci] = 0.0;
      continue;
    }
    const double p = scene_.pressure * std::pow(c.initial_area / j, scene_.gamma);
    pressure_[ci] = p;
    double x[4], y[4];
    corners(c, x, y);
    for (int k = 0; k < 4; ++k) {
      if (geometry_.image_of(c.corner[k]) != 0) continue;  // the image's force belongs to the mirror gas
      const int next = (k + 1) % 4, prev = (k + 3) % 4;
      const std::size_t i = static_cast<std::size_t>(geometry_.point_of(c.corner[k]));
      state_.fx[i] += 0.5 * p * (y[next] - y[prev]);
      state_.fy[i] += 0.5 * p * (x[prev] - x[next]);
    }
  }
}

void JacobianRun::step() {
  if (!stopped_.empty()) return;
  const double dt = scene_.dt;
  const bool leapfrog = scene_.integrator == Integrator::Leapfrog;
  const double h = leapfrog ? 0.5 * dt : dt;
  auto kick = [&] {
    for (std::size_t i = 0; i < state_.size(); ++i) {
      state_.vx[i] += h * (state_.fx[i] / point_mass_[i] + scene_.gravity_x);
      state_.vy[i] += h * (state_.fy[i] / point_mass_[i] + scene_.gravity_y);
    }
  };
  kick();
  for (std::size_t i = 0; i < state_.size(); ++i) {
    state_.x[i] += dt * state_.vx[i];
    state_.y[i] += dt * state_.vy[i];
  }
  bounces_ = 0;
  auto backstop = [&](WallModel m, std::vector<double>& pos, std::vector<double>& vel, double wall, bool below) {
    if (m != WallModel::Mirror && m != WallModel::Reflect) return;
    for (std::size_t i = 0; i < pos.size(); ++i)
      if (below ? pos[i] < wall : pos[i] > wall) {
        pos[i] = 2 * wall - pos[i];
        vel[i] = -vel[i];
        ++bounces_;
      }
  };
  backstop(scene_.walls.left, state_.x, state_.vx, scene_.left, true);
  backstop(scene_.walls.right, state_.x, state_.vx, scene_.right, false);
  backstop(scene_.walls.bottom, state_.y, state_.vy, scene_.bottom, true);
  backstop(scene_.walls.top, state_.y, state_.vy, scene_.top, false);
  for (std::size_t i = 0; i < state_.size(); ++i) {
    if (geometry_.periodic_x) {
      if (state_.x[i] < scene_.left) state_.x[i] += geometry_.period_x;
      else if (state_.x[i] >= scene_.right) state_.x[i] -= geometry_.period_x;
    }
    if (geometry_.periodic_y) {
      if (state_.y[i] < scene_.bottom) state_.y[i] += geometry_.period_y;
      else if (state_.y[i] >= scene_.top) state_.y[i] -= geometry_.period_y;
    }
  }
  ++cycle_;
  compute_forces();
  if (leapfrog) kick();
  if (tangled_cycle_ >= 0)
    stopped_ = fmt::format("the mesh tangled at cycle {} (t = {}): cell {} has J <= 0", tangled_cycle_, tangled_cycle_ * dt,
                           tangled_cell_);
}

double JacobianRun::total_cell_mass() const {
  double m = 0;
  for (const Cell& c : cells_) m += c.mass;
  return m;
}

Record JacobianRun::record() {
  Record out;
  out.cycle = cycle_;
  out.time = cycle_ * scene_.dt;
  const State& s = state_;
  double e1 = 0, e2 = 0, px = 0, py = 0, cx = 0, cy = 0, mass = 0, gravity = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double m = point_mass_[i];
    e1 += 0.5 * m * s.vx[i] * s.vx[i];
    e2 += 0.5 * m * s.vy[i] * s.vy[i];
    px += m * s.vx[i];
    py += m * s.vy[i];
    cx += m * s.x[i];
    cy += m * s.y[i];
    mass += m;
    gravity -= m * (scene_.gravity_x * s.x[i] + scene_.gravity_y * s.y[i]);
  }
  out.e1 = e1;
  out.e2 = e2;
  if (scene_.records(Diagnostic::Momentum)) out.momentum_x = px, out.momentum_y = py;
  if (scene_.records(Diagnostic::Centre)) out.centre_x = cx / mass, out.centre_y = cy / mass;
  if (scene_.records(Diagnostic::Energy) || scene_.records(Diagnostic::MinJacobian)) {
    double internal = 0, jmin = std::numeric_limits<double>::infinity();
    int jcell = -1;
    for (std::size_t ci = 0; ci < cells_.size(); ++ci) {
      const Cell& c = cells_[ci];
      const double j = area(c);
      if (j < jmin) jmin = j, jcell = static_cast<int>(ci);
      if (j <= 0) continue;
      // Internal energy per unit mass of P = P0 (J0/J)^gamma, zero at the start.
      const double rho0 = c.mass / c.initial_area, compression = c.initial_area / j;
      const double e = scene_.gamma == 1.0 ? scene_.pressure / rho0 * std::log(compression)
                                           : scene_.pressure / rho0 * (std::pow(compression, scene_.gamma - 1.0) - 1.0) /
                                                 (scene_.gamma - 1.0);
      internal += c.gas_share * c.mass * e;
    }
    out.energy = e1 + e2 + internal + gravity;
    if (scene_.records(Diagnostic::MinJacobian)) out.min_jacobian = jmin, out.min_jacobian_cell = jcell;
  }
  if (scene_.records(Diagnostic::MinDistance)) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < s.size(); ++i)
      for (std::size_t j = i + 1; j < s.size(); ++j) {
        double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
        if (geometry_.periodic_x) dx = wrap_difference(dx, geometry_.period_x);
        if (geometry_.periodic_y) dy = wrap_difference(dy, geometry_.period_y);
        best = std::min(best, dx * dx + dy * dy);
      }
    out.min_distance = std::sqrt(best);
  }
  if (scene_.records(Diagnostic::MeshNeighbours)) {
    // The cell list's lists are the brute-force search's (sim/cell_list.hpp), in O(N) a cycle, not O(N^2).
    SiteLists now;
    nearest_by_cell_list(search_, s, 8, now, 1, 4.0 * scene_.spacing);
    double all = 0, boundary = 0, interior = 0;
    int boundary_n = 0, interior_n = 0;
    for (int i = 0; i < static_cast<int>(s.size()); ++i) {
      const auto& mesh = mesh_neighbours_[static_cast<std::size_t>(i)];
      int kept = 0;
      for (int k = 0; k < 8; ++k)
        if (std::find(mesh.begin(), mesh.end(), now.of(i)[k]) != mesh.end()) ++kept;
      all += kept;
      // Kept as a share of what the point had: a wall or surface point starts with fewer than 8.
      const double share = mesh.empty() ? 0.0 : 8.0 * kept / static_cast<double>(mesh.size());
      if (on_surface_[static_cast<std::size_t>(i)]) boundary += share, ++boundary_n;
      else interior += share, ++interior_n;
    }
    out.mesh_kept_mean = all / static_cast<double>(s.size());
    out.mesh_kept_boundary = boundary_n ? boundary / boundary_n : NAN;
    out.mesh_kept_interior = interior_n ? interior / interior_n : NAN;
  }
  return out;
}

}  // namespace maniac::sim
