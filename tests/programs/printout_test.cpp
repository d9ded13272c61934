// `maniac printout`'s decoder on real runs: each historical program's
// printout read by the .printout lines of its own source gives the cycles and
// the energies the comparison with its native 40-bit model has (which reads
// the printed words by the model's scales, sim/fixed40.hpp and
// sim/programs/jacobian40.hpp), and is near the double reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "emulator/files/home.hpp"
#include "emulator/printout.hpp"
#include "sim/programs/program.hpp"
#include "sim/scene.hpp"

namespace maniac::sim {
namespace {

struct Printed {
  std::string text;
  ProgramRun run;
  AssembledProgram program;
};

// The program's tape for `cycles` run on the machine to its halt, and the same run beside its models.
Printed run_printed(const std::string& name, const std::string& scene_name, int cycles) {
  const HistoricalProgram& p = historical_program(name);
  const Scene scene = load_scene(home_path("sim/scenes/" + scene_name + ".toml"));
  Printed out;
  out.program = assemble_program(p.info().source);
  std::string note;
  const Profile profile = program_profile("maniac", 16384, &note);
  const auto m = program_machine(out.program, profile, p.tape(scene, cycles, 0));
  const Stop stop = m->run({});
  EXPECT_EQ(stop.reason, StopReason::Halt) << name;
  out.text = m->printer.output;
  RunOptions ro;
  ro.cycles = cycles;
  out.run = p.run(scene, "maniac", ro);
  return out;
}

void expect_cycles_match(const Printed& p, const DecodedPrintout& d, double double_tolerance) {
  ASSERT_GE(d.cycle_shape, 0);
  const PrintoutShape& shape = d.shapes[static_cast<std::size_t>(d.cycle_shape)];
  ASSERT_EQ(shape.fields.size(), 2u);
  EXPECT_EQ(shape.fields[0].name, "E1");
  EXPECT_EQ(shape.fields[1].name, "E2");
  const auto& cycles = p.run.comparison.cycles;
  ASSERT_FALSE(cycles.empty());
  for (const CycleComparison& c : cycles) EXPECT_EQ(c.differing_words, 0u) << "cycle " << c.cycle;
  // Every cycle the comparison has, printed once, at its cycle number.
  std::size_t matched = 0;
  for (const CycleComparison& c : cycles) {
    const auto it = std::find_if(d.cycles.begin(), d.cycles.end(), [&](const DecodedPrintout::Cycle& x) { return x.cycle == c.cycle; });
    if (it == d.cycles.end()) continue;
    ++matched;
    EXPECT_EQ(it->row.values[0], c.e1_emulated) << "cycle " << c.cycle;  // exactly: the same word at the same scale
    EXPECT_EQ(it->row.values[1], c.e2_emulated) << "cycle " << c.cycle;
    EXPECT_NEAR(it->row.values[0], c.e1_double, double_tolerance * std::max(1.0, std::fabs(c.e1_double))) << "cycle " << c.cycle;
    EXPECT_NEAR(it->row.values[1], c.e2_double, double_tolerance * std::max(1.0, std::fabs(c.e2_double))) << "cycle " << c.cycle;
  }
  EXPECT_EQ(matched, d.cycles.size());
  EXPECT_GE(matched + 1, cycles.size());
}

TEST(Printout, TheNeighbourProgramsPrintoutReadsAsItsModel) {
  const Printed p = run_printed("neighbour", "problem1", 3);
  const DecodedPrintout d = decode_printout(p.program.image.printout, p.text, "neighbour run");
  ASSERT_EQ(d.cycles.size(), 4u);  // cycles 0-3
  EXPECT_EQ(d.cycles.front().cycle, 0);
  expect_cycles_match(p, d, 1e-3);
  // The final dump: a point a row, at the positions' scale (inside the vessel).
  ASSERT_EQ(d.dumps.size(), 1u);
  EXPECT_EQ(d.dumps[0].after_cycle, 3);
  EXPECT_EQ(d.dumps[0].rows.size(), 256u);
  for (const auto& row : d.dumps[0].rows) {
    EXPECT_LT(std::fabs(row.values[0]), 8.01);
    EXPECT_LT(std::fabs(row.values[1]), 17.6);
  }
  EXPECT_TRUE(d.stops.empty());
}

TEST(Printout, TheTightProgramsPrintoutReadsAsItsModel) {
  const Printed p = run_printed("neighbour-tight", "problem1", 3);
  const DecodedPrintout d = decode_printout(p.program.image.printout, p.text, "tight run");
  EXPECT_EQ(d.cycles.front().cycle, 0);
  // Its reading of the method differs from the double reference's (ProgramInfo::reading): a few per cent apart.
  EXPECT_FALSE(historical_program("neighbour-tight").info().reading.empty());
  expect_cycles_match(p, d, 0.05);
  ASSERT_EQ(d.dumps.size(), 1u);
  EXPECT_EQ(d.dumps[0].rows.size(), 256u);
}

TEST(Printout, TheJacobianProgramsPrintoutReadsAsItsModel) {
  const Printed p = run_printed("jacobian", "jacobian", 4);
  // The program does not mark its final dump: without the count every line is a cycle's and the dump's lines are misread,
  // so the decoder is told the points, as `maniac printout --points N` is.
  const std::size_t lines = static_cast<std::size_t>(std::count(p.text.begin(), p.text.end(), '\n'));
  const DecodedPrintout all = decode_printout(p.program.image.printout, p.text, "jacobian run");
  ASSERT_EQ(all.cycles.size(), lines);
  const int n = static_cast<int>(lines) - 4;  // 4 cycle lines (cycles 1-4), then a line a point
  const DecodedPrintout d = decode_printout(p.program.image.printout, p.text, "jacobian run", n);
  ASSERT_EQ(d.cycles.size(), 4u);
  EXPECT_EQ(d.cycles.front().cycle, 1);
  expect_cycles_match(p, d, 1e-3);
  ASSERT_EQ(d.dumps.size(), 1u);
  EXPECT_EQ(d.dumps[0].rows.size(), static_cast<std::size_t>(n));
  EXPECT_TRUE(d.stops.empty());
}

TEST(Printout, TheJacobianProgramsStopLineReadsAsTheCycleItTangledAt) {
  const Printed p = run_printed("jacobian", "jacobian", 100);
  const DecodedPrintout d = decode_printout(p.program.image.printout, p.text, "jacobian run");
  ASSERT_EQ(d.stops.size(), 1u);
  const PrintoutShape& s = d.shapes[d.stops[0].shape];
  EXPECT_EQ(s.tag, "T");
  ASSERT_FALSE(p.run.ended.empty());
  // The mesh tangles during the cycle after the last printed one.
  ASSERT_FALSE(d.cycles.empty());
  EXPECT_EQ(d.stops[0].row.values[0], d.cycles.back().cycle + 1);
  EXPECT_TRUE(d.dumps.empty());
}

}  // namespace
}  // namespace maniac::sim
