// The neighbour method's checks with known answers (method-notes.md).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <utility>

#include "emulator/files/home.hpp"
#include "sim/cell_list.hpp"
#include "sim/forces.hpp"
#include "sim/plan.hpp"
#include "sim/scene.hpp"
#include "sim/simulation.hpp"
#include "tests/sim/lattice_scene.hpp"

namespace maniac::sim {
namespace {

Scene problem(const char* file) { return load_scene(home_path(std::string("sim/scenes/") + file)); }

// A perfect 16 x 16 lattice filling a periodic box.
Scene periodic_lattice(double vx, double vy, TieRule ties) {
  Scene s = periodic_lattice_scene("neighbour");
  s.velocity_x = vx;
  s.velocity_y = vy;
  s.ties = ties;
  return s;
}

double largest_force(const State& s) {
  double m = 0;
  for (std::size_t i = 0; i < s.size(); ++i) m = std::max({m, std::fabs(s.fx[i]), std::fabs(s.fy[i])});
  return m;
}

TEST(Lattice, ZeroNetForceAtRest) {
  NeighbourPlan plan(periodic_lattice(0, 0, TieRule::Euclidean));
  EXPECT_EQ(largest_force(plan.run().state), 0.0);
  for (int c = 0; c < 20; ++c) plan.step();
  EXPECT_EQ(largest_force(plan.run().state), 0.0);
  EXPECT_EQ(plan.record().e1, 0.0);
}

TEST(Lattice, ZeroNetForceMovingUniformly) {
  NeighbourPlan plan(periodic_lattice(0.3, -0.7, TieRule::Euclidean));
  for (int c = 0; c < 50; ++c) {
    plan.step();
    // Only rounding of the shifted coordinates (about 1e-15 of the unit force).
    ASSERT_LT(largest_force(plan.run().state), 1e-12) << "cycle " << c;
  }
}

TEST(Lattice, IndexTieRuleIsLopsided) {
  // Picking four of the eight tied at |dx| + |dy| = 2 by scan order pushes
  // every point: the check the zero-force test exists to catch.
  NeighbourPlan plan(periodic_lattice(0, 0, TieRule::Index));
  EXPECT_GT(largest_force(plan.run().state), 0.1);
}

TEST(Problem2, IsProblem1PlusHalfGTSquared) {
  Scene one = problem("problem1.toml");
  one.walls.top = WallModel::Open;
  one.walls.bottom = WallModel::Open;
  Scene two = one;
  two.gravity_y = -0.5;
  NeighbourPlan p1(one), p2(two);
  double worst = 0;
  for (int c = 1; c <= 100; ++c) {
    p1.step();
    p2.step();
    const State &a = p1.run().state, &b = p2.run().state;
    const double t = p1.run().time, drop = 0.5 * two.gravity_y * t * t;
    for (std::size_t i = 0; i < a.size(); ++i) {
      worst = std::max(worst, std::fabs(b.x[i] - a.x[i]));
      worst = std::max(worst, std::fabs(b.y[i] - (a.y[i] + drop)));
    }
    ASSERT_LT(worst, 1e-9) << "cycle " << c;
  }
  RecordProperty("largest_difference", fmt::format("{:.3g}", worst));
}

// The mirror partner of every point, from the exact initial coordinates.
std::vector<std::size_t> mirror_partners(const State& s) {
  std::map<std::pair<double, double>, std::size_t> at;
  for (std::size_t i = 0; i < s.size(); ++i) at[{s.x[i], s.y[i]}] = i;
  std::vector<std::size_t> partner(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) partner[i] = at.at({-s.x[i], s.y[i]});
  return partner;
}

void expect_mirror_exact(Scene scene) {
  NeighbourPlan plan(scene);
  const auto partner = mirror_partners(plan.run().state);
  for (int c = 1; c <= scene.cycles; ++c) {
    plan.step();
    const State& s = plan.run().state;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::size_t m = partner[i];
      ASSERT_EQ(s.x[m], -s.x[i]) << "cycle " << c << " point " << i;
      ASSERT_EQ(s.y[m], s.y[i]) << "cycle " << c << " point " << i;
      ASSERT_EQ(s.vx[m], -s.vx[i]) << "cycle " << c << " point " << i;
      ASSERT_EQ(s.vy[m], s.vy[i]) << "cycle " << c << " point " << i;
    }
  }
}

TEST(Mirror, Problem1IsSymmetricToTheBitFor100Cycles) { expect_mirror_exact(problem("problem1.toml")); }
TEST(Mirror, Problem2IsSymmetricToTheBitFor100Cycles) { expect_mirror_exact(problem("problem2.toml")); }
TEST(Mirror, SymmetrisedVariantIsSymmetricToo) {
  Scene s = problem("problem1.toml");
  s.variant = ForceVariant::Either;
  s.cycles = 40;
  expect_mirror_exact(s);
}

Scene open_box() {
  Scene s = parse_scene("", "open.toml");
  s.walls = {WallModel::Open, WallModel::Open, WallModel::Open, WallModel::Open};
  return s;
}

State random_points(int n, std::uint32_t seed, double half) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-half, half);
  State s;
  s.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    s.x[static_cast<std::size_t>(i)] = u(rng);
    s.y[static_cast<std::size_t>(i)] = u(rng);
  }
  return s;
}

