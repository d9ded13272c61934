// Each program's picture frame (sim/programs/picture_frame.hpp) from its scene:
// the region, the sides as the scene declares them, the outline where the gas has one.
#include "sim/programs/picture_frame.hpp"

#include <gtest/gtest.h>

#include "sim/programs/program.hpp"

namespace maniac::sim {
namespace {

TEST(PictureFrame, TheNeighbourVesselWithItsSurfaceAndProminence) {
  const Scene s = load_scene(resolve_scene_path("problem1"));
  const PictureFrame f = program_for(s).frame(s);
  EXPECT_EQ(f.left, -8);
  EXPECT_EQ(f.bottom, -17.5);
  ASSERT_EQ(f.outline.size(), 7u);                  // the lid's corners, the surface, the triangle's three corners
  EXPECT_EQ(f.outline[3][1], -0.5 - 5.0);           // the apex, below the surface by the prominence's height
  EXPECT_TRUE(f.by_speed);
  EXPECT_EQ(f.key().rfind("sides: all four mirror (solid line); grey dashes: the gas at cycle 0", 0), 0u) << f.key();
}

// A side the scene declares open is said so, the rest grouped.
TEST(PictureFrame, SidesAsTheSceneDeclaresThem) {
  const Scene s = load_scene(resolve_scene_path("problem1"), {"walls.bottom=open", "walls.top=reflect"});
  EXPECT_EQ(vessel_frame(s).key().substr(0, vessel_frame(s).key().find(';')),
            "sides: left and right mirror (solid line), bottom open (dashed: no wall), top reflecting (solid line)");
}

// A lattice filling a periodic vessel has no surface to outline.
TEST(PictureFrame, NoOutlineWhereTheGasFillsTheVessel) {
  const Scene s = load_scene(resolve_scene_path("stress-lattice"));
  const PictureFrame f = vessel_frame(s);
  EXPECT_TRUE(f.outline.empty());
  EXPECT_EQ(f.key().find("dashes"), std::string::npos) << f.key();
  EXPECT_NE(f.key().find("all four periodic"), std::string::npos) << f.key();
}

// The Metropolis disks: their periodic unit box, to scale, one colour.
TEST(PictureFrame, TheMetropolisBox) {
  const Scene s = load_scene(resolve_scene_path("metropolis"));
  const PictureFrame f = program_for(s).frame(s);
  EXPECT_EQ(f.units, "box lengths");
  EXPECT_EQ(f.sides.left, WallModel::Periodic);
  EXPECT_EQ(f.sides.bottom, WallModel::Periodic);
  EXPECT_DOUBLE_EQ(f.radius, s.metropolis.d0() / 2);
  EXPECT_FALSE(f.by_speed);
  EXPECT_EQ(f.key().find("speed"), std::string::npos) << f.key();
}

}  // namespace
}  // namespace maniac::sim
