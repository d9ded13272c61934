// The measures, the overrides, the result lines and the Pareto front.
#include "sim/accuracy/measures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/outputs.hpp"

#include "sim/accuracy/overrides.hpp"
#include "sim/accuracy/report.hpp"
#include "sim/accuracy/result.hpp"

namespace maniac::accuracy {
namespace {

sim::State square(double shift) {
  sim::State s;
  s.resize(64);
  for (int i = 0; i < 64; ++i) {
    s.x[static_cast<std::size_t>(i)] = i % 8 + shift;
    s.y[static_cast<std::size_t>(i)] = i / 8 + shift;
  }
  return s;
}

TEST(Measures, CentreMomentsAndFrontOfALattice) {
  const Functionals f = functionals_of(square(0), 6.0, 2.0, -64.0, 1.0);
  EXPECT_DOUBLE_EQ(f.ratio, 3.0);
  EXPECT_DOUBLE_EQ(f.cx, 3.5);
  EXPECT_DOUBLE_EQ(f.cy, 3.5);
  EXPECT_DOUBLE_EQ(f.sxx, 5.25);  // the variance of 0..7
  EXPECT_DOUBLE_EQ(f.front, 0.0);  // 2 of 64 points lie below the lowest row's y: none
  EXPECT_DOUBLE_EQ(f.energy, -1.0);
  const Functionals g = functionals_of(square(0), 6.0, 2.0, -64.0, 2.0);  // a vessel scaled twice
  EXPECT_DOUBLE_EQ(g.cx, 1.75);
  EXPECT_DOUBLE_EQ(g.sxx, 5.25 / 4);
}

Trajectory shifted_by(double per_cycle, int cycles) {
  Trajectory t;
  for (int c = 0; c <= cycles; ++c) {
    Sample s;
    s.base_cycle = c;
    s.time = c / 16.0;
    const sim::State st = square(per_cycle * c);
    s.f = functionals_of(st, 1.0 + per_cycle * c, 1.0, -64.0, 1.0);
    s.x = st.x;
    s.y = st.y;
    t.samples.push_back(s);
  }
  return t;
}

TEST(Measures, ErrorsAndDivergenceTime) {
  const Trajectory ref = shifted_by(0.0, 40);
  const Trajectory run = shifted_by(0.01, 40);
  const auto e = errors_against(run, ref, {12, 24, 36});
  EXPECT_NEAR(e.at("ratio_12"), 0.12, 1e-12);
  EXPECT_NEAR(e.at("ratio_max"), 0.36, 1e-12);
  EXPECT_NEAR(e.at("centre_24"), 0.24, 1e-12);
  EXPECT_NEAR(e.at("front_36"), 0.36, 1e-12);
  // Positions at fixed flow time: every point 0.01 c off in x and y.
  EXPECT_NEAR(e.at("positions_12"), std::sqrt(2.0) * 0.12, 1e-12);
  EXPECT_NEAR(e.at("positions_36"), std::sqrt(2.0) * 0.36, 1e-12);
  // rms gap = sqrt(2) * 0.01 c passes 0.1 first at c = 8.
  EXPECT_DOUBLE_EQ(e.at("divergence"), 8 / 16.0);
  EXPECT_EQ(errors_against(ref, ref, {12}).at("divergence"), 40 / 16.0);  // never: the end of the run
  Trajectory coarse = run;
  coarse.samples.erase(coarse.samples.begin() + 12);  // a cycle not sampled has no measure
  const auto c = errors_against(coarse, ref, {12, 24});
  EXPECT_EQ(c.count("ratio_12"), 0u);
  EXPECT_EQ(c.count("ratio_max"), 0u);
  EXPECT_EQ(c.count("ratio_24"), 1u);
  Trajectory blind = run;  // no positions kept: no position measure
  for (Sample& s : blind.samples) s.x.clear(), s.y.clear();
  EXPECT_EQ(errors_against(blind, ref, {12}).count("positions_12"), 0u);
}

// The work-precision report draws a measure only for points whose reference
// converged for it (Richardson order at least 1), labels each point with its
// dt, and says which it left out.
TEST(Report, DrawsOnlyWhatAConvergedReferenceMeasures) {
  const auto point = [](const std::string& family, const std::string& label, double dt, double seconds, double order) {
    Result r;
    r.text = {{"family", family}, {"label", label}, {"engine", "native"}, {"precision", "double"}, {"reference", "same"},
              {"reference_rule", family}, {"stopped", ""}};
    r.number = {{"points", 256}, {"dt", dt}, {"steps", 100}, {"seconds", seconds}, {"e_positions_12", 0.01 * dt * 16},
                {"r_positions_12", 1e-5}, {"p_positions_12", 2.0}, {"e_ratio_12", 0.1}, {"r_ratio_12", 0.05}, {"p_ratio_12", order},
                {"e_divergence", 1.0}};
    return r;
  };
  const std::string dir = ::testing::TempDir() + "/maniac-wp-report";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string merged = dir + "/merged.jsonl";
  write_file_atomically(merged, json_line(point("double", "double dt=1/16", 1.0 / 16, 0.02, 0.3)) +
                                    json_line(point("double", "double dt=1/32", 1.0 / 32, 0.04, 0.3)) +
                                    json_line(point("Euclidean ranking (own reference)", "Euclidean dt=1/16", 1.0 / 16, 0.03, 2.5)));
  Outputs outputs({merged});
  check_report_outputs(dir + "/out", outputs);
  write_report(read_file(merged), merged, dir + "/out", "test", outputs);
  outputs.commit();
  const std::string md = read_file(dir + "/out/report.md");
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/wp-rule-positions12.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/wp-rule-ratio12.png"));  // the Euclidean point's reference converged
  EXPECT_NE(md.find("Not drawn (reference not converged): double dt=1/16, double dt=1/32."), std::string::npos) << md;
  EXPECT_NE(md.find("0.1 (n)"), std::string::npos);
  // No point measures E1/E2 at t = 2.25 at all: no diagram.
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/wp-rule-ratio36.png"));
  std::filesystem::remove_all(dir);
}

// The selection panel's references: results written with one reference
// under several rules (before job.cpp dropped the refresh keys modern mode
// ignores) are one row with its count; a reference with other numbers stays a
// row of its own, its scene by file name (not the folder the sweep ran in).
TEST(Report, OneReferenceUnderSeveralRulesIsOneRow) {
  const auto point = [](const std::string& label, const std::string& rule, double d) {
    Result r;
    r.text = {{"family", "50 candidates, every 10 cycles"}, {"label", label}, {"engine", "native"}, {"precision", "double"},
              {"reference", "exact"}, {"reference_rule", rule}, {"stopped", ""}};
    r.number = {{"points", 256}, {"dt", 1.0 / 16}, {"steps", 100}, {"seconds", 0.1}, {"e_positions_12", 0.01},
                {"r_positions_12", d}, {"p_positions_12", 2.0}, {"ref_divergence", 2.875}, {"e_divergence", 1.0}};
    return r;
  };
  const std::string dir = ::testing::TempDir() + "/maniac-wp-refs";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string merged = dir + "/merged.jsonl";
  write_file_atomically(merged, json_line(point("every 10", "p.toml refresh=every 10 modern", 0.00689)) +
                                    json_line(point("moved", "p.toml refresh=moved modern", 0.00689)) +
                                    json_line(point("never", "p.toml modern", 0.00689)) +
                                    json_line(point("other", "/where/the/sweep/ran/p.toml metric=euclidean modern", 0.005)));
  Outputs outputs({merged});
  check_report_outputs(dir + "/out", outputs);
  write_report(read_file(merged), merged, dir + "/out", "test", outputs);
  outputs.commit();
  const std::string md = read_file(dir + "/out/report.md");
  EXPECT_NE(md.find("| `p.toml metric=euclidean modern` |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `p.toml modern`, `p.toml refresh=every 10 modern`, `p.toml refresh=moved modern` (3 rules, one reference: the same "
                    "numbers) |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("| `p.toml refresh=moved modern` |"), std::string::npos) << md;
  std::filesystem::remove_all(dir);
}

TEST(Pareto, KeepsPointsNoOtherBeatsInBothTimeAndError) {
  const std::vector<double> t = {1, 2, 3, 4, 0.5, NAN};
  const std::vector<double> e = {1e-2, 1e-3, 5e-3, 1e-5, 1e-1, 1e-9};
  EXPECT_EQ(pareto_front(t, e), (std::vector<std::size_t>{4, 0, 1, 3}));
}

TEST(Overrides, ApplyInOrderAndAreChecked) {
  const sim::Scene s = load_scene_with("problem1", {"time.dt=0.03125", "neighbours.metric=\"euclidean\"", "force.gravity=[0.0,-0.5]",
                                                   "time.cycles=7"});
  EXPECT_EQ(s.dt, 0.03125);
  EXPECT_EQ(s.metric, sim::Metric::Euclidean);
  EXPECT_EQ(s.gravity_y, -0.5);
  EXPECT_EQ(s.cycles, 7);
  EXPECT_EQ(s.file, sim::resolve_scene_path("problem1"));
  EXPECT_THROW(load_scene_with("problem1", {"time.dt"}), InputError);
  EXPECT_THROW(load_scene_with("problem1", {"time.dt=fast"}), InputError);
  EXPECT_THROW(load_scene_with("problem1", {"time.speed=1"}), InputError);  // the scene reader's own check
  EXPECT_THROW(load_scene_with("problem1", {"time.dt=-1"}), InputError);
}

TEST(ResultLine, RoundTripsAndSortsItsKeys) {
  Result r;
  r.text["label"] = "dt=\"1/16\"\\";
  r.number["seconds"] = 0.1;
  r.number["a"] = 1.0 / 3.0;
  r.number["gap"] = NAN;
  const std::string line = json_line(r);
  EXPECT_EQ(line.substr(0, 5), "{\"a\":");
  const Result back = parse_result_line(line.substr(0, line.size() - 1), {"f", 1, 0});
  EXPECT_EQ(back.get("label"), r.get("label"));
  EXPECT_EQ(back.num("a"), r.num("a"));
  EXPECT_TRUE(std::isnan(back.num("gap")));
  EXPECT_EQ(json_line(back), line);
  EXPECT_EQ(without_timing(back).number.count("seconds"), 0u);
  EXPECT_THROW(parse_result_line("{\"a\" 1}", {"f", 1, 0}), InputError);
}

}  // namespace
}  // namespace maniac::accuracy