TEST(Symmetrised, TotalForceAndTorqueVanish) {
  const Geometry g = make_geometry(open_box());
  const PairLaw law{1.0, 1.0};
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    State s = random_points(300, seed, 7.0);
    const SiteLists chosen = nearest_by_brute_force(g, s, 8);
    select_list_kernel(g, law)(g, law, s, chosen, 0, static_cast<int>(s.size()));
    const ForceSums one_sided = force_sums(s);
    EXPECT_GT(std::hypot(one_sided.fx, one_sided.fy), 1e-3) << "one-sided forces should not balance";
    for (ForceVariant v : {ForceVariant::Either, ForceVariant::Both}) {
      Interactions pairs;
      build_symmetric(g, s, chosen, v, pairs);
      select_pair_kernel(g, law)(g, law, s, pairs, 0, static_cast<int>(s.size()));
      double scale = 0;
      for (std::size_t i = 0; i < s.size(); ++i) scale += std::hypot(s.fx[i], s.fy[i]) * (1 + std::hypot(s.x[i], s.y[i]));
      const ForceSums t = force_sums(s);
      EXPECT_LT(std::fabs(t.fx), 1e-14 * scale) << "seed " << seed;
      EXPECT_LT(std::fabs(t.fy), 1e-14 * scale) << "seed " << seed;
      EXPECT_LT(std::fabs(t.torque), 1e-14 * scale) << "seed " << seed;
    }
  }
}

void expect_cell_list_matches(const Scene& scene, const State& s, int threads) {
  const Geometry g = make_geometry(scene);
  const SiteLists brute = nearest_by_brute_force(g, s, scene.neighbours);
  SiteLists cells;
  nearest_by_cell_list(g, s, scene.neighbours, cells, threads, 4.0);
  ASSERT_EQ(cells.sites.size(), brute.sites.size());
  for (int i = 0; i < static_cast<int>(s.size()); ++i)
    for (int k = 0; k < brute.width; ++k) ASSERT_EQ(cells.of(i)[k], brute.of(i)[k]) << "point " << i << " rank " << k;
}

TEST(CellList, EqualsBruteForceOnRandomPoints) {
  for (Metric m : {Metric::Manhattan, Metric::Euclidean})
    for (TieRule t : {TieRule::Euclidean, TieRule::Index}) {
      Scene open = open_box();
      open.metric = m;
      open.ties = t;
      expect_cell_list_matches(open, random_points(500, 7, 20.0), 2);
      Scene walled = problem("problem1.toml");
      walled.metric = m;
      walled.ties = t;
      walled.left = walled.bottom = -20.0;
      walled.right = walled.top = 20.0;
      expect_cell_list_matches(walled, random_points(500, 8, 19.9), 1);
    }
}

TEST(CellList, EqualsBruteForceOnLatticesWithTies) {
  for (TieRule t : {TieRule::Euclidean, TieRule::Index}) {
    Scene p = periodic_lattice(0, 0, t);
    expect_cell_list_matches(p, make_lattice(p).state, 2);
    Scene walled = problem("problem1.toml");
    walled.ties = t;
    expect_cell_list_matches(walled, make_lattice(walled).state, 2);
    walled.neighbours = 20;
    expect_cell_list_matches(walled, make_lattice(walled).state, 2);
  }
}

