// Snapshots as a user gets them: `maniac native`, `maniac compare` and
// `maniac reproduce --snapshots DIR`, the files read back by a small reader
// of our own (the VTK XML PolyData and PVD forms, the CSV), and the numbers
// checked against the runs' states.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "emulator/files/atomic_file.hpp"
#include "emulator/cli.hpp"
#include "sim/programs/program.hpp"
#include "sim/scene.hpp"
#include "sim/simulation.hpp"
#include "tests/sim/in_process.hpp"

namespace maniac {
namespace {

namespace fs = std::filesystem;

int run(const std::vector<std::string>& args) {
  return testing::run_in_process(args, {register_sim_commands, register_program_commands, register_report_commands});
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  return d;
}

// The numbers between <DataArray ... Name="NAME" ...> and </DataArray>.
std::vector<double> data_array(const std::string& xml, const std::string& name) {
  const std::size_t at = xml.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const std::size_t open = xml.find('>', at), close = xml.find("</DataArray>", at);
  std::vector<double> out;
  const std::string body = xml.substr(open + 1, close - open - 1);
  const char* p = body.c_str();
  for (char* end = nullptr;; p = end) {
    const double v = std::strtod(p, &end);
    if (end == p) break;
    out.push_back(v);
  }
  return out;
}

struct Vtp {
  int points = 0, verts = 0;
  std::vector<double> x, y, vx, vy;
};
Vtp read_vtp(const std::string& path) {
  const std::string xml = read_file(path);
  Vtp v;
  std::smatch m;
  if (std::regex_search(xml, m, std::regex("NumberOfPoints=\"(\\d+)\" NumberOfVerts=\"(\\d+)\"")))
    v.points = std::stoi(m[1]), v.verts = std::stoi(m[2]);
  const std::vector<double> pos = data_array(xml, "position"), vel = data_array(xml, "velocity");
  for (std::size_t i = 0; i + 2 < pos.size(); i += 3) v.x.push_back(pos[i]), v.y.push_back(pos[i + 1]);
  for (std::size_t i = 0; i + 2 < vel.size(); i += 3) v.vx.push_back(vel[i]), v.vy.push_back(vel[i + 1]);
  EXPECT_EQ(data_array(xml, "offsets").size(), static_cast<std::size_t>(v.verts));
  return v;
}

// The collection's (timestep, file) entries.
std::vector<std::pair<double, std::string>> read_pvd(const std::string& path) {
  const std::string xml = read_file(path);
  std::vector<std::pair<double, std::string>> out;
  const std::regex entry("<DataSet timestep=\"([^\"]+)\" group=\"\" part=\"0\" file=\"([^\"]+)\"/>");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), entry); it != std::sregex_iterator(); ++it)
    out.emplace_back(std::stod((*it)[1]), (*it)[2]);
  return out;
}

void expect_state(const Vtp& v, const sim::State& s, const std::string& what) {
  ASSERT_EQ(v.points, static_cast<int>(s.size())) << what;
  ASSERT_EQ(v.x.size(), s.size()) << what;
  for (std::size_t i = 0; i < s.size(); ++i) {
    ASSERT_EQ(v.x[i], s.x[i]) << what << " point " << i;
    ASSERT_EQ(v.y[i], s.y[i]) << what << " point " << i;
    ASSERT_EQ(v.vx[i], s.vx[i]) << what << " point " << i;
    ASSERT_EQ(v.vy[i], s.vy[i]) << what << " point " << i;
  }
}

// Every .vtp in the folder of series NAME is in its collection once, and every entry is a file there.
void expect_collection_complete(const fs::path& dir, const std::string& name, const std::vector<int>& cycles, double dt) {
  const auto entries = read_pvd((dir / (name + ".pvd")).string());
  ASSERT_EQ(entries.size(), cycles.size()) << name;
  for (std::size_t k = 0; k < cycles.size(); ++k) {
    EXPECT_EQ(entries[k].first, cycles[k] * dt) << name;
    EXPECT_TRUE(fs::is_regular_file(dir / entries[k].second)) << entries[k].second;
  }
  int on_disk = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".vtp" && e.path().filename().string().rfind(name + "_", 0) == 0) {
      ++on_disk;
      const std::string file = e.path().filename().string();
      EXPECT_TRUE(std::any_of(entries.begin(), entries.end(), [&](const auto& p) { return p.second == file; })) << file << " not listed";
    }
  EXPECT_EQ(on_disk, static_cast<int>(cycles.size()));
}

