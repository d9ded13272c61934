// `maniac native` and `maniac precision` as a user runs them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "emulator/files/atomic_file.hpp"
#include "emulator/cli.hpp"
#include "sim/cell_list.hpp"
#include "sim/scene.hpp"
#include "tests/sim/in_process.hpp"

namespace maniac {
namespace {

int run(const std::vector<std::string>& args) { return testing::run_in_process(args, {register_sim_commands}); }

int lines_of(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(Cli, NativeWritesCsvAndJsonLines) {
  const auto dir = std::filesystem::temp_directory_path() / "maniac_sim_cli_test";
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "p1.csv").string(), jsonl = (dir / "p1.jsonl").string();
  ASSERT_EQ(run({"native", "--scene", "problem1", "--cycles", "5", "--csv", csv, "--jsonl", jsonl, "--quiet"}), 0);
  EXPECT_EQ(lines_of(csv), 7);    // header + cycles 0..5
  EXPECT_EQ(lines_of(jsonl), 6);  // cycles 0..5
  const std::string text = read_file(csv);
  EXPECT_EQ(text.rfind("cycle,t,E1,E2,E1/E2,", 0), 0u) << text;
  EXPECT_NE(read_file(jsonl).find("\"misses\":"), std::string::npos);
  ASSERT_EQ(run({"native", "--scene", "problem1", "--precision", "fixed40", "--cycles", "3", "--csv", csv, "--quiet"}), 0);
  EXPECT_EQ(lines_of(csv), 5);
  ASSERT_EQ(run({"native", "--scene", "jacobian", "--cycles", "3", "--csv", csv, "--quiet"}), 0);
  EXPECT_NE(read_file(csv).find("Jmin"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Cli, BadSceneExitsWithOne) {
  const auto path = (std::filesystem::temp_directory_path() / "maniac_bad_scene.toml").string();
  write_file_atomically(path, "[time]\ndt = 0.1\nsteps = 3\n");
  EXPECT_EQ(run({"native", "--scene", path, "--quiet"}), 1);
  EXPECT_EQ(run({"native", "--scene", "/no/such/scene.toml", "--quiet"}), 1);
  std::filesystem::remove(path);
}

// --set: the run is the scene's with the key changed; a checkpoint keeps the
// change, so the resumed run needs no --set; a bad --set writes nothing.
TEST(Cli, SetIsTheRunsAndTheCheckpointKeepsIt) {
  const auto dir = std::filesystem::temp_directory_path() / "maniac_sim_cli_set";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string whole = (dir / "whole.csv").string(), resumed = (dir / "resumed.csv").string(), state = (dir / "s.native").string();
  const std::string plain = (dir / "plain.csv").string();
  ASSERT_EQ(run({"native", "--scene", "problem1", "--set", "time.dt=0.03125", "--cycles", "6", "--csv", whole, "--quiet"}), 0);
  ASSERT_EQ(run({"native", "--scene", "problem1", "--cycles", "6", "--csv", plain, "--quiet"}), 0);
  EXPECT_NE(read_file(whole), read_file(plain));
  EXPECT_NE(read_file(whole).find("\n6,0.1875,"), std::string::npos);  // t = 6 x 1/32
  ASSERT_EQ(run({"native", "--scene", "problem1", "--set", "time.dt=0.03125", "--cycles", "3", "--save-state", state, "--quiet"}), 0);
  ASSERT_EQ(run({"native", "--resume", state, "--cycles", "6", "--csv", resumed, "--quiet"}), 0);
  const std::string w = read_file(whole), r = read_file(resumed);
  EXPECT_EQ(w.substr(w.find("\n6,")), r.substr(r.find("\n6,")));
  EXPECT_NE(run({"native", "--resume", state, "--set", "time.dt=0.0625", "--quiet"}), 0);  // a usage error: the checkpoint keeps the scene
  const std::string none = (dir / "none.csv").string();
  EXPECT_EQ(run({"native", "--scene", "problem1", "--set", "walls.kind=open", "--csv", none, "--quiet"}), 1);
  EXPECT_EQ(run({"native", "--scene", "problem1", "--set", "time.dt=0", "--csv", none, "--quiet"}), 1);
  EXPECT_FALSE(std::filesystem::exists(none));
  std::filesystem::remove_all(dir);
}

TEST(Cli, JacobianPrecisionOverrideIsALocatedError) {
  EXPECT_EQ(run({"native", "--scene", "jacobian", "--precision", "fixed40", "--quiet"}), 1);
}

TEST(Cli, PrecisionComparisonRuns) { EXPECT_EQ(run({"precision", "--scene", "problem1", "--cycles", "2"}), 0); }

}  // namespace

namespace sim {
namespace {
TEST(CellList, ThreadsGiveTheSameLists) {
  // Enough points that the search really splits over two threads.
  Scene s = parse_scene("[vessel]\nleft = -64.0\nright = 64.0\nbottom = -64.0\ntop = 64.0\n[gas]\nsurface = -64.0\ntop = 64.0\n"
                        "prominence_height = 0.0\npoints = 0\n",
                        "threads.toml");
  State st = make_lattice(s).state;
  for (std::size_t i = 0; i < st.size(); ++i) st.x[i] += 0.01 * std::sin(0.37 * static_cast<double>(i));
  const Geometry g = make_geometry(s);
  SiteLists one, two;
  nearest_by_cell_list(g, st, 8, one, 1, 4.0);
  nearest_by_cell_list(g, st, 8, two, 2, 4.0);
  EXPECT_EQ(st.size(), 16384u);
  EXPECT_EQ(one.sites, two.sites);
}
}  // namespace
}  // namespace sim
}  // namespace maniac