TEST(CellList, ModernModeRunsTheSamePhysics) {
  // With exact k nearest and the 1953 candidates still valid, the runs agree.
  Scene classic = problem("problem1.toml");
  classic.cycles = 20;
  Scene modern = classic;
  modern.precision = Precision::Modern;
  check_precision(modern, {});
  NeighbourPlan a(classic), b(modern);
  for (int c = 0; c < classic.cycles; ++c) {
    a.step();
    b.step();
    if (a.record().candidate_misses != 0) break;
    ASSERT_EQ(a.run().state.x, b.run().state.x) << "cycle " << c;
    ASSERT_EQ(a.run().state.y, b.run().state.y) << "cycle " << c;
  }
}

// E1/E2 at a fixed time against the step size, on a periodic lattice set
// moving by a small shear and compression wave. With |dx| + |dy| a square
// lattice has the diagonal and the two-steps-along-an-axis sites tied at 2,
// so any deformation switches neighbours at once; and the prominence scenes
// have ties at the eighth place on their free surface. Only the Euclidean
// ranking on a lattice without a free surface gives a smooth interval.
double ratio_at(Integrator integrator, double t_end, double dt) {
  Scene s = periodic_lattice(0, 0, TieRule::Euclidean);
  s.metric = Metric::Euclidean;
  s.integrator = integrator;
  s.dt = dt;
  s.record = {Diagnostic::NeighbourChanges};
  NeighbourPlan plan(s);
  State& st = plan.run().state;
  const double k = 2.0 * M_PI / 16.0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    st.vx[i] = 0.05 * std::sin(k * st.y[i]) + 0.03 * std::sin(k * st.x[i]);
    st.vy[i] = 0.02 * std::sin(k * st.x[i] + 1.0);
  }
  const int cycles = static_cast<int>(std::lround(t_end / dt));
  for (int c = 0; c < cycles; ++c) plan.step();
  const Record r = plan.record();
  EXPECT_EQ(r.neighbour_changes, 0) << "a neighbour switch spoils the smooth interval (dt " << dt << ")";
  return r.ratio();
}

void expect_order(Integrator integrator, double order) {
  // The order from successive differences: no reference run needed.
  const double t_end = 2.0;
  double r[4];
  for (int k = 0; k < 4; ++k) r[k] = ratio_at(integrator, t_end, 1.0 / (16 << k));
  const double p1 = std::log2(std::fabs((r[0] - r[1]) / (r[1] - r[2])));
  const double p2 = std::log2(std::fabs((r[1] - r[2]) / (r[2] - r[3])));
  ::testing::Test::RecordProperty("observed_order", std::to_string(p1) + " " + std::to_string(p2));
  EXPECT_NEAR(p1, order, 0.2) << r[0] << " " << r[1] << " " << r[2] << " " << r[3];
  EXPECT_NEAR(p2, order, 0.2) << r[0] << " " << r[1] << " " << r[2] << " " << r[3];
}

TEST(Convergence, LeapfrogIsSecondOrder) { expect_order(Integrator::Leapfrog, 2.0); }
TEST(Convergence, EulerIsFirstOrder) { expect_order(Integrator::Euler, 1.0); }

TEST(Plan, UnusedFeaturesHaveNoStage) {
  Scene s = problem("problem1.toml");
  s.walls = {WallModel::Open, WallModel::Open, WallModel::Open, WallModel::Open};
  const auto names = NeighbourPlan(s).stage_names();
  for (const auto& n : names) {
    EXPECT_NE(n, "bounce");
    EXPECT_NE(n, "kick+gravity");
    EXPECT_NE(n.rfind("refresh", 0), 0u);
  }
  const auto with = NeighbourPlan(problem("problem2.toml")).stage_names();
  EXPECT_NE(std::find(with.begin(), with.end(), "kick+gravity"), with.end());
  EXPECT_NE(std::find(with.begin(), with.end(), "bounce"), with.end());
}

TEST(Diagnostics, Problem1RecordsEveryCycle) {
  const RunSummary r = run_scene(problem("problem1.toml"));
  ASSERT_EQ(r.records.size(), 101u);
  EXPECT_TRUE(r.stopped.empty());
  EXPECT_GT(r.records.back().e1, 0.0);
  EXPECT_GT(r.records.back().e2, 0.0);
  EXPECT_NEAR(r.records.back().momentum_x, 0.0, 1e-9);  // mirror symmetry
  EXPECT_GE(r.records.back().candidate_misses, 0);
  EXPECT_GT(r.records.back().min_distance, 0.0);
}

}  // namespace
}  // namespace maniac::sim
