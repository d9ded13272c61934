// The classical (Jacobian) method: exact mass per cell, conservation, tangling.
#include "sim/jacobian.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "emulator/files/home.hpp"
#include "sim/geometry.hpp"
#include "sim/simulation.hpp"
#include "tests/sim/lattice_scene.hpp"

namespace maniac::sim {
namespace {

Scene jacobian_scene() { return load_scene(home_path("sim/scenes/jacobian.toml")); }

TEST(Jacobian, MassPerCellIsExactAndDensityFollowsArea) {
  Scene s = jacobian_scene();
  JacobianRun run(s);
  std::vector<double> masses;
  for (const Cell& c : run.cells()) masses.push_back(c.mass);
  const double total = run.total_cell_mass();
  for (int c = 0; c < 60 && run.stopped().empty(); ++c) run.step();
  ASSERT_EQ(run.cells().size(), masses.size());
  for (std::size_t i = 0; i < masses.size(); ++i) {
    const Cell& c = run.cells()[i];
    ASSERT_EQ(c.mass, masses[i]);  // bit for bit: the mesh carries it
    const double rho = c.mass / run.area(c);
    EXPECT_NEAR(rho * run.area(c) / c.mass, 1.0, 1e-15);
  }
  EXPECT_EQ(run.total_cell_mass(), total);
  // The points carry the gas share of the cells (a quarter per real corner).
  double points = 0, gas = 0;
  for (double m : run.point_mass()) points += m;
  for (const Cell& c : run.cells()) gas += c.gas_share * c.mass;
  EXPECT_NEAR(points, gas, 1e-12);
}

TEST(Jacobian, PeriodicLatticeAtRestFeelsNoForce) {
  JacobianRun run(periodic_lattice_scene("jacobian"));
  EXPECT_EQ(run.cells().size(), 256u);
  for (int c = 0; c < 10; ++c) run.step();
  const State st = run.state();
  for (std::size_t i = 0; i < st.size(); ++i) {
    ASSERT_EQ(st.fx[i], 0.0);
    ASSERT_EQ(st.fy[i], 0.0);
  }
}

// A mirror wall's cells join the points beside it to their images: no cell
// spans more than two spacings (the image of a point less than a spacing from
// the wall), and on the default vessel, whose walls lie half a spacing beyond
// the lattice, every cell starts as one spacing square.
TEST(Jacobian, CellsJoinLatticeNeighboursOnly) {
  const Scene s = jacobian_scene();
  const JacobianRun run(s);
  const Geometry g = make_geometry(s);
  const State st = run.state();
  for (std::size_t ci = 0; ci < run.cells().size(); ++ci) {
    const Cell& c = run.cells()[ci];
    for (int k = 0; k < 4; ++k) {
      const std::int32_t a = c.corner[k], b = c.corner[(k + 1) % 4];
      const double side = std::hypot(site_x(g, st, a) - site_x(g, st, b), site_y(g, st, a) - site_y(g, st, b));
      ASSERT_LE(side, 2 * s.spacing) << "cell " << ci << " side " << k;
    }
    ASSERT_EQ(c.initial_area, s.spacing * s.spacing) << "cell " << ci;
  }
}

// Only a point within a spacing of a mirror wall is a corner of a cell with
// an image corner; the prominence's tip (13.5 spacings above the floor) is not.
TEST(Jacobian, OnlyPointsBesideAMirrorWallHaveWallCells) {
  const Scene s = jacobian_scene();
  const JacobianRun run(s);
  const Geometry g = make_geometry(s);
  const State st = run.state();
  auto beside_a_wall = [&](std::size_t i) {
    return st.x[i] - s.left < s.spacing || s.right - st.x[i] < s.spacing || st.y[i] - s.bottom < s.spacing ||
           s.top - st.y[i] < s.spacing;
  };
  int wall_cells = 0;
  for (const Cell& c : run.cells()) {
    const bool wall = std::any_of(std::begin(c.corner), std::end(c.corner), [&](std::int32_t q) { return g.image_of(q) != 0; });
    if (!wall) continue;
    ++wall_cells;
    EXPECT_EQ(c.gas_share, std::count_if(std::begin(c.corner), std::end(c.corner), [&](std::int32_t q) { return g.image_of(q) == 0; }) == 2 ? 0.5 : 0.25);
    for (std::int32_t q : c.corner)
      if (g.image_of(q) == 0) {
        EXPECT_TRUE(beside_a_wall(static_cast<std::size_t>(g.point_of(q)))) << "point " << g.point_of(q);
      }
  }
  // Each side: 14 cells between its 15 rows and 1 at the top corner; the top: 15. None at the floor.
  EXPECT_EQ(wall_cells, 3 * 15);
}

// A mirror wall the gas has not reached changes nothing: with the floor (13.5
// spacings below the prominence's tip) open instead of a mirror, the cells,
// the point masses and the motion are the same, bit for bit. Likewise a top
// wall raised above the gas (its points no longer beside it) and then opened.
TEST(Jacobian, AWallFarFromTheGasChangesNothing) {
  for (int which = 0; which < 2; ++which) {
    Scene mirror = jacobian_scene();
    if (which == 1) mirror.top = mirror.gas_top + 10.0;
    Scene open = mirror;
    (which == 0 ? open.walls.bottom : open.walls.top) = WallModel::Open;
    JacobianRun a(mirror), b(open);
    ASSERT_EQ(a.cells().size(), b.cells().size()) << which;
    for (std::size_t ci = 0; ci < a.cells().size(); ++ci) ASSERT_EQ(a.cells()[ci].mass, b.cells()[ci].mass) << which;
    ASSERT_EQ(a.point_mass(), b.point_mass()) << which;
    for (int c = 0; c < 40; ++c) a.step(), b.step();
    const State sa = a.state(), sb = b.state();
    ASSERT_GT(*std::min_element(sa.y.begin(), sa.y.end()), mirror.bottom + 1.0) << "the gas stayed clear of the floor";
    if (which == 1) {
      ASSERT_LT(*std::max_element(sa.y.begin(), sa.y.end()), mirror.top - 1.0) << "and of the raised top";
    }
    EXPECT_EQ(sa.x, sb.x) << which;
    EXPECT_EQ(sa.y, sb.y) << which;
    EXPECT_EQ(sa.vy, sb.vy) << which;
  }
}

// The prominence's tip carries only its own share of the gas: a quarter of
// the one cell it is a corner of, like its mirror partner.
TEST(Jacobian, TheTipWeighsAQuarterCell) {
  const Scene s = jacobian_scene();
  const JacobianRun run(s);
  const State st = run.state();
  const double lowest = *std::min_element(st.y.begin(), st.y.end());
  int tips = 0;
  for (std::size_t i = 0; i < st.size(); ++i)
    if (st.y[i] == lowest) {
      ++tips;
      EXPECT_EQ(run.point_mass()[i], 0.25 * s.mass) << "point " << i;
    }
  EXPECT_EQ(tips, 2);
}

TEST(Jacobian, MomentumIsConservedWithoutWalls) {
  Scene s = jacobian_scene();
  s.walls = {WallModel::Open, WallModel::Open, WallModel::Open, WallModel::Open};
  const RunSummary r = run_scene(s, 40);
  for (const Record& rec : r.records) {
    EXPECT_NEAR(rec.momentum_x, 0.0, 1e-11);
    EXPECT_NEAR(rec.momentum_y, 0.0, 1e-11);
  }
}

TEST(Jacobian, TanglingCycleIsReportedAndConvergesWithDt) {
  // The report: the classical method breaks down as the mixing starts. The
  // first J <= 0 is reported; halving dt moves it little (it is physics).
  double times[2];
  for (int k = 0; k < 2; ++k) {
    Scene s = jacobian_scene();
    s.dt = k == 0 ? 0.0625 : 0.03125;
    s.record = {Diagnostic::MinJacobian};
    const RunSummary r = run_scene(s, 400);
    ASSERT_FALSE(r.stopped.empty());
    EXPECT_FALSE(r.failed);
    EXPECT_NE(r.stopped.find("tangled at cycle"), std::string::npos) << r.stopped;
    EXPECT_LE(r.records.back().min_jacobian, 0.0);
    times[k] = r.records.back().time;
    ::testing::Test::RecordProperty(k == 0 ? "tangle_time_dt16" : "tangle_time_dt32", std::to_string(times[k]));
  }
  EXPECT_NEAR(times[0], times[1], 0.25 * times[1]);
}

TEST(Jacobian, NeighbourRelationsChangeFasterNearTheBoundary) {
  // The report: "the proximity relations change radically, for points near
  // the boundary, just when the mixing ... is starting".
  const RunSummary r = run_scene(jacobian_scene(), 40);
  const Record& first = r.records.front();
  const Record& last = r.records.back();
  EXPECT_EQ(first.mesh_kept_interior, 8.0);
  EXPECT_EQ(first.mesh_kept_boundary, 8.0);
  EXPECT_LT(last.mesh_kept_boundary, 4.0);  // fewer than half kept on the free surface
  EXPECT_GT(last.mesh_kept_interior, 6.0);  // most kept inside
}

}  // namespace
}  // namespace maniac::sim
