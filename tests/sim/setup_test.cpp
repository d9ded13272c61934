// Set-up (issue #20, D9): the candidates of every point, chosen once at the
// start, are exactly the brute-force search's, and cost O(N) in work, not
// O(N^2) (4 x 10^4 points took over a minute); a run whose lists cannot fit
// is refused before any is made, with the figure it would need. Work is
// counted (sites looked at), never timed.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>

#include "emulator/files/home.hpp"
#include "emulator/files/input_error.hpp"
#include "sim/cell_list.hpp"
#include "sim/fixed40.hpp"
#include "sim/memory.hpp"
#include "sim/neighbours.hpp"
#include "sim/plan.hpp"
#include "sim/scene.hpp"
#include "sim/state.hpp"

namespace maniac::sim {
namespace {

Scene scene(const std::string& name) { return load_scene(home_path("sim/scenes/" + name + ".toml")); }

// Problem 1 with its lattice spacing divided by s: about 256 s^2 points in
// the same vessel (so the 40-bit words keep their scale).
Scene finer_problem1(double s, Precision p) {
  Scene sc = scene("problem1");
  sc.spacing /= s;
  sc.a /= s;  // the same a / r between neighbours (the 40-bit words keep their scale)
  sc.expected_points = 0;
  sc.precision = p;
  return sc;
}

// The double model's set-up search, as the plan makes it (4 spacings of ghost margin).
SiteLists by_cell_list(const Scene& sc, const State& st) {
  SiteLists lists;
  nearest_by_cell_list(make_geometry(sc), st, sc.candidates, lists, 1, 4.0 * sc.spacing);
  return lists;
}

TEST(SetUp, DoubleCandidatesAreTheBruteForceSearchs) {
  for (const char* name : {"problem1", "problem2", "stress-lattice", "stress-wall", "stress-coincident"}) {
    for (const TieRule rule : {TieRule::Max, TieRule::Euclidean, TieRule::Index}) {
      Scene sc = scene(name);
      if (sc.method != Method::Neighbour) continue;
      sc.ties = rule;
      const State st = make_lattice(sc).state;
      EXPECT_EQ(by_cell_list(sc, st).sites, nearest_by_brute_force(make_geometry(sc), st, sc.candidates).sites) << name;
      // And the plan's own, which a run starts from.
      sc.precision = Precision::Double;
      EXPECT_EQ(NeighbourPlan(sc).run().candidates.sites, nearest_by_brute_force(make_geometry(sc), st, sc.candidates).sites) << name;
    }
  }
}

TEST(SetUp, DoubleCandidatesOfAShakenGasAreTheBruteForceSearchs) {
  // Positions off the lattice (no ties), and the many ties of a lattice,
  // with more candidates than the 1953 fifty, up to every site there is.
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> jiggle(-0.3, 0.3);
  for (const int candidates : {8, 50, 200}) {
    Scene sc = scene("problem1");
    sc.candidates = candidates;
    State st = make_lattice(sc).state;
    for (std::size_t i = 0; i < st.size(); i += 3) st.x[i] += jiggle(rng), st.y[i] += jiggle(rng);
    EXPECT_EQ(by_cell_list(sc, st).sites, nearest_by_brute_force(make_geometry(sc), st, sc.candidates).sites) << candidates;
  }
}

TEST(SetUp, FortyBitCandidatesAreTheBruteForceSearchs) {
  for (const char* name : {"problem1", "problem2"}) {
    for (const TieRule rule : {TieRule::Max, TieRule::Euclidean, TieRule::Index}) {
      Scene sc = scene(name);
      sc.precision = Precision::Fixed40;
      sc.ties = rule;
      Fixed40Model model(sc);
      EXPECT_EQ(model.candidates().sites, model.candidates_by_brute_force().sites) << name;
    }
  }
  for (const int candidates : {8, 200, 1000}) {  // 1000: more than the 255 other sites and their images hold nearby
    Scene sc = scene("problem1");
    sc.precision = Precision::Fixed40;
    sc.candidates = candidates;
    Fixed40Model model(sc);
    EXPECT_EQ(model.candidates().sites, model.candidates_by_brute_force().sites) << candidates;
  }
  Fixed40Model finer(finer_problem1(2, Precision::Fixed40));  // about 1,000 points, spacing 1/2
  EXPECT_EQ(finer.candidates().sites, finer.candidates_by_brute_force().sites);
}

// Work at two point counts ten times apart: a tenfold gas must cost about tenfold (the
// brute-force search: a hundredfold). Generous: at most twice linear.
TEST(SetUp, WorkGrowsAsThePointCount) {
  for (const Precision p : {Precision::Double, Precision::Fixed40}) {
    // 10^4 and 10^5 points in double; the 40-bit model (whose set-up also
    // converts every value to words) at 2,500 and 25,000.
    const double s = p == Precision::Double ? 6.25 : 3.125;
    const Scene small = finer_problem1(s, p), large = finer_problem1(s * 3.162, p);
    long long work_small = 0, work_large = 0;
    std::size_t n_small = 0, n_large = 0;
    if (p == Precision::Double) {
      const NeighbourPlan a(small), b(large);
      work_small = a.run().search_work, n_small = a.run().state.size();
      work_large = b.run().search_work, n_large = b.run().state.size();
    } else {
      const Fixed40Model a(small), b(large);
      work_small = a.search_work(), n_small = a.x().size();
      work_large = b.search_work(), n_large = b.x().size();
    }
    ASSERT_GE(n_small, p == Precision::Double ? 9000u : 2250u);
    ASSERT_GE(n_large, 9 * n_small);
    const double points = static_cast<double>(n_large) / static_cast<double>(n_small);
    const double work = static_cast<double>(work_large) / static_cast<double>(work_small);
    // The figures of docs/reliability.md ("Set-up").
    std::printf("%s: %zu points %lld sites looked at, %zu points %lld: points x%.2f, work x%.2f\n",
                p == Precision::Double ? "double" : "fixed40", n_small, work_small, n_large, work_large, points, work);
    EXPECT_LE(work, 2.0 * points) << n_small << " points: " << work_small << " sites looked at; " << n_large << ": " << work_large;
    // Per point, a few hundred sites (50 candidates), not the whole gas.
    EXPECT_LE(work_large / static_cast<long long>(n_large), 2000) << "precision " << static_cast<int>(p);
  }
}

TEST(SetUp, ListsThatCannotFitAreRefusedWithTheirFigure) {
  Scene sc = parse_scene("[neighbours]\ncandidates = 1000\n", "big.toml");
  EXPECT_NEAR(bytes_needed(sc, 10'000'000), 1e7 * (64 + 64 + 4000), 1e6);
  const double limit = 8.0 * (1 << 30);  // 8 GiB (the fault case lists_that_cannot_fit_are_refused sets ulimit -v)
  try {
    check_fits(sc, 10'000'000, limit);
    FAIL() << "10^7 points with 1,000 candidates fit in 8 GiB";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "big.toml:2:14: error: 10000000 points with 1000 candidates each need at least 38.4 GiB for their lists, more than "
                 "the 8.0 GiB this process may take (expected fewer points (a larger gas.spacing) or fewer candidates)");
  }
  EXPECT_NO_THROW(check_fits(sc, 100'000, limit));  // 0.4 GiB
  EXPECT_GT(bytes_available(), 0.0);
}

}  // namespace
}  // namespace maniac::sim
