// The Metropolis program (asm/programs/metropolis.mas) against its native
// 40-bit model and the double reference (sim/programs/metropolis40), and the
// scene's [metropolis] table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "emulator/files/input_error.hpp"
#include "emulator/profile.hpp"
#include "emulator/run_report.hpp"
#include "sim/programs/metropolis40.hpp"
#include "sim/programs/program.hpp"

namespace maniac::sim {
namespace {

using namespace met40;

Scene paper_scene() { return load_scene(resolve_scene_path("metropolis")); }

// The paper's case, shortened: `cycles` cycles, the sums printed every `every`.
Scene short_scene(int cycles, int every) {
  Scene s = paper_scene();
  s.cycles = cycles;
  s.metropolis.print_every = every;
  return s;
}

std::string error_of(const std::string& text) {
  try {
    const Scene s = parse_scene(text, "bad.toml");
    historical_program("metropolis").check(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MetropolisProgram, AssemblesAndFitsTheWilliamsMemory) {
  const AssembledProgram p = assemble_program("metropolis.mas");
  EXPECT_LE(p.address("mem_end"), 1024u);
  // The program's sizes are the model's (one definition each side, checked here).
  EXPECT_EQ(p.slot("NZ") / 2, static_cast<std::uint32_t>(kZones));
  EXPECT_EQ(p.slot("NA") / 2, static_cast<std::uint32_t>(kArray));
  EXPECT_EQ(p.slot("LMAX") / 2, static_cast<std::uint32_t>(kList));
  EXPECT_EQ(p.slot("NH") / 2, static_cast<std::uint32_t>(kHeader));
  EXPECT_EQ(p.address("yarr"), p.address("xarr") + kArray);
  EXPECT_EQ(p.address("xarr"), p.address("hdr") + kHeader);  // the loader reads the tape in one stream
  // The planted words the scan rewrites are left orders (the deltas assume it).
  for (const char* w : {"wscan", "wy", "wx", "wx2", "wy2", "mw", "mwy", "rd", "push", "ps", "pz", "hv", "hv2"})
    EXPECT_EQ(p.slot(w) % 2, 0u) << w;
}

TEST(MetropolisProgram, TheTapeCarriesTheHeaderAndTheLattice) {
  const Layout l = layout(paper_scene(), 64);
  const Tape t = tape(l);
  ASSERT_EQ(t.words.size(), static_cast<std::size_t>(kHeader + 2 * kArray));
  EXPECT_EQ(t.words[0], -64);
  EXPECT_EQ(t.words[3], l.seed);
  EXPECT_EQ(t.words[10], 224);
  // nu = 5: d0 = 1/16 of the box, so d0^2 = (2/16)^2 in fraction units, exactly.
  EXPECT_EQ(l.d0sq, Word{1} << 33);
  EXPECT_EQ(t.words[kHeader + 224], 0);  // the sentinel's slot
}

TEST(MetropolisProgram, WordForWordUnderBothProfiles) {
  const Scene s = short_scene(4, 2);
  std::uint64_t checksum = 0;
  for (const char* profile : {"ias", "maniac"}) {
    const ProgramRun r = historical_program("metropolis").run(s, profile, {});
    EXPECT_TRUE(r.stopped.empty()) << r.stopped;
    ASSERT_EQ(r.comparison.cycles.size(), 4u) << profile;
    for (const CycleComparison& c : r.comparison.cycles) {
      // X, Y (224 each), H, S (64 each), xi, the accepted count; the printout's words.
      EXPECT_GE(c.state_words, 2u * 224 + 2 * 64 + 2) << profile;
      EXPECT_EQ(c.differing_words, 0u) << profile << " cycle " << c.cycle;
      EXPECT_GT(c.e1, 0) << "some moves stand";
      EXPECT_LT(c.e1, 224) << "and some are refused";
      EXPECT_EQ(c.e1_emulated, c.e1_double) << "the double reference made the same decisions";
      EXPECT_LT(c.max_position_gap, 1e-6);
    }
    for (const std::string& d : r.differing) ADD_FAILURE() << d;
    EXPECT_GT(r.minutes_per_cycle(), 0.1) << profile;
    // The same words whatever the times.
    if (checksum == 0) checksum = r.comparison.cycles.back().state_checksum;
    else EXPECT_EQ(r.comparison.cycles.back().state_checksum, checksum);
  }
}

// The report reads no state checksum and asks for none (RunOptions::checksums):
// the run is the same but for them; every caller else gets them.
TEST(MetropolisProgram, AChecksumOnlyWhenAsked) {
  const Scene s = short_scene(4, 2);
  RunOptions without;
  without.checksums = false;
  const ProgramRun a = historical_program("metropolis").run(s, "maniac", {});
  const ProgramRun b = historical_program("metropolis").run(s, "maniac", without);
  ASSERT_EQ(a.comparison.cycles.size(), b.comparison.cycles.size());
  for (std::size_t k = 0; k < a.comparison.cycles.size(); ++k) {
    EXPECT_NE(a.comparison.cycles[k].state_checksum, 0u);
    EXPECT_EQ(b.comparison.cycles[k].state_checksum, 0u);
    EXPECT_EQ(a.comparison.cycles[k].e1, b.comparison.cycles[k].e1);
    EXPECT_EQ(a.comparison.cycles[k].machine_time, b.comparison.cycles[k].machine_time);
  }
}

TEST(MetropolisProgram, ThePeriodicBoxIsTheAddersWrapAround) {
  // Why the driver clears stop_on_overflow: with the stop on, the machine
  // stops at its first wrap (the far mark, the far-above test and the moves
  // all wrap on purpose) and never reaches its halt.
  const AssembledProgram p = assemble_program("metropolis.mas");
  const Layout l = layout(short_scene(2, 2), 2);
  std::unique_ptr<Machine> m = program_machine(p, find_profile("ias"), tape(l));
  ASSERT_TRUE(m->stop_on_overflow);
  const Stop stop = m->run({50'000'000, 0});
  EXPECT_EQ(stop.reason, StopReason::Overflow) << describe_stop(*m, stop);
  // Without it the program runs to its halt.
  std::unique_ptr<Machine> free_run = program_machine(p, find_profile("ias"), tape(l));
  free_run->stop_on_overflow = false;
  EXPECT_EQ(free_run->run({50'000'000, 0}).reason, StopReason::Halt);
  EXPECT_GT(free_run->overflows, 0u);
}

TEST(MetropolisProgram, ALastPartPeriodPrintsItsSums) {
  // 3 cycles with the sums printed every 2: after cycle 2 and after cycle 3.
  const ProgramRun r = historical_program("metropolis").run(short_scene(3, 2), "maniac", {});
  EXPECT_TRUE(r.stopped.empty()) << r.stopped;  // the printout's length is checked against the model's
  ASSERT_EQ(r.comparison.cycles.size(), 3u);
  for (const CycleComparison& c : r.comparison.cycles) EXPECT_EQ(c.differing_words, 0u) << "cycle " << c.cycle;
  EXPECT_GT(r.comparison.cycles[2].state_words, r.comparison.cycles[0].state_words + 63) << "cycle 3's 64 printed sums";
}

TEST(MetropolisModel, TheHistogramIsTheConfigurationsTally) {
  // H is kept up to date move by move from the window list; counted afresh
  // from the positions it must be the same (a window too narrow would lose pairs).
  const Layout l = layout(short_scene(8, 8), 8);
  Model m(l);
  EXPECT_EQ(m.hist(), m.recount());
  for (int c = 0; c < 8; ++c) {
    m.cycle();
    EXPECT_EQ(m.hist(), m.recount()) << "cycle " << c + 1;
    m.close_cycle();
  }
}

TEST(MetropolisModel, FollowsTheDoubleReference) {
  const Scene s = short_scene(16, 16);
  const Layout l = layout(s, 16);
  Model m(l);
  Reference d(s, l);
  for (int z = 0; z < kZones; ++z) EXPECT_EQ(m.hist()[z], d.hist()[static_cast<std::size_t>(z)]) << "the lattice, zone " << z;
  for (int c = 1; c <= 16; ++c) {
    m.cycle();
    d.cycle();
    EXPECT_EQ(m.accepted(), d.accepted()) << "cycle " << c;
    double gap = 0;
    for (int i = 0; i < l.disks; ++i) {
      double dx = box(m.x()[static_cast<std::size_t>(i)]) - d.x()[static_cast<std::size_t>(i)];
      dx -= std::nearbyint(dx);
      gap = std::max(gap, std::fabs(dx));
    }
    EXPECT_LT(gap, 1e-9) << "cycle " << c;
    for (int z = 0; z < kZones; ++z) EXPECT_EQ(m.sums()[z], d.sums()[static_cast<std::size_t>(z)]) << "cycle " << c << " zone " << z;
    m.close_cycle();
    d.close_cycle();
  }
}

TEST(MetropolisModel, PressureNearThePapers) {
  // The tally read as the paper's Eq. 4 (every configuration's pairs): after
  // the first sixteen cycles the Fig. 5 estimate of (PA/NkT) - 1 at nu = 5
  // comes out near Table I's 6.43 (the paper: about 3 % error; a tally of
  // the moved disk's pairs alone would be about N/2 times smaller).
  const Layout l = layout(paper_scene(), 64);
  Model m(l);
  for (int c = 1; c <= 64; ++c) {
    m.cycle();
    if (c % 16 == 0 && c > 16) {
      EXPECT_NEAR(pressure(m.sums(), 16, l.disks, 1.5), 6.43, 0.1 * 6.43) << "cycles to " << c;
    }
    m.close_cycle();
  }
}

TEST(MetropolisModel, MiddleSquareTakesTheMiddle38Digits) {
  for (std::int64_t x : {std::int64_t{90524228696}, std::int64_t{1} << 37, std::int64_t{01234567012345} >> 1, (std::int64_t{1} << 38) - 1}) {
    const Int128 sq = static_cast<Int128>(x) * x;  // 76 digits
    const auto middle = static_cast<Word>((sq >> 19) & ((std::int64_t{1} << 38) - 1));
    EXPECT_EQ(middle_square(2 * x), 2 * middle) << x;
  }
  EXPECT_EQ(first_repeat(0, 10), 1);
  EXPECT_EQ(first_repeat(2 * (std::int64_t{1} << 19), 10), 1) << "2^19 is a fixed point";
  // The paper's seed: 720,951 numbers, then 0 (Knuth: Metropolis saw about 750,000 with 38-digit numbers).
  EXPECT_EQ(first_repeat(2 * paper_scene().metropolis.seed, 10'000'000), 720952);
}

TEST(MetropolisScene, ThePapersCase) {
  const Scene s = paper_scene();
  EXPECT_EQ(s.method, Method::Metropolis);
  EXPECT_EQ(s.metropolis.disks(), 224);
  EXPECT_DOUBLE_EQ(s.metropolis.d0(), 1.0 / 16);
  EXPECT_DOUBLE_EQ(s.metropolis.max_move(), 1.0 / 14 - 1.0 / 16);
  EXPECT_EQ(s.cycles, 64);
  EXPECT_EQ(&program_for(s), &historical_program("metropolis"));
}

TEST(MetropolisScene, ErrorsNameTheKeyAndLine) {
  const std::string head = "method = \"metropolis\"\n[metropolis]\n";
  auto expect = [&](const std::string& body, const std::string& where, const std::string& what) {
    const std::string e = error_of(head + body);
    EXPECT_NE(e.find(where), std::string::npos) << e;
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  expect("per_row = 14\nsize = 3\n", "bad.toml:4", "metropolis.size");
  expect("rows = 15\n", "bad.toml:3", "metropolis.rows");
  expect("seed = 0\n", "bad.toml:3", "metropolis.seed");
  expect("seed = 274877906944\n", "bad.toml:3", "metropolis.seed");
  expect("seed = 1.5\n", "bad.toml:3", "metropolis.seed");
  expect("cycles = 32\nprint_every = 0\n", "bad.toml:4", "metropolis.print_every");
  expect("cycles = -1\n", "bad.toml:3", "metropolis.cycles");
  expect("nu = 8\n", "bad.toml:3", "metropolis.nu");
  expect("zone_limit = 4\n", "bad.toml:3", "metropolis.zone_limit");
  expect("alpha = 0.3\n", "bad.toml:3", "metropolis.alpha");
  expect("per_row = \"x\"\n", "bad.toml:3", "metropolis.per_row");
  // The program's own limits, at the table.
  expect("zones = 32\n", "bad.toml:2", "zones = 64");
  expect("per_row = 16\n", "bad.toml:2", "at most 224 disks");
  expect("seed = 1\n", "bad.toml:2", "repeats itself");
  expect("zone_limit = 2.5\nnu = 7\n", "bad.toml:2", "window");
  // The table belongs to its method.
  const std::string e = error_of("method = \"neighbour\"\n[metropolis]\nrows = 16\n");
  EXPECT_NE(e.find("bad.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("method = \"metropolis\""), std::string::npos) << e;
}

}  // namespace
}  // namespace maniac::sim
