// The free-surface reading of LA-1557's "special treatment" of the points on
// the boundary of the gas (gas.free_surface = "excluded", sim/surface.hpp):
// the surface points are left out of E1 and E2, and nothing else changes.
#include <gtest/gtest.h>

#include <cmath>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/home.hpp"
#include "emulator/files/input_error.hpp"
#include "sim/plan.hpp"
#include "sim/scene.hpp"
#include "sim/surface.hpp"
#include "tests/sim/lattice_scene.hpp"

namespace maniac::sim {
namespace {

Scene problem1(FreeSurface f) {
  Scene s = load_scene(home_path("sim/scenes/problem1.toml"));
  s.free_surface = f;
  return s;
}

std::vector<int> surface_points(const NeighbourPlan& plan) {
  std::vector<int> out;
  const NeighbourRun& r = plan.run();
  for (int i = 0; i < static_cast<int>(r.state.size()); ++i)
    if (on_free_surface(r.geometry, r.state, r.chosen, i)) out.push_back(i);
  return out;
}

TEST(FreeSurface, AFlatGasHasItsLowestRowOnTheSurfaceAndNoOtherPoint) {
  // Problem 1 without the prominence: the 16 points of the bottom row have
  // nothing below them among their eight; the mirror walls' images fill the
  // sides and the lid, so no other point is on the surface.
  Scene s = problem1(FreeSurface::Excluded);
  s.prominence_height = 0.0;
  s.expected_points = 240;
  NeighbourPlan plan(s);
  std::vector<int> bottom_row;
  for (int i = 0; i < 16; ++i) bottom_row.push_back(i);
  EXPECT_EQ(surface_points(plan), bottom_row);
}

TEST(FreeSurface, APeriodicLatticeHasNoSurface) {
  Scene s = periodic_lattice_scene("neighbour");
  NeighbourPlan plan(s);
  EXPECT_TRUE(surface_points(plan).empty());
}

TEST(FreeSurface, ExcludedChangesEOneAndETwoAndNothingElse) {
  Scene with = problem1(FreeSurface::Excluded), without = problem1(FreeSurface::None);
  NeighbourPlan a(with), b(without);
  bool ratio_differs = false;
  for (int c = 1; c <= 40; ++c) {
    a.step();
    b.step();
    const Record ra = a.record(), rb = b.record();
    // The motion is the same, bit for bit, and so are the lists.
    ASSERT_EQ(a.run().state.x, b.run().state.x) << "cycle " << c;
    ASSERT_EQ(a.run().state.y, b.run().state.y) << "cycle " << c;
    ASSERT_EQ(a.run().state.vx, b.run().state.vx) << "cycle " << c;
    ASSERT_EQ(a.run().state.vy, b.run().state.vy) << "cycle " << c;
    ASSERT_EQ(a.run().chosen.sites, b.run().chosen.sites) << "cycle " << c;
    // The whole gas's energy and momentum are the same too.
    EXPECT_EQ(ra.energy, rb.energy) << "cycle " << c;
    EXPECT_EQ(ra.momentum_y, rb.momentum_y) << "cycle " << c;
    // E1 and E2 are the sums over the points off the surface.
    const State& s = a.run().state;
    const std::vector<int> surface = surface_points(a);
    ASSERT_FALSE(surface.empty()) << "cycle " << c;
    double e1 = 0, e2 = 0;
    std::size_t next = 0;
    for (int i = 0; i < static_cast<int>(s.size()); ++i) {
      if (next < surface.size() && surface[next] == i) {
        ++next;
        continue;
      }
      e1 += s.vx[static_cast<std::size_t>(i)] * s.vx[static_cast<std::size_t>(i)];
      e2 += s.vy[static_cast<std::size_t>(i)] * s.vy[static_cast<std::size_t>(i)];
    }
    EXPECT_EQ(ra.e1, 0.5 * s.mass * e1) << "cycle " << c;
    EXPECT_EQ(ra.e2, 0.5 * s.mass * e2) << "cycle " << c;
    EXPECT_LT(ra.e2, rb.e2) << "cycle " << c;  // the surface points move: leaving them out takes energy away
    ratio_differs = ratio_differs || ra.ratio() != rb.ratio();
  }
  EXPECT_TRUE(ratio_differs);
}

TEST(FreeSurface, TheFortyBitModelAndTheProgramsRefuseIt) {
  // The 1953 programs (and their model) sum every point: a scene asking
  // otherwise of them is refused with its key named.
  const std::string text = read_file(home_path("sim/scenes/problem1.toml"));
  const std::string excluded = std::string(text).replace(text.find("mass = 1.0"), 10, "mass = 1.0\nfree_surface = \"excluded\"");
  EXPECT_EQ(parse_scene(excluded, "p.toml").free_surface, FreeSurface::Excluded);
  std::string fixed = excluded;
  fixed.replace(fixed.find("precision = \"double\""), 20, "precision = \"fixed40\"");
  try {
    parse_scene(fixed, "p.toml");
    FAIL() << "a 40-bit scene with the surface excluded was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gas.free_surface"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace maniac::sim
