// The neighbour program (asm/programs/neighbour.mas) on the emulator against
// the native 40-bit model (sim/fixed40.hpp): the whole run word for word,
// each subroutine alone, the tape, the printout, the traces.
#include "sim/programs/neighbour_program.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include "emulator/cli.hpp"
#include "emulator/files/home.hpp"
#include "emulator/orders.hpp"
#include "sim/fixed40.hpp"
#include "sim/geometry.hpp"
#include "sim/programs/jacobian_program.hpp"
#include "sim/programs/trace.hpp"
#include "sim/simulation.hpp"

namespace maniac::sim {
namespace {

constexpr std::uint32_t kX0 = 512, kY0 = 768;
__extension__ typedef unsigned __int128 Uint128;

Scene problem(const char* name) { return load_scene(home_path(std::string("sim/scenes/") + name + ".toml")); }

const NeighbourImage& program() {
  static const NeighbourImage p = assemble_neighbour();
  return p;
}

// A machine with the program loaded and its tape read: stopped at the start
// of the first search and force phase (label ph2), everything in place.
struct Loaded {
  Scene scene;
  Machine m;
  explicit Loaded(const Scene& s) : scene(s), m(neighbour_profile("maniac", s)) {
    m.load(program().image);
    m.tape = neighbour_tape(s, program(), 3, 0);
    m.stop_on_overflow = true;
    m.read_around = ReadAround(m.profile(), ReadAroundPolicy::Stop);
    m.instruments.breakpoints.set(program().slot("ph2"));
    const Stop stop = m.run({});
    EXPECT_EQ(stop.reason, StopReason::Breakpoint) << stop.detail;
    m.instruments.breakpoints.reset();
  }
  std::uint32_t at(const char* name) const { return program().symbol(name); }
  Word& word(const char* name) { return m.memory[at(name)]; }
  // Calls a subroutine: its exit order is pointed at a HALT in a free word.
  void call(const char* entry, const char* exit) {
    const std::uint32_t halt_word = 511;  // free: the program ends at 506
    m.memory[halt_word] = 0;
    const std::uint32_t e = at(exit);
    m.write(e, with_address(m.memory[e], program().slot(exit) % 2 == 1, halt_word));
    m.control = program().slot(entry);
    const Stop stop = m.run({});
    ASSERT_EQ(stop.reason, StopReason::Halt) << entry << ": " << stop.detail;
    ASSERT_EQ(stop.slot / 2, halt_word) << entry;
  }
  void set_positions(const Fixed40Model& model) {
    for (std::size_t i = 0; i < model.x().size(); ++i) {
      m.memory[kX0 + i] = model.x()[i];
      m.memory[kY0 + i] = model.y()[i];
    }
  }
};

// ---- the whole program ------------------------------------------------------------

TEST(NeighbourProgram, FitsTheMachine) {
  const NeighbourImage& p = program();
  EXPECT_LE(p.words_used, 512u) << "program, constants and buffers must end below X at 0o1000";
  for (std::uint32_t w = 512; w < 1024; ++w) EXPECT_FALSE(p.image.present.test(w)) << "word " << w << " is X, Y";
  EXPECT_LE(neighbour_drum_words(problem("problem1")), find_profile("maniac").drum_words);
  // The IAS drum (2,048 words) cannot hold the candidate lists: the profile is enlarged, and says so.
  std::string note;
  const Profile ias = neighbour_profile("ias", problem("problem1"), &note);
  EXPECT_EQ(ias.drum_words, 5376u);
  EXPECT_NE(note.find("enlarged"), std::string::npos);
  EXPECT_EQ(ias.drum_word, find_profile("ias").drum_word);
}

TEST(NeighbourProgram, SectionsAreMarked) {
  std::vector<std::string> names;
  for (const Section& s : sections_of(program().image.symbols)) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"input", "integration", "walls", "search", "forces", "output"}));
}

void expect_bit_exact(const char* name, const std::string& profile, int cycles) {
  NeighbourExtras ex;
  const ProgramComparison pc = compare_neighbour(problem(name), profile, cycles, &ex, false);
  EXPECT_EQ(ex.stopped, "") << name;
  ASSERT_EQ(pc.cycles.size(), static_cast<std::size_t>(cycles + 1)) << name;
  for (const CycleComparison& c : pc.cycles) {
    EXPECT_EQ(c.state_words, 6u * 256u + 2u);
    EXPECT_EQ(c.differing_words, 0u) << name << " cycle " << c.cycle;
  }
  for (const std::string& d : ex.differing) ADD_FAILURE() << d;
  EXPECT_EQ(pc.read_around_failures, 0u);
  // The printout reads back to the words the machine held.
  ASSERT_EQ(ex.printout.e1.size(), pc.cycles.size());
  for (std::size_t c = 0; c < pc.cycles.size(); ++c) {
    EXPECT_EQ(ex.printout.e1[c], pc.cycles[c].e1);
    EXPECT_EQ(ex.printout.e2[c], pc.cycles[c].e2);
  }
  ASSERT_EQ(ex.printout.dump_x.size(), 1u);  // at the end only
  EXPECT_EQ(ex.printout.dump_x[0].size(), 256u);
}

