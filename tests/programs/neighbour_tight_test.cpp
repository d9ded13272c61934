// The tight neighbour program (asm/programs/neighbour_tight.mas) on the
// emulator against its 40-bit twin (sim/programs/tight40.hpp): it fits,
// it matches word for word, it is below the bar of orders and machine time,
// and its tape refuses what it cannot run.
#include "sim/programs/neighbour_tight_program.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "emulator/files/home.hpp"
#include "emulator/files/input_error.hpp"
#include "sim/programs/program.hpp"
#include "sim/programs/tight40.hpp"

namespace maniac::sim {
namespace {

Scene problem(const char* name) { return load_scene(home_path(std::string("sim/scenes/") + name + ".toml")); }

const HistoricalProgram& tight() { return historical_program("neighbour-tight"); }

TEST(NeighbourTight, IsRegistered) {
  EXPECT_EQ(tight().info().source, "neighbour_tight.mas");
  EXPECT_EQ(&program_for([] {
              Scene s = problem("problem1");
              s.program = "neighbour-tight";
              return s;
            }()),
            &tight());
}

// 1,024 words: the program and its point buffer below X and Y, and every
// point's block (list, sentinel, image orders) fits the buffer.
TEST(NeighbourTight, AssemblesAndFits) {
  const AssembledProgram p = assemble_tight();
  for (std::uint32_t w = 512; w < 1024; ++w) EXPECT_FALSE(p.image.present.test(w)) << "word " << w << " is X and Y's";
  for (const char* name : {"problem1", "problem2"}) {
    SCOPED_TRACE(name);
    const TightLayout l = tight_layout(problem(name), p);
    std::printf("%s: program %zu words, buffer %zu, largest block %zu, most images %zu, drum %zu\n", name, l.program_words,
                l.buffer_words, l.largest_block, l.most_images, l.drum_words);
    EXPECT_LE(l.largest_block, l.buffer_words);
    EXPECT_EQ(l.program_words + l.buffer_words, 512u);
    EXPECT_LE(l.drum_words, 10240u);  // the maniac profile's drum
  }
}

ProgramRun run(const char* scene, const char* profile, int cycles) {
  RunOptions o;
  o.cycles = cycles;
  o.with_double = false;
  return tight().run(problem(scene), profile, o);
}

void expect_word_for_word(const ProgramRun& r, int cycles) {
  EXPECT_EQ(r.stopped, "");
  ASSERT_EQ(r.comparison.cycles.size(), static_cast<std::size_t>(cycles + 1));
  for (const CycleComparison& c : r.comparison.cycles) {
    EXPECT_GT(c.state_words, 1000u);
    EXPECT_EQ(c.differing_words, 0u) << "cycle " << c.cycle;
  }
  for (const std::string& d : r.differing) ADD_FAILURE() << d;
}

TEST(NeighbourTight, FewCyclesWordForWordUnderBothProfiles) {
  for (const char* profile : {"maniac", "ias"}) {
    SCOPED_TRACE(profile);
    expect_word_for_word(run("problem1", profile, 3), 3);
  }
}

// The bar of issue 16: at most 400,000 orders and 1 minute of `maniac`
// machine time a cycle on problem 1.
TEST(NeighbourTight, BelowTheBar) {
  const ProgramRun r = run("problem1", "maniac", 5);
  ASSERT_EQ(r.stopped, "");
  for (std::size_t c = 1; c < r.comparison.cycles.size(); ++c) {
    const CycleComparison& cc = r.comparison.cycles[c];
    std::printf("cycle %d: %llu orders, %.2f s\n", cc.cycle, static_cast<unsigned long long>(cc.orders), static_cast<double>(cc.machine_time) / 1e9);
    EXPECT_LT(cc.orders, 400000u) << "cycle " << cc.cycle;
    EXPECT_LT(cc.machine_time, Nanoseconds{60'000'000'000}) << "cycle " << cc.cycle;
  }
  EXPECT_LT(r.minutes_per_cycle(), 1.0);
}

TEST(NeighbourTight, TapeRefusesWhatItCannotRun) {
  struct Case {
    const char* what;
    void (*change)(Scene&);
  };
  const Case cases[] = {
      {"alpha", [](Scene& s) { s.alpha = 2.0; }},
      {"candidates", [](Scene& s) { s.candidates = 40; }},
      {"integrator", [](Scene& s) { s.integrator = Integrator::Euler; }},
      {"open wall", [](Scene& s) { s.walls.top = WallModel::Open; }},
      {"dt not a power of two", [](Scene& s) { s.dt = 0.05; }},
      {"jacobian", [](Scene& s) { s.method = Method::Jacobian; }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    Scene s = problem("problem1");
    c.change(s);
    try {
      (void)tight().tape(s, 3, 0);
      ADD_FAILURE() << "the tape was made";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("problem1.toml"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)tight().tape(problem("problem1"), 3, 5), InputError);  // positions every K cycles
}

// The reading keeps the cycle-0 choice between tied sites (docs/programs.md,
// "Its reading of the method"): with the euclidean rule's cycle-0 order a
// flat gas (no prominence) starts at rest across (E1 = 0) and the surface's
// choices give it E1 > 0 from cycle 1. The numbers docs/programs.md quotes.
TEST(NeighbourTight, FlatGasUnderTheEuclideanOrder) {
  Scene s = problem("problem1");
  s.prominence_height = 0;
  s.prominence_base = 0;
  s.expected_points = 0;
  s.ties = TieRule::Euclidean;
  Tight40Model t(s);
  ASSERT_EQ(t.points(), 240u);
  EXPECT_EQ(t.e1_word(), 0);
  t.step();
  std::printf("flat gas, cycle 1: E1 = %.6g\n", std::ldexp(to_fraction(t.e1_word()), tight40::kEnergy));
  EXPECT_GT(t.e1_word(), 0);
}

// Long (the name is in .ci/run's list): 100 cycles of both problems under
// both profiles, word for word.
TEST(NeighbourTight, HundredCyclesWordForWord) {
  for (const char* scene : {"problem1", "problem2"})
    for (const char* profile : {"maniac", "ias"}) {
      SCOPED_TRACE(fmt::format("{} {}", scene, profile));
      expect_word_for_word(run(scene, profile, 100), 100);
    }
}

}  // namespace
}  // namespace maniac::sim