TEST(Snapshots, NativeFilesHoldTheRunsState) {
  const fs::path dir = fresh_dir("maniac_snapshots_native");
  ASSERT_EQ(run({"native", "--scene", "problem1", "--set", "time.cycles=7", "--snapshots", dir.string(), "--snapshot-every", "3", "-q"}), 0);
  // The run again, in process: its state at cycles 0, 3, 6 and the last, 7.
  const sim::Scene scene = sim::load_scene(sim::resolve_scene_path("problem1"), {"time.cycles=7"});
  auto simulation = sim::make_simulation(scene);
  std::map<int, sim::State> states{{0, simulation->state()}};
  for (int c = 1; c <= 7; ++c) {
    simulation->step();
    states[c] = simulation->state();
  }
  for (int c : {0, 3, 6, 7}) expect_state(read_vtp((dir / fmt::format("problem1_{:06}.vtp", c)).string()), states[c], fmt::format("cycle {}", c));
  EXPECT_FALSE(fs::exists(dir / "problem1_000001.vtp"));
  expect_collection_complete(dir, "problem1", {0, 3, 6, 7}, scene.dt);
  // The CSV: a header, then every point of every snapshot, as exact as the VTK files.
  const std::string csv = read_file((dir / "problem1.csv").string());
  EXPECT_EQ(csv.rfind("cycle,time,point,x,y,vx,vy\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4 * 256);
  const std::string row = fmt::format("\n7,{},255,{},{},{},{}\n", 7 * scene.dt, states[7].x[255], states[7].y[255], states[7].vx[255], states[7].vy[255]);
  EXPECT_NE(csv.find(row), std::string::npos) << row;
  fs::remove_all(dir);
}

TEST(Snapshots, AnUnwritableFolderStopsBeforeTheRun) {
  const fs::path file = fs::temp_directory_path() / "maniac_snapshots_a_file";
  write_file_atomically(file.string(), "x");
  EXPECT_EQ(run({"native", "--scene", "problem1", "--cycles", "2", "--snapshots", file.string(), "-q"}), 1);
  EXPECT_EQ(run({"native", "--scene", "problem1", "--cycles", "2", "--snapshots", (file / "sub").string(), "-q"}), 1);
  fs::remove(file);
}

TEST(Snapshots, CompareWritesTheMachinesPoints) {
  // The emulated run's points, decoded from the machine through the program
  // interface, equal the native 40-bit model's state at the same cycle (the
  // words match, and both convert at the program's scales).
  const fs::path dir = fresh_dir("maniac_snapshots_compare");
  ASSERT_EQ(run({"compare", "--scene", "problem1", "--set", "time.cycles=4", "--profile", "ias", "--snapshots", dir.string(), "--snapshot-every",
                 "2", "-q"}),
            0);
  const sim::Scene scene = sim::load_scene(sim::resolve_scene_path("problem1"), {"time.cycles=4", "run.precision=fixed40"});
  auto model = sim::make_simulation(scene);
  std::map<int, sim::State> states{{0, model->state()}};
  for (int c = 1; c <= 4; ++c) {
    model->step();
    states[c] = model->state();
  }
  const std::string name = "problem1-" + sim::program_for(scene).info().name + "-ias";
  for (int c : {0, 2, 4}) {
    const Vtp v = read_vtp((dir / fmt::format("{}_{:06}.vtp", name, c)).string());
    ASSERT_EQ(v.x.size(), states[c].size());
    for (std::size_t i = 0; i < v.x.size(); ++i) {
      ASSERT_EQ(v.x[i], states[c].x[i]) << "cycle " << c << " point " << i;
      ASSERT_EQ(v.y[i], states[c].y[i]) << "cycle " << c << " point " << i;
      ASSERT_EQ(v.vx[i], states[c].vx[i]) << "cycle " << c << " point " << i;
      ASSERT_EQ(v.vy[i], states[c].vy[i]) << "cycle " << c << " point " << i;
    }
  }
  expect_collection_complete(dir, name, {0, 2, 4}, scene.dt);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace maniac
