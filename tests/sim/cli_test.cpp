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

namespace maniac {
namespace {

// Runs `maniac <args>` in-process; returns the exit code.
int run(std::vector<std::string> args) {
  CLI::App app{"maniac"};
  app.require_subcommand(1);
  register_sim_commands(app);
  std::vector<const char*> argv{"maniac"};
  for (const auto& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code();
  }
  return 0;
}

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
