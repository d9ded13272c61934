// The gas pictures (sim/report/gas.cpp) in their programs' frames
// (sim/programs/picture_frame.hpp), read back pixel by pixel: the Metropolis
// disks in their own periodic box, to scale and in one colour; a side the
// scene declares open drawn apart from a wall; a million-point vessel drawn
// light enough to read, its panels' labels kept apart.
#include "sim/report/gas.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "sim/programs/metropolis40.hpp"
#include "sim/programs/program.hpp"
#include "sim/report/canvas.hpp"
#include "tests/report/png_pixels.hpp"
#include "sim/simulation.hpp"

namespace maniac::report {
namespace {

using sim::PictureFrame;
using sim::Scene;
using sim::WallModel;

bool near(Colour a, Colour b, double by = 0.04) { return std::fabs(a.r - b.r) < by && std::fabs(a.g - b.g) < by && std::fabs(a.b - b.b) < by; }
bool dark(Colour c, double below = 0.3) { return c.r < below && c.g < below && c.b < below; }
double luminance(Colour c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

std::vector<Snapshot> start_of(const Scene& scene) { return {{0, sim::make_simulation(scene)->state(), ""}}; }

// The Metropolis program's picture: its unit box, the 224 disks of its
// starting lattice drawn to their diameter (covering 224 pi d0^2 / 4 = 0.687
// of the box), in one colour, with no speed scale (the disks carry no velocity).
TEST(GasPicture, TheMetropolisDisksInTheirOwnBoxToScale) {
  const Scene scene = sim::load_scene(sim::resolve_scene_path("metropolis"));
  const PictureFrame f = sim::program_for(scene).frame(scene);
  EXPECT_EQ(f.left, 0);
  EXPECT_EQ(f.right, 1);
  EXPECT_TRUE(f.outline.empty());  // no surface, no prominence: the neighbour scene's outline is not theirs
  EXPECT_FALSE(f.by_speed);
  const sim::met40::Layout lay = sim::met40::layout(scene, 1);
  Snapshot s;
  s.state.resize(static_cast<std::size_t>(lay.disks));
  for (std::size_t i = 0; i < s.state.size(); ++i) s.state.x[i] = sim::met40::box(lay.x[i]), s.state.y[i] = sim::met40::box(lay.y[i]);
  const GasPicture g = render_gas(scene, f, {}, {s}, "t");
  const Pixels px(g.png);
  ASSERT_TRUE(px.decoded());
  const double box_pixels = std::pow(220.0, 2);  // the smallest panel gas.cpp draws (11 px a spacing would be 154)
  // The disks' colour, their outlines and anti-aliased edges included (blue over red; the text and the sides are grey).
  const double covered = px.count([](Colour c) { return c.b > c.r + 0.15; }) / box_pixels;
  const double d0 = scene.metropolis.d0();
  EXPECT_NEAR(covered, lay.disks * M_PI * d0 * d0 / 4, 0.06);
  EXPECT_EQ(px.count([](Colour c) { return near(c, ramp(1)) || near(c, ramp(0.5)); }), 0);  // no speed scale, no speed colours
  EXPECT_NE(gas_key(f).find("all four periodic"), std::string::npos);
  EXPECT_EQ(gas_key(f).find("speed"), std::string::npos);
}

// The row with the most dark pixels below the middle: the bottom side drawn solid.
int bottom_wall_row(const Pixels& px) {
  int best = -1, most = 0;
  for (int y = px.height() / 2; y < px.height(); ++y) {
    int n = 0;
    for (int x = 0; x < px.width(); ++x) n += dark(px.at(x, y));
    if (n >= most) most = n, best = y;
  }
  return best;
}

int dark_in_row(const Pixels& px, int y) {
  int n = 0;
  for (int x = 0; x < px.width(); ++x) n += dark(px.at(x, y));
  return n;
}

// Problem 1 with its floor opened: the bottom is drawn dashed and light, not
// as the solid wall the same scene draws with a mirror floor; the caption says so.
TEST(GasPicture, AnOpenSideIsNotDrawnAsAWall) {
  const Scene walled = sim::load_scene(sim::resolve_scene_path("problem1"));
  const Scene open = sim::load_scene(sim::resolve_scene_path("problem1"), {"walls.bottom=open"});
  const Pixels w(render_gas(walled, sim::vessel_frame(walled), {}, start_of(walled), "t").png);
  const Pixels o(render_gas(open, sim::vessel_frame(open), {}, start_of(open), "t").png);
  ASSERT_TRUE(w.decoded() && o.decoded());
  const int row = bottom_wall_row(w);
  const int solid = dark_in_row(w, row) + dark_in_row(w, row + 1);
  EXPECT_GT(solid, 150);  // the panel's width, twice
  EXPECT_LT(dark_in_row(o, row) + dark_in_row(o, row + 1), solid / 10);
  // Dashed: along the open side, light gaps between grey dashes.
  int grey = 0, light = 0;
  for (int x = 0; x < o.width(); ++x) {
    const double l = luminance(o.at(x, row));
    grey += l > 0.3 && l < 0.7;
    light += l > 0.95;
  }
  EXPECT_GT(grey, 40);
  EXPECT_GT(light, 40);
  EXPECT_NE(gas_key(sim::vessel_frame(open)).find("bottom open (dashed: no wall)"), std::string::npos);
  EXPECT_NE(gas_key(sim::vessel_frame(walled)).find("all four mirror"), std::string::npos);
}

// A vessel scaled 48 times (problem 1's shapes, its 16 x 15 lattice as 768 x
// 720 points, 552,960 in all): the points are finer than a pixel. The gas is
// drawn light enough to read (not a block of black outlines), and the labels
// under neighbouring panels do not run into the gap between them.
TEST(GasPicture, AFinePointVesselIsLegible) {
  const double s = 48;
  const Scene scene = sim::load_scene(sim::resolve_scene_path("problem1"),
                                      {"vessel.left=-384.0", "vessel.right=384.0", "vessel.bottom=-840.0", "vessel.top=696.0", "gas.surface=-24.0",
                                       "gas.top=696.0", "gas.prominence_base=336.0", "gas.prominence_height=240.0", "gas.points=0"});
  Snapshot snap;
  for (double x = scene.left + 0.5; x < scene.right; x += 1)
    for (double y = scene.surface + 0.5; y < scene.gas_top; y += 1) snap.state.x.push_back(x), snap.state.y.push_back(y);
  snap.state.vx.assign(snap.state.size(), 0.0), snap.state.vy = snap.state.vx;
  snap.state.vx[0] = 1;  // a speed scale with a top
  ASSERT_EQ(snap.state.size(), static_cast<std::size_t>(16 * 15 * s * s));
  const PictureFrame f = sim::vessel_frame(scene);
  const Pixels px(render_gas(scene, f, {}, {snap, snap, snap}, "t").png);
  ASSERT_TRUE(px.decoded());
  // The gas: rows of the panels' upper part (all lattice), left of the speed scale.
  double sum = 0;
  int n = 0, black = 0;
  const int bottom = bottom_wall_row(px);
  for (int y = 62 + 20; y < 62 + 200; ++y)
    for (int x = 0; x < px.width() - 110; ++x) {
      const Colour c = px.at(x, y);
      if (near(c, {1, 1, 1}, 0.02)) continue;  // the margins
      sum += luminance(c), ++n, black += dark(c, 0.15);
    }
  ASSERT_GT(n, 0);
  EXPECT_GT(sum / n, 0.2);  // the ramp's dark end drawn at full strength is 0.08; black outlines less
  EXPECT_LT(black, n / 20);
  // The gaps between panels: columns where the bottom wall is light between two dark runs.
  std::vector<int> gap;
  bool seen_wall = false;
  for (int x = 0; x < px.width(); ++x) {
    const bool d = dark(px.at(x, bottom));
    if (d) seen_wall = true;
    else if (seen_wall) gap.push_back(x);
  }
  // Keep the columns of the first gap alone (the run right after the first wall).
  std::vector<int> first;
  for (std::size_t i = 0; i < gap.size() && (first.empty() || gap[i] == first.back() + 1); ++i) first.push_back(gap[i]);
  ASSERT_GE(first.size(), 10u);
  ASSERT_LT(first.size(), 30u);
  int inked = 0;
  for (int y = bottom + 2; y < bottom + 18; ++y)
    for (int x : first) inked += luminance(px.at(x, y)) < 0.6;
  EXPECT_EQ(inked, 0) << "a tick label reaches into the gap between panels";
  EXPECT_NE(gas_key(f).find("finer than a pixel"), std::string::npos);
}

}  // namespace
}  // namespace maniac::report