TEST(NeighbourProgram, BitExactProblem1) { expect_bit_exact("problem1", "maniac", 6); }
TEST(NeighbourProgram, BitExactProblem2UnderTheIasProfile) { expect_bit_exact("problem2", "ias", 6); }

TEST(NeighbourProgram, MachineTimeIsMinutesACycle) {
  NeighbourExtras ex;
  const ProgramComparison pc = compare_neighbour(problem("problem1"), "maniac", 2, &ex, false);
  ASSERT_EQ(pc.cycles.size(), 3u);
  for (int c = 1; c <= 2; ++c) {
    const double minutes = static_cast<double>(pc.cycles[static_cast<std::size_t>(c)].machine_time) / 60e9;
    EXPECT_GT(minutes, 1.0);
    EXPECT_LT(minutes, 10.0);
  }
  // The sections add up to the cycles' time, and the search dominates.
  Nanoseconds sum = 0, search = 0;
  for (const SectionTime& s : ex.cycles_sections) {
    sum += s.time;
    if (s.name == "search") search = s.time;
  }
  EXPECT_EQ(sum, ex.cycles_breakdown.total());
  EXPECT_GT(search, sum / 2);
  EXPECT_GT(ex.cycles_breakdown.class_orders[static_cast<int>(TimeClass::Drum)], 0u);
}

// ---- the tape -----------------------------------------------------------------------

TEST(NeighbourTape, RoundTripsAndLoads) {
  const Scene s = problem("problem2");
  const Tape t = neighbour_tape(s, program(), 100, 10);
  const Tape back = parse_tape("t", format_tape(t));
  EXPECT_EQ(back.words, t.words);
  // The loader puts every word where the model has it.
  Loaded l(s);
  const Fixed40Model model(s);
  for (std::size_t i = 0; i < 256; ++i) {
    EXPECT_EQ(l.m.memory[kX0 + i], model.x()[i]);
    EXPECT_EQ(l.m.memory[kY0 + i], model.y()[i]);
  }
  const Geometry g = make_geometry(s);
  for (int i = 0; i < 256; i += 37)
    for (int c = 0; c < 50; ++c) {
      const Word w = l.m.drum.words[1024 + static_cast<std::size_t>(i) * 17 + static_cast<std::size_t>(c / 3)];
      const Word code = (w >> (24 - 12 * (c % 3))) & 4095;
      const std::int32_t site = model.candidates().of(i)[c];
      EXPECT_EQ(code, g.point_of(site) * 16 + g.image_of(site));
    }
  EXPECT_EQ(l.word("ncyc"), 3);
  EXPECT_EQ(l.word("npts"), 256);
  EXPECT_EQ(l.word("ncand"), 50);
  EXPECT_NE(l.word("gy"), 0);  // problem 2 has gravity
}

TEST(NeighbourTape, TheCommandWritesTheSameTape) {
  CLI::App app;
  register_program_commands(app);
  const std::string out = ::testing::TempDir() + "neighbour_cli.tape";
  const std::string scene = home_path("sim/scenes/problem2.toml");
  app.parse("tape --scene " + scene + " -o " + out + " --cycles 12 --dump-every 5", false);
  EXPECT_EQ(load_tape(out).words, neighbour_tape(problem("problem2"), program(), 12, 5).words);
}

TEST(NeighbourTape, RefusesWhatTheProgramDoesNotDo) {
  Scene s = problem("problem1");
  s.ties = TieRule::Index;
  EXPECT_THROW(neighbour_tape(s, program()), InputError);
  s = problem("problem1");
  s.candidates = 60;
  EXPECT_THROW(neighbour_tape(s, program()), InputError);
}

// ---- the subroutines, each alone against the model ------------------------------------

TEST(NeighbourSubroutines, SiteGivesEveryImage) {
  const Scene s = problem("problem1");
  Loaded l(s);
  const Fixed40Model model(s);
  const Geometry g = make_geometry(s);
  for (int p : {0, 17, 128, 255})
    for (int im = 0; im < g.image_count; ++im) {
      l.word("ccode") = p * 16 + im;
      l.call("site", "site_exit");
      const Image& image = g.images[static_cast<std::size_t>(im)];
      Word ox = 0, oy = 0;
      from_scaled(image.offset_x, 6, ox);
      from_scaled(image.offset_y, 6, oy);
      const Word x = model.x()[static_cast<std::size_t>(p)], y = model.y()[static_cast<std::size_t>(p)];
      EXPECT_EQ(l.word("sx"), image.mirror_x ? ox - x : x) << p << " image " << im;
      EXPECT_EQ(l.word("sy"), image.mirror_y ? oy - y : y) << p << " image " << im;
    }
}

