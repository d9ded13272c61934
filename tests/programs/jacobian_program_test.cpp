// The Jacobian program (asm/programs/jacobian.mas) against its native 40-bit
// model (sim/programs/jacobian40): the whole run word for word, each unit of
// the program on the emulator beside the same unit of the model, the fit in
// memory and on the drum, read-around, the tape and the printout.
#include <gtest/gtest.h>

#include <cmath>

#include "emulator/devices.hpp"
#include "emulator/machine.hpp"
#include "emulator/profile.hpp"
#include "sim/geometry.hpp"
#include "sim/jacobian.hpp"
#include "sim/programs/jacobian_program.hpp"

namespace maniac::sim {
namespace {

using namespace jac40;

Scene default_scene() { return load_scene(resolve_scene_path("jacobian")); }

// A machine holding the program, with the header, X and Y in place (what the
// set-up leaves), the force rings cleared, ready to run one unit.
struct Bench {
  JacobianImage img = assemble_jacobian();
  Scene scene = default_scene();
  JacobianLayout layout = jacobian_layout(scene, 3);
  Machine m{find_profile("ias")};
  Jacobian40 model{layout};

  Bench() {
    m.load(img.image);
    m.stop_on_overflow = true;
    for (int i = 0; i < kHeaderWords; ++i) m.memory[img.address("par") + static_cast<std::uint32_t>(i)] = layout.header[static_cast<std::size_t>(i)];
    for (int i = 0; i < layout.points; ++i) {
      m.memory[img.address("xarr") + static_cast<std::uint32_t>(i)] = layout.x[static_cast<std::size_t>(i)];
      m.memory[img.address("yarr") + static_cast<std::uint32_t>(i)] = layout.y[static_cast<std::size_t>(i)];
    }
    for (std::uint32_t i = 0; i < 2 * kRing; ++i) m.memory[img.address("fxr") + i] = 0;
  }
  Word& mem(const std::string& label, std::uint32_t offset = 0) { return m.memory[img.address(label) + offset]; }
  // Run from `from` until control reaches `to`.
  void run(const std::string& from, const std::string& to) {
    m.control = img.slot(from);
    m.instruments.breakpoints.reset();
    m.instruments.breakpoints.set(img.slot(to));
    const Stop st = m.run({1'000'000, 0});
    ASSERT_EQ(st.reason, StopReason::Breakpoint) << describe_stop(m, st);
    ASSERT_EQ(st.slot, img.slot(to));
  }
};

TEST(JacobianProgram, FitsTheWilliamsMemoryAndTheDrum) {
  const JacobianImage img = assemble_jacobian();
  EXPECT_LE(img.williams_words, 1024u);
  // The rings and the group buffer (96 words over the set-up code) end below X.
  EXPECT_LE(img.address("fxr") + 96, img.address("xarr"));
  EXPECT_EQ(img.address("xarr"), 512u);
  EXPECT_EQ(img.address("yarr"), 768u);
  // The set-up code lies under the rings and buffer, not past them.
  EXPECT_LE(img.address("mem_end"), img.address("fxr") + 96);
  const JacobianLayout L = jacobian_layout(default_scene(), 100);
  EXPECT_EQ(L.points, 256);
  EXPECT_LE(L.drum.size(), static_cast<std::size_t>(find_profile("ias").drum_words));
  EXPECT_EQ(L.drum.size() % kBlock, 0u);
}

TEST(JacobianProgram, TapeRoundTrip) {
  const Scene scene = default_scene();
  const JacobianLayout L = jacobian_layout(scene, 7);
  const Tape t = jacobian_tape(L);
  ASSERT_EQ(t.words.size(), static_cast<std::size_t>(kHeaderWords) + L.drum.size() + kMaxPoints + L.points);
  const Tape back = parse_tape("jacobian.tape", format_tape(t));
  EXPECT_EQ(back.words, t.words);
  EXPECT_EQ(t.words[kMinusCycles], -7);
  EXPECT_EQ(t.words[kMinusN], -256);
  // The drum part is the layout's, block for block.
  for (std::size_t i = 0; i < L.drum.size(); ++i) ASSERT_EQ(t.words[kHeaderWords + i], L.drum[i]) << i;
}

// Like for like: the cell stream on the tape is JacobianRun's mesh, cell for
// cell in the sim's order (corners and P0 J0), so a change to the sim's cells
// reaches the program. No cell is larger than a lattice square: a wall cell
// joins a point beside the wall to its image, never a distant one.
TEST(JacobianProgram, TheTapeCarriesTheSimsCells) {
  const Scene scene = default_scene();
  const JacobianRun run(scene);
  const Geometry g = make_geometry(scene);
  const JacobianLayout L = jacobian_layout(scene, 1);
  ASSERT_EQ(static_cast<std::size_t>(L.cells), run.cells().size());
  Word square = 0;
  ASSERT_TRUE(from_scaled(scene.pressure * scene.spacing * scene.spacing, kC, square));
  std::size_t cp = static_cast<std::size_t>(L.cell0);
  Word gw = L.header[kGw0];
  std::size_t ci = 0;
  while (gw != 0) {
    const auto words = static_cast<std::size_t>((gw >> 20) & 07777);
    for (std::size_t k = 0; k + 1 < words; k += 3, ++ci) {
      ASSERT_LT(ci, run.cells().size());
      const Cell& c = run.cells()[ci];
      Word code[4];
      for (int q = 0; q < 4; ++q) code[q] = g.point_of(c.corner[q]) + 256 * g.image_of(c.corner[q]);
      EXPECT_EQ(L.drum[cp + k + 1], (code[0] << 20) + code[1]) << "cell " << ci;
      EXPECT_EQ(L.drum[cp + k + 2], (code[2] << 20) + code[3]) << "cell " << ci;
      Word c0 = 0;
      ASSERT_TRUE(from_scaled(scene.pressure * c.initial_area, kC, c0));
      EXPECT_EQ(L.drum[cp + k], c0) << "cell " << ci;
      EXPECT_LE(L.drum[cp + k], square) << "cell " << ci;
    }
    gw = L.drum[cp + words - 1];
    cp += words;
  }
  EXPECT_EQ(ci, run.cells().size());
}

TEST(JacobianProgram, PrintoutReadsBack) {
  const std::string text = "00000000000001 17777777777777\n00000000000002 00000000000003\n"
                           "00000000000004 00000000000005\n";
  const JacobianPrintout p = parse_jacobian_printout(text, 1);
  ASSERT_EQ(p.e1.size(), 2u);
  EXPECT_EQ(p.e1[0], 1);
  EXPECT_EQ(p.e2[0], -1);
  ASSERT_EQ(p.x.size(), 1u);
  EXPECT_EQ(p.x[0], 4);
  EXPECT_EQ(p.y[0], 5);
  const JacobianPrintout s = parse_jacobian_printout("00000000000001 00000000000002\nT 00000000000011\n", 1);
  EXPECT_EQ(s.stop, 'T');
  EXPECT_EQ(s.stop_cycle, 9);
  EXPECT_EQ(s.e1.size(), 1u);
  EXPECT_THROW(parse_jacobian_printout("12 34\n", 1), std::runtime_error);
}

TEST(JacobianProgram, CornerSubroutineMatchesTheModel) {
  Bench b;
  int images = 0;
  for (std::size_t i = static_cast<std::size_t>(b.layout.cell0); i + 1 < b.layout.drum.size() && i < static_cast<std::size_t>(b.layout.cell0) + 120; ++i) {
    const Word q = b.layout.drum[i] & 07777;  // any 12-bit code in the stream's low fields
    if (q >= 256 * 9 || (q >= 256 && q % 256 >= b.layout.points)) continue;
    if (q < 256 && q >= b.layout.points) continue;
    b.mem("cq") = q;
    // CALL plants the exit; here a breakpoint at the exit order stands for it.
    b.run("corner", "corner_x");
    Word x, y, slot;
    b.model.corner(q, x, y, slot);
    EXPECT_EQ(b.mem("tx"), x) << q;
    EXPECT_EQ(b.mem("ty"), y) << q;
    EXPECT_EQ(b.mem("ts"), slot < 0 ? -1 : static_cast<Word>(b.img.address("fxr")) + slot) << q;
    images += q >= 256;
  }
  EXPECT_GT(images, 0);
}

TEST(JacobianProgram, CellAreaPressureAndForcesMatchTheModel) {
  Bench b;
  std::size_t cp = static_cast<std::size_t>(b.layout.cell0);
  int cells = 0;
  // The first groups: the prominence's rows from its tip up.
  while (cells < 24 && cp < b.layout.drum.size()) {
    const Word gw = cells == 0 ? b.layout.header[kGw0] : b.layout.drum[cp - 1];
    const auto count = static_cast<std::size_t>((gw >> 20) & 07777);
    for (std::size_t k = 0; k + 1 < count; k += 3, ++cells) {
      for (int w = 0; w < 3; ++w) b.mem("cbuf", static_cast<std::uint32_t>(w)) = b.layout.drum[cp + k + static_cast<std::size_t>(w)];
      b.mem("cp") = b.img.address("cbuf");
      b.mem("cend") = b.img.address("cbuf") + 3;
      b.run("cell", "cdone");
      b.model.cell(b.layout.drum[cp + k], b.layout.drum[cp + k + 1], b.layout.drum[cp + k + 2], cells);
      for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(kRing); ++s) {
        ASSERT_EQ(b.mem("fxr", s), b.model.fx_ring()[s]) << "cell " << cells << " slot " << s;
        ASSERT_EQ(b.mem("fxr", kRing + s), b.model.fy_ring()[s]) << "cell " << cells << " slot " << s;
      }
      EXPECT_EQ(b.mem("j2") > 0, true);
    }
    cp += count;
  }
  // Some force has been collected, and the rings are not all zero.
  int nonzero = 0;
  for (Word w : b.model.fx_ring()) nonzero += w != 0;
  EXPECT_GT(nonzero, 0);
}

TEST(JacobianProgram, FinishingAPointMatchesTheModel) {
  for (int phase = 0; phase < 3; ++phase) {
    Bench b;
    const bool first = phase == 0, last = phase == 2;
    // Forces in the rings from a few cells, then finish point 3 (record 12..15).
    std::size_t cp = static_cast<std::size_t>(b.layout.cell0);
    for (int k = 0; k < 6; ++k, cp += 3) {
      for (int w = 0; w < 3; ++w) b.mem("cbuf", static_cast<std::uint32_t>(w)) = b.layout.drum[cp + static_cast<std::size_t>(w)];
      b.mem("cp") = b.img.address("cbuf");
      b.mem("cend") = b.img.address("cbuf") + 3;
      b.run("cell", "cdone");
      b.model.cell(b.layout.drum[cp], b.layout.drum[cp + 1], b.layout.drum[cp + 2], k);
    }
    const int p = 3;
    const std::size_t rec = static_cast<std::size_t>(kRecord * p);
    b.model.drum_words()[rec] = 12345678;  // a moving point: a velocity to kick and drift
    b.model.drum_words()[rec + 1] = -87654321;
    for (int w = 0; w < kRecord; ++w) b.mem("pbuf", static_cast<std::uint32_t>(w)) = b.model.drum_words()[rec + static_cast<std::size_t>(w)];
    b.mem("firstf") = first ? -1 : 0;
    b.mem("lastf") = last ? -1 : 0;
    b.mem("e1") = b.mem("e2") = 0;
    b.mem("fpt") = p;
    b.mem("pp") = b.img.address("pbuf");
    b.mem("pcnt") = -1;
    b.run("point", "pwr");
    b.model.set_phase(first, last);
    b.model.finish_point(p, rec);
    EXPECT_EQ(b.mem("pbuf", 0), b.model.drum()[rec]) << phase;
    EXPECT_EQ(b.mem("pbuf", 1), b.model.drum()[rec + 1]) << phase;
    EXPECT_EQ(b.mem("xarr", p), b.model.x()[static_cast<std::size_t>(p)]) << phase;
    EXPECT_EQ(b.mem("yarr", p), b.model.y()[static_cast<std::size_t>(p)]) << phase;
    EXPECT_EQ(b.mem("e1"), b.model.e1()) << phase;
    EXPECT_EQ(b.mem("e2"), b.model.e2()) << phase;
    EXPECT_EQ(b.mem("fxr", p % kRing), 0) << "the slot is cleared for the next point";
    if (!last) {
      EXPECT_NE(b.mem("xarr", p), b.layout.x[static_cast<std::size_t>(p)]) << "the point moved";
    }
    if (!first) {
      EXPECT_NE(b.mem("e1"), 0);
    }
  }
}

void expect_bit_exact(const std::string& profile, int cycles) {
  const JacobianRunResult r = run_jacobian(default_scene(), profile, cycles);
  const ProgramComparison& c = r.comparison;
  EXPECT_EQ(r.stop.reason, StopReason::Halt) << r.model_stop;
  ASSERT_EQ(c.cycles.size(), static_cast<std::size_t>(cycles));
  for (const CycleComparison& cc : c.cycles) {
    ASSERT_EQ(cc.differing_words, 0u) << "cycle " << cc.cycle;
    EXPECT_EQ(cc.state_words, 6u * 256u);
    EXPECT_GT(cc.machine_time, 0);
    // The 40-bit E against the double method's: close while the mesh holds.
    EXPECT_NEAR(cc.e1_emulated, cc.e1_double, 1e-6 * (1 + std::fabs(cc.e1_double))) << cc.cycle;
    EXPECT_NEAR(cc.e2_emulated, cc.e2_double, 1e-6 * (1 + std::fabs(cc.e2_double))) << cc.cycle;
    EXPECT_LT(cc.max_position_gap, 1e-6) << cc.cycle;
  }
  EXPECT_EQ(c.read_around_failures, 0u);
  // The dump is the model's final positions.
  ASSERT_EQ(r.printout.x.size(), 256u);
  for (int i = 0; i < 256; ++i) {
    ASSERT_EQ(r.printout.x[static_cast<std::size_t>(i)], r.final_x[static_cast<std::size_t>(i)]) << i;
    ASSERT_EQ(r.printout.y[static_cast<std::size_t>(i)], r.final_y[static_cast<std::size_t>(i)]) << i;
  }
  EXPECT_TRUE(r.model_stop.empty()) << r.model_stop;
}

TEST(JacobianProgram, BitExactUnderTheIasProfile) { expect_bit_exact("ias", 30); }
TEST(JacobianProgram, BitExactUnderTheManiacProfile) { expect_bit_exact("maniac", 20); }

TEST(JacobianProgram, TanglingStopsProgramAndModelAtTheSameCycle) {
  Scene s = default_scene();
  const JacobianRunResult r = run_jacobian(s, "ias", 100);  // the default mesh gives way at cycle 72
  EXPECT_EQ(r.stop.reason, StopReason::Halt);
  ASSERT_NE(r.printout.stop, 0) << "the program printed no stop line";
  EXPECT_FALSE(r.model_stop.empty());
  EXPECT_EQ(r.printout.stop_cycle, r.model_stop_cycle);
  EXPECT_EQ(r.comparison.cycles.size(), static_cast<std::size_t>(r.printout.stop_cycle - 1));
  for (const CycleComparison& cc : r.comparison.cycles) ASSERT_EQ(cc.differing_words, 0u) << cc.cycle;
  EXPECT_EQ(r.comparison.read_around_failures, 0u);
}

TEST(JacobianProgram, RefusesScenesItCannotRun) {
  Scene s = default_scene();
  s.gamma = 1.4;
  EXPECT_THROW(jacobian_layout(s, 10), InputError);
  s = default_scene();
  s.walls.left = s.walls.right = WallModel::Periodic;
  EXPECT_THROW(jacobian_layout(s, 10), InputError);
}

}  // namespace
}  // namespace maniac::sim
