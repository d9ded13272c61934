#include "sim/scene.hpp"

#include <gtest/gtest.h>

#include <string>

#include "emulator/files/home.hpp"
#include "emulator/files/input_error.hpp"
#include "sim/state.hpp"

namespace maniac::sim {
namespace {

// The message of the InputError that reading `text` raises ("" if none).
std::string error_of(const std::string& text) {
  try {
    Scene s = parse_scene(text, "bad.toml");
    make_lattice(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scene, ShippedScenesLoadWith256Points) {
  for (const char* name : {"problem1.toml", "problem2.toml"}) {
    const Scene s = load_scene(home_path(std::string("sim/scenes/") + name));
    EXPECT_EQ(make_lattice(s).state.size(), 256u) << name;
    EXPECT_EQ(s.cycles, 100);
    EXPECT_EQ(s.neighbours, 8);
    EXPECT_EQ(s.candidates, 50);
  }
}

TEST(Scene, UnknownKeyNamesKeyAndLine) {
  const std::string e = error_of("name = \"x\"\n[time]\ndt = 0.1\nstep = 3\n");
  EXPECT_NE(e.find("bad.toml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("time.step"), std::string::npos) << e;
}

TEST(Scene, UnknownSectionIsAnError) {
  const std::string e = error_of("[particles]\nn = 3\n");
  EXPECT_NE(e.find("bad.toml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("particles"), std::string::npos) << e;
}

TEST(Scene, WrongTypeNamesKeyAndLine) {
  const std::string e = error_of("[time]\n\ncycles = \"many\"\n");
  EXPECT_NE(e.find("bad.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("time.cycles"), std::string::npos) << e;
}

TEST(Scene, ImpossibleValuesAreRejected) {
  EXPECT_NE(error_of("[time]\ndt = -1\n").find("time.dt"), std::string::npos);
  EXPECT_NE(error_of("[neighbours]\ncount = 8\ncandidates = 4\n").find("neighbours.candidates"), std::string::npos);
  EXPECT_NE(error_of("[force]\na = 0\n").find("force.a"), std::string::npos);
  EXPECT_NE(error_of("[walls]\nleft = \"periodic\"\n").find("walls.right"), std::string::npos);
  EXPECT_NE(error_of("[walls]\nleft = \"glass\"\n").find("walls.left"), std::string::npos);
  EXPECT_NE(error_of("[gas]\npoints = 300\n").find("256"), std::string::npos);
  EXPECT_NE(error_of("[diagnostics]\nrecord = [\"min_jacobian\"]\n").find("Jacobian"), std::string::npos);
  EXPECT_NE(error_of("[run]\nprecision = \"fixed40\"\n[force]\nalpha = 3\n").find("alpha"), std::string::npos);
}

TEST(Scene, BrokenTomlIsLocated) {
  const std::string e = error_of("[time]\ndt = = 1\n");
  EXPECT_NE(e.find("bad.toml:2"), std::string::npos) << e;
}

TEST(Scene, DefaultsAreTheReportsNumbers) {
  const Scene s = parse_scene("", "empty.toml");
  EXPECT_EQ(s.neighbours, 8);
  EXPECT_EQ(s.candidates, 50);
  EXPECT_EQ(s.alpha, 1.0);
  EXPECT_EQ(s.metric, Metric::Manhattan);
  EXPECT_EQ(s.refresh, Refresh::Never);
  EXPECT_EQ(make_lattice(s).state.size(), 256u);
}

}  // namespace
}  // namespace maniac::sim