// The search and the forces for every point, at cycle 0 and after the model
// has moved on (the positions written into the machine from the model).
void check_search_and_forces(const char* name, int steps) {
  const Scene s = problem(name);
  Loaded l(s);
  Fixed40Model model(s);
  for (int k = 0; k < steps; ++k) model.step();
  l.set_positions(model);
  const State st = model.state();
  const Geometry g = make_geometry(s);
  const Word cw0 = 17 * (Word{1} << 20) + 1024;
  for (int i = 0; i < 256; ++i) {
    l.word("ipt") = i;
    l.word("cwc") = cw0 + 17 * i;
    l.call("search", "search_exit");
    const std::uint32_t ent = l.at("ent");
    for (int k = 0; k < 8; ++k) {
      const std::int32_t site = model.chosen().of(i)[k];
      EXPECT_EQ(l.m.memory[ent + 5 * static_cast<std::uint32_t>(k) + 4], g.point_of(site) * 16 + g.image_of(site))
          << name << " step " << steps << " point " << i << " rank " << k;
    }
    l.call("forces", "forces_exit");
    Word fx = 0, fy = 0;
    from_scaled(st.fx[static_cast<std::size_t>(i)], 7, fx);
    from_scaled(st.fy[static_cast<std::size_t>(i)], 7, fy);
    EXPECT_EQ(l.word("fxw"), fx) << name << " point " << i;
    EXPECT_EQ(l.word("fyw"), fy) << name << " point " << i;
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(NeighbourSubroutines, SearchAndForcesAtTheStart) { check_search_and_forces("problem1", 0); }
TEST(NeighbourSubroutines, SearchAndForcesAfterTwentyCycles) { check_search_and_forces("problem2", 20); }

TEST(NeighbourSubroutines, NewtonRootIsTheFloorOfTheSquareRoot) {
  // The force's square root alone: from f_rt with f_s = S and f_r = a start
  // above the root, to f_rd; the model's root() is floor(sqrt(S * 2^39)).
  Loaded l(problem("problem1"));
  std::mt19937_64 rng(7);
  for (int k = 0; k < 300; ++k) {
    // S = r^2 / 2^12 for r between 0.05 and 6 spacings; the start |dx| + |dy|.
    const double r = 0.05 + 5.95 * std::uniform_real_distribution<double>(0, 1)(rng);
    const double angle = std::uniform_real_distribution<double>(0, 1.5)(rng);
    Word dx = 0, dy = 0;
    from_scaled(r * std::cos(angle), 6, dx);
    from_scaled(r * std::sin(angle), 6, dy);
    const Word sq = arith::add(arith::mul(dx, dx).high, arith::mul(dy, dy).high).value;
    l.word("f_s") = sq;
    l.word("f_r") = dx + dy;
    l.m.instruments.breakpoints.set(program().slot("f_rd"));
    l.m.control = program().slot("f_rt");
    const Stop stop = l.m.run({});
    ASSERT_EQ(stop.reason, StopReason::Breakpoint) << stop.detail;
    l.m.instruments.breakpoints.reset();
    const Uint128 n = static_cast<Uint128>(sq) << 39;
    auto root = static_cast<Uint128>(std::sqrt(static_cast<long double>(n)));
    while (root * root > n) --root;
    while ((root + 1) * (root + 1) <= n) ++root;
    EXPECT_EQ(l.word("f_r"), static_cast<Word>(root)) << "S = " << sq;
  }
}

TEST(NeighbourSubroutines, PrintedEnergiesReadBack) {
  Loaded l(problem("problem1"));
  l.m.printer.output.clear();
  const Word e1 = 0x12345678ab, e2 = -5;
  l.word("e1") = e1;
  l.word("e2") = e2;
  l.call("print_e", "print_e_exit");
  EXPECT_EQ(l.m.printer.output, fmt::format("E {:014o} {:014o}\n", bits(e1), bits(e2)));
  l.call("dump", "dump_exit");
  const NeighbourPrintout p = parse_neighbour_printout(l.m.printer.output);
  ASSERT_EQ(p.e1.size(), 1u);
  EXPECT_EQ(p.e1[0], e1);
  EXPECT_EQ(p.e2[0], e2);
  ASSERT_EQ(p.dump_x.size(), 1u);
  ASSERT_EQ(p.dump_x[0].size(), 256u);
  for (std::size_t i = 0; i < 256; ++i) {
    EXPECT_EQ(p.dump_x[0][i], l.m.memory[kX0 + i]);
    EXPECT_EQ(p.dump_y[0][i], l.m.memory[kY0 + i]);
  }
  const std::vector<Record> r = neighbour_records(p, l.scene);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].e1, std::ldexp(to_fraction(e1), 18));
  EXPECT_THROW(parse_neighbour_printout("E 1234 5\n"), std::runtime_error);
}

