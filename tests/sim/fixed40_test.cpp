// The 40-bit model against double precision, and its overflow reports.
#include "sim/fixed40.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "emulator/files/home.hpp"
#include "emulator/files/input_error.hpp"
#include "sim/compare.hpp"
#include "sim/simulation.hpp"

namespace maniac::sim {
namespace {

Scene problem(const char* file) { return load_scene(home_path(std::string("sim/scenes/") + file)); }

TEST(Fixed40, AgreesWithDoubleToTheResolutionOfRSquaredOverTenCycles) {
  // r^2 is held to 2^-27 (scale 2^12), the coarsest quantity of the plan; over
  // the first cycles the runs stay within it. Afterwards the gap grows (the
  // motion amplifies differences) and is reported, not hidden.
  for (const char* name : {"problem1.toml", "problem2.toml"}) {
    const auto gaps = compare_precisions(problem(name), 100);
    ASSERT_EQ(gaps.size(), 101u) << name;
    for (int c = 0; c <= 10; ++c) {
      EXPECT_LE(gaps[static_cast<std::size_t>(c)].max_position, std::ldexp(1.0, -27)) << name << " cycle " << c;
      EXPECT_EQ(gaps[static_cast<std::size_t>(c)].neighbour_differences <= 2, true) << name << " cycle " << c;
    }
    ::testing::Test::RecordProperty(std::string(name) + "_gap_cycle_10", fmt::format("{:.3g}", gaps[10].max_position));
    ::testing::Test::RecordProperty(std::string(name) + "_gap_cycle_100", fmt::format("{:.3g}", gaps[100].max_position));
    EXPECT_LT(gaps[100].max_position, 1e-3) << name;
  }
}

TEST(Fixed40, EnergiesAreTheMachinesOwnAndCloseToDouble) {
  Scene d = problem("problem1.toml"), f = d;
  f.precision = Precision::Fixed40;
  d.cycles = f.cycles = 20;
  const RunSummary a = run_scene(d), b = run_scene(f);
  ASSERT_EQ(a.records.size(), b.records.size());
  // Each of the 256 squares is truncated to 2^-21 (scale 2^18, with room for
  // the sum), so the machine's E1 may sit up to 256 * 2^-21 * m/2 below.
  const double resolution = 256 * std::ldexp(1.0, -21) * 0.5;
  for (std::size_t c = 1; c < a.records.size(); ++c) {
    EXPECT_NEAR(b.records[c].e1, a.records[c].e1, 1e-6 * a.records[c].e1 + resolution);
    EXPECT_NEAR(b.records[c].e2, a.records[c].e2, 1e-6 * a.records[c].e2 + resolution);
  }
}

TEST(Fixed40, StartsFromTheLatticeExactly) {
  Scene s = problem("problem1.toml");
  s.precision = Precision::Fixed40;
  Fixed40Model m(s);
  const State st = m.state();
  const State lattice = make_lattice(s).state;
  EXPECT_EQ(st.x, lattice.x);
  EXPECT_EQ(st.y, lattice.y);
}

TEST(Fixed40, OverflowIsReportedWithCycleAndPoint) {
  Scene s = problem("problem2.toml");
  s.precision = Precision::Fixed40;
  s.walls.bottom = WallModel::Open;
  s.gravity_y = -4.0;  // the gas falls out of the position scale (|y| < 64)
  const RunSummary r = run_scene(s, 200);
  ASSERT_TRUE(r.failed);
  EXPECT_NE(r.stopped.find("40-bit overflow at cycle"), std::string::npos) << r.stopped;
  EXPECT_NE(r.stopped.find("point"), std::string::npos) << r.stopped;
}

TEST(Fixed40, ValuesBeyondTheirScaleAreRejectedUpFront) {
  Scene s = problem("problem1.toml");
  s.precision = Precision::Fixed40;
  s.velocity_y = -40.0;  // velocities are held as v / 2^5
  EXPECT_THROW(Fixed40Model{s}, InputError);
}

TEST(Fixed40, MirrorAsymmetryIsBoundedAndMeasured) {
  // The machine's multiply keeps the floor of the product, which is not odd
  // (floor(-p) != -floor(p)), so the 40-bit run is not mirror-exact the way
  // the double run is. The asymmetry starts in the last bits and must stay
  // below the ranking quantum (2^-24) while the motion is young, or a tie
  // could be broken differently on the two sides.
  Scene s = problem("problem1.toml");
  s.precision = Precision::Fixed40;
  Fixed40Model m(s);
  std::map<std::pair<Word, Word>, std::size_t> at;
  for (std::size_t i = 0; i < m.x().size(); ++i) at[{m.x()[i], m.y()[i]}] = i;
  std::vector<std::size_t> partner(m.x().size());
  for (std::size_t i = 0; i < m.x().size(); ++i) partner[i] = at.at({-m.x()[i], m.y()[i]});
  double worst_at_20 = 0, worst = 0;
  for (int c = 1; c <= 100; ++c) {
    m.step();
    for (std::size_t i = 0; i < m.x().size(); ++i)
      worst = std::max(worst, std::fabs(std::ldexp(to_fraction(m.x()[i] + m.x()[partner[i]]), 6)));
    if (c == 20) worst_at_20 = worst;
  }
  ::testing::Test::RecordProperty("asymmetry_cycle_20", fmt::format("{:.3g}", worst_at_20));
  ::testing::Test::RecordProperty("asymmetry_cycle_100", fmt::format("{:.3g}", worst));
  EXPECT_LT(worst_at_20, std::ldexp(1.0, -24));
  EXPECT_LT(worst, 1e-4);
}

}  // namespace
}  // namespace maniac::sim
