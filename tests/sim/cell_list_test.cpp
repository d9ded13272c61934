// The cell list stays exact and its work per point stays bounded as N grows,
// whatever a blown-up point or a sparse front near a wall does. Work is
// counted (sites looked at, brute-force searches), never timed.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "emulator/files/home.hpp"
#include "sim/cell_list.hpp"
#include "sim/geometry.hpp"
#include "sim/neighbours.hpp"
#include "sim/plan.hpp"
#include "sim/scene.hpp"
#include "sim/state.hpp"

namespace maniac::sim {
namespace {

// Problem 1 in a vessel scaled s times (the accuracy sweep's N study).
Scene scaled_problem1(int s) {
  Scene sc = load_scene(home_path("sim/scenes/problem1.toml"));
  sc.left *= s;
  sc.right *= s;
  sc.bottom *= s;
  sc.top *= s;
  sc.surface *= s;
  sc.gas_top *= s;
  sc.prominence_base *= s;
  sc.prominence_height *= s;
  sc.expected_points = 0;
  return sc;
}

void add_point(State& st, double x, double y) {
  st.x.push_back(x);
  st.y.push_back(y);
  for (auto* v : {&st.vx, &st.vy, &st.fx, &st.fy}) v->push_back(0.0);
}

// A row of lone points just above the bottom wall, `apart` spacings apart:
// each one's eight reach past the ghost margin (its own image is its nearest).
State with_sparse_front(const Scene& sc, double apart) {
  State st = make_lattice(sc).state;
  for (double x = sc.left + 0.5; x < sc.right; x += apart) add_point(st, x, sc.bottom + 0.5);
  return st;
}

CellListStats search(const Scene& sc, const State& st, SiteLists& lists, double margin = 4.0) {
  return nearest_by_cell_list(make_geometry(sc), st, sc.neighbours, lists, 1, margin);
}

void expect_brute_force_lists(const Scene& sc, const State& st, const SiteLists& lists) {
  const SiteLists brute = nearest_by_brute_force(make_geometry(sc), st, sc.neighbours);
  ASSERT_EQ(lists.sites.size(), brute.sites.size());
  for (int i = 0; i < static_cast<int>(st.size()); ++i)
    for (int k = 0; k < brute.width; ++k) ASSERT_EQ(lists.of(i)[k], brute.of(i)[k]) << "point " << i << " rank " << k;
}

double looked_at_per_point(const CellListStats& w, const State& st) {
  return static_cast<double>(w.looked_at) / static_cast<double>(st.size());
}

// A lattice looks at about 6 entries per cell in 9 cells; the bound leaves
// room for the walls' ghosts and is far below N at every size tested.
constexpr double kLookedAtBound = 150.0;

TEST(CellListWork, ABlownUpPointDoesNotStretchTheGrid) {
  // Before the grid was clipped at the walls, one point at -1e5 made cells
  // ~100 spacings wide: every point looked at most of the gas (O(N^2)).
  for (int s : {2, 8}) {
    const Scene sc = scaled_problem1(s);
    State st = make_lattice(sc).state;
    st.x[0] = sc.left - 1e5;
    st.vx[0] = -1e4;
    SiteLists lists;
    const CellListStats w = search(sc, st, lists);
    EXPECT_EQ(w.fallbacks, 0) << "scale " << s;
    EXPECT_LT(looked_at_per_point(w, st), kLookedAtBound) << "scale " << s << ", N " << st.size();
    if (s == 2) expect_brute_force_lists(sc, st, lists);
  }
}

TEST(CellListWork, LonePointsNearAWallStayLocal) {
  // Before the search past the margin, each lone point near a wall was searched
  // by brute force: O(N) each, and their number grows with the front's length.
  std::vector<double> per_point;
  for (int s : {2, 8}) {
    const Scene sc = scaled_problem1(s);
    const State st = with_sparse_front(sc, 9.0);
    const int lone = static_cast<int>(st.size() - make_lattice(sc).state.size());
    SiteLists lists;
    const CellListStats w = search(sc, st, lists);
    EXPECT_EQ(w.fallbacks, 0) << "scale " << s;
    EXPECT_GE(w.past_margin, lone) << "scale " << s << ": the lone points should need the search past the margin";
    per_point.push_back(looked_at_per_point(w, st));
    EXPECT_LT(per_point.back(), kLookedAtBound) << "scale " << s << ", N " << st.size();
    if (s == 2) expect_brute_force_lists(sc, st, lists);
  }
  // 16 times the points: the work per point about the same, not 4 times more.
  EXPECT_LT(per_point[1], 1.5 * per_point[0]);
}

TEST(CellListWork, SearchPastTheMarginEqualsBruteForce) {
  // A tiny ghost margin sends most points near a wall or periodic side past
  // it; the lists must still be the exact ones, for both metrics and tie rules.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-9.9, 9.9);
  State st;
  for (int i = 0; i < 400; ++i) add_point(st, u(rng), u(rng));
  for (const char* walls : {"mirror", "periodic"})
    for (Metric m : {Metric::Manhattan, Metric::Euclidean})
      for (TieRule t : {TieRule::Euclidean, TieRule::Index}) {
        Scene sc = scaled_problem1(1);
        sc.left = sc.bottom = -10.0;
        sc.right = sc.top = 10.0;
        const WallModel w = std::string(walls) == "mirror" ? WallModel::Mirror : WallModel::Periodic;
        sc.walls = {w, w, w, w};
        sc.metric = m;
        sc.ties = t;
        SiteLists lists;
        const CellListStats stats = search(sc, st, lists, 0.25);
        EXPECT_GT(stats.past_margin, 20) << walls;
        EXPECT_EQ(stats.fallbacks, 0) << walls;
        expect_brute_force_lists(sc, st, lists);
      }
}

// The 1953 scenes' 50 candidates, as the double model chooses them (its
// set-up, and again each cycle in the robustness study's reading "candidates
// moved"). With cells grown with the count and the margin of the eight's
// search, problem 1's grid was a few cells: every point looked at 640 entries
// at set-up (some 1,200 once the gas has moved), and half the points searched
// past the margin. Now about 150, and the lists the brute-force search's.
TEST(CellListWork, TheProblemsFiftyCandidatesLookAtAFewCells) {
  for (const char* name : {"problem1", "problem2"}) {
    const Scene sc = load_scene(home_path(std::string("sim/scenes/") + name + ".toml"));
    ASSERT_EQ(sc.candidates, 50);
    const NeighbourPlan plan(sc);
    const State& st = plan.run().state;
    EXPECT_LT(static_cast<double>(plan.run().search_work) / static_cast<double>(st.size()), 300.0) << name;
    const SiteLists brute = nearest_by_brute_force(make_geometry(sc), st, sc.candidates);
    EXPECT_EQ(plan.run().candidates.sites, brute.sites) << name;
  }
}

// Found by fuzz_scene (tests/fuzz/scene/timeout_one_row_more_candidates_than_sites.toml):
// a gas of one row has no area, so its grid is 2^14 cells by 1, and a point
// that never fills its list (50 candidates, a dozen sites) searched rings to
// the grid's ends, each ring stepping over 2 x ring cells outside the grid:
// O(2^28) steps a point, a timeout under the sanitizers. Now only cells inside
// the grid are stepped: O(2^14) a point at worst, and the lists as before.
TEST(CellListWork, AGasOfOneRowStepsOnlyThroughItsCells) {
  Scene sc = load_scene(home_path("sim/scenes/problem1.toml"));
  sc.spacing = 2.5;
  sc.surface = -0.5;
  sc.gas_top = 2.5;
  sc.prominence_base = sc.prominence_height = 0.0;
  sc.expected_points = 0;
  const State st = make_lattice(sc).state;
  ASSERT_LT(st.size(), 50u);
  for (const int count : {8, 50}) {
    SiteLists lists;
    const CellListStats w = nearest_by_cell_list(make_geometry(sc), st, count, lists, 1, 4.0 * sc.spacing);
    EXPECT_EQ(lists.sites, nearest_by_brute_force(make_geometry(sc), st, count).sites) << count;
    EXPECT_LE(w.cells / static_cast<long long>(st.size()), 4 << 14) << count << " in " << st.size() << " points";
  }
}

}  // namespace
}  // namespace maniac::sim