TEST(NeighbourProgram, DumpsEveryKCyclesWhenTheTapeAsks) {
  const Scene s = problem("problem1");
  Machine m(neighbour_profile("maniac", s));
  m.load(program().image);
  m.tape = neighbour_tape(s, program(), 4, 2);
  const Stop stop = m.run({});
  ASSERT_EQ(stop.reason, StopReason::Halt) << stop.detail;
  const NeighbourPrintout p = parse_neighbour_printout(m.printer.output);
  EXPECT_EQ(p.e1.size(), 5u);
  EXPECT_EQ(p.dump_x.size(), 2u);  // after cycle 2, and at the end (cycle 4)
  EXPECT_EQ(m.overflows, 0u);
}

// ---- the golden traces -----------------------------------------------------------------

void expect_trace(const char* name) {
  const Trace golden = read_trace_file(home_path(std::string("traces/") + name + ".trace"));
  ASSERT_EQ(golden.lines.size(), 101u);
  const ProgramComparison pc = compare_neighbour(problem(name), golden.profile, 100, nullptr, false);
  std::size_t differing = 0;
  for (const CycleComparison& c : pc.cycles) differing += c.differing_words;
  EXPECT_EQ(differing, 0u);
  EXPECT_EQ(compare_traces(golden, make_trace(pc)), "");
}

TEST(NeighbourTrace, Problem1MatchesItsHundredCycles) { expect_trace("problem1"); }
TEST(NeighbourTrace, Problem2MatchesItsHundredCycles) { expect_trace("problem2"); }

// The Jacobian program's trace lives here too (traces/ is one place): its run
// ends when the mesh tangles (cycle 72), so the trace has cycles up to 71.
TEST(JacobianTrace, MatchesItsRun) {
  const Trace golden = read_trace_file(home_path("traces/jacobian.trace"));
  const Scene s = load_scene(home_path("sim/scenes/jacobian.toml"));
  const ProgramComparison pc = compare_jacobian(s, golden.profile, s.cycles);
  ASSERT_GE(pc.cycles.size(), 70u);
  EXPECT_EQ(compare_traces(golden, make_trace(pc)), "");
}

// The decimals are the energies themselves: each trace's E1 and E2 at cycle 1
// within 1 % of the double-precision run of the same scene (the neighbour
// programs keep E at 2^18, the Jacobian program at 2^12).
TEST(Traces, DecimalEnergiesAreTheScenesEnergies) {
  for (const char* name : {"problem1", "jacobian"}) {
    SCOPED_TRACE(name);
    std::ifstream in(home_path(std::string("traces/") + name + ".trace"));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find("\n1 ");
    ASSERT_NE(at, std::string::npos);
    std::istringstream line(text.substr(at + 1));
    std::string cycle, w1, w2;
    double e1 = 0, e2 = 0;
    line >> cycle >> w1 >> w2 >> e1 >> e2;
    auto sim = make_simulation(problem(name));
    sim->step();
    const Record r = sim->record();
    EXPECT_NEAR(e1, r.e1, 0.01 * std::abs(r.e1));
    EXPECT_NEAR(e2, r.e2, 0.01 * std::abs(r.e2));
  }
}

TEST(NeighbourTrace, AChangedRunIsCaught) {
  Trace golden = read_trace_file(home_path("traces/problem1.trace"));
  Trace run = golden;
  EXPECT_EQ(compare_traces(golden, run), "");
  run.lines[37].e2 += 1;
  EXPECT_NE(compare_traces(golden, run).find("cycle 37"), std::string::npos);
  run = golden;
  run.lines[5].time += 1000;
  EXPECT_NE(compare_traces(golden, run).find("time"), std::string::npos);
  run = golden;
  run.lines.pop_back();
  EXPECT_NE(compare_traces(golden, run), "");
  // And the file's decimals must say what its words say.
  EXPECT_NO_THROW(parse_trace(format_trace(golden), "t"));
  EXPECT_THROW(parse_trace("maniac-trace 1\n0 00000000000001 00000000000000 5 0 1 1 0\n", "t"), std::runtime_error);
}

}  // namespace
}  // namespace maniac::sim
