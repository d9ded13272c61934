// The fast loop and the instrumented loop are one body of code compiled
// twice: on the historical programs they must leave the same machine (state,
// clock, orders and the ledger the breakdown is made from), and so must the
// fast loop stopped at every limit on the way (the countdown's exact checks).
#include <gtest/gtest.h>

#include "emulator/files/home.hpp"
#include "emulator/machine.hpp"
#include "emulator/profile.hpp"
#include "sim/programs/jacobian_program.hpp"
#include "sim/programs/trace.hpp"
#include "sim/speed/speed.hpp"

namespace maniac::sim {
namespace {

void expect_same_run(const Machine& x, const Machine& y) {
  EXPECT_EQ(x.clock, y.clock);
  EXPECT_EQ(x.orders, y.orders);
  EXPECT_EQ(x.control, y.control);
  EXPECT_EQ(x.a, y.a);
  EXPECT_EQ(x.r, y.r);
  const Breakdown bx = x.breakdown(), by = y.breakdown();
  EXPECT_EQ(bx.class_time, by.class_time);
  EXPECT_EQ(bx.class_orders, by.class_orders);
  EXPECT_EQ(bx.fetch_time, by.fetch_time);
  EXPECT_EQ(bx.fetches, by.fetches);
  EXPECT_EQ(bx.total(), x.clock);
  EXPECT_TRUE(x == y);  // memory, drum, devices, read-around and every slot's ledger as well
}

NeighbourSetup neighbour(int cycles) { return neighbour_setup(load_scene(resolve_scene_path("problem1")), "maniac", cycles); }

TEST(Loops, FastAndInstrumentedAgreeOnTheNeighbourProgram) {
  const NeighbourSetup setup = neighbour(2);
  auto fast = neighbour_machine(setup);
  ASSERT_FALSE(fast->needs_instrumented_loop());
  ASSERT_EQ(run_fast(*fast).stop.reason, StopReason::Halt);
  auto instrumented = neighbour_machine(setup);
  std::string trace;
  ASSERT_EQ(run_instrumented(*instrumented, setup, &trace).stop.reason, StopReason::Halt);
  EXPECT_FALSE(trace.empty());  // the hooks ran
  expect_same_run(*fast, *instrumented);
  EXPECT_GT(fast->orders, 6'000'000u);  // set-up and two cycles of about 2.2 million orders
}

TEST(Loops, TheFirstCyclesTakeTheTimesOfTheGoldenTrace) {
  // traces/problem1.trace (maniac profile) holds each cycle's machine time and
  // orders; the fast loop, stopped at each cycle's end by order limits found
  // from the instrumented loop's breakpoint, must give the same.
  const Trace golden = read_trace_file(home_path("traces/problem1.trace"));
  ASSERT_EQ(golden.profile, "maniac");
  const NeighbourSetup setup = neighbour(2);
  auto m = neighbour_machine(setup);
  m->instruments.breakpoints.set(setup.program.slot("cycle_end"));
  auto fast = neighbour_machine(setup);
  Nanoseconds last_clock = 0;
  std::uint64_t last_orders = 0;
  for (int c = 0; c <= 2; ++c) {
    ASSERT_EQ(m->run({}).reason, StopReason::Breakpoint);
    EXPECT_EQ(m->clock - last_clock, golden.lines[static_cast<std::size_t>(c)].time) << "cycle " << c;
    EXPECT_EQ(m->orders - last_orders, golden.lines[static_cast<std::size_t>(c)].orders) << "cycle " << c;
    ASSERT_EQ(fast->run({m->orders - fast->orders, 0}).reason, StopReason::OrderLimit);
    EXPECT_EQ(fast->clock, m->clock);
    last_clock = m->clock;
    last_orders = m->orders;
  }
}

TEST(Loops, TheFastLoopStopsExactlyAtEveryLimitOnTheWay) {
  const NeighbourSetup setup = neighbour(1);
  auto whole = neighbour_machine(setup);
  ASSERT_EQ(run_fast(*whole).stop.reason, StopReason::Halt);
  // Order limits of an odd size, then time limits (the budget's bound on an
  // order's time is tested near every one of them).
  auto limited = neighbour_machine(setup);
  Stop s;
  while ((s = limited->run({999'983, 0})).reason == StopReason::OrderLimit) ASSERT_EQ(limited->orders % 999'983, 0u);
  ASSERT_EQ(s.reason, StopReason::Halt);
  expect_same_run(*whole, *limited);
  // The instrumented loop checks the clock after every order: in step with it,
  // each time limit stops on the same order.
  auto timed = neighbour_machine(setup);
  auto stepped = neighbour_machine(setup);
  stepped->instruments.before_order = [](std::uint32_t) {};
  const Nanoseconds slice = 7'777'777'777;  // 7.8 s of machine time
  int slices = 0;
  for (;; ++slices) {
    const Nanoseconds before = timed->clock;
    s = timed->run({0, slice});
    const Stop t = stepped->run({0, slice});
    ASSERT_EQ(s.reason, t.reason);
    ASSERT_EQ(timed->clock, stepped->clock);
    ASSERT_EQ(timed->orders, stepped->orders);
    if (s.reason != StopReason::TimeLimit) break;
    ASSERT_GE(timed->clock, before + slice);
  }
  ASSERT_EQ(s.reason, StopReason::Halt);
  EXPECT_GT(slices, 50);
  expect_same_run(*whole, *timed);
}

TEST(Loops, TheMultiplyWithATimePerOneBitAgreesInBothLoops) {
  NeighbourSetup setup = neighbour(1);
  setup.profile.multiply_per_one_bit = 7'000;  // its own pre-decoded variant of the multiply
  auto fast = neighbour_machine(setup);
  ASSERT_EQ(run_fast(*fast).stop.reason, StopReason::Halt);
  auto instrumented = neighbour_machine(setup);
  ASSERT_EQ(run_instrumented(*instrumented, setup).stop.reason, StopReason::Halt);
  expect_same_run(*fast, *instrumented);
  auto plain = neighbour_machine(neighbour(1));
  ASSERT_EQ(run_fast(*plain).stop.reason, StopReason::Halt);
  EXPECT_GT(fast->clock, plain->clock);  // the one bits were charged
  EXPECT_EQ(fast->orders, plain->orders);
}

TEST(Loops, FastAndInstrumentedAgreeOnTheJacobianProgram) {
  Scene scene = load_scene(resolve_scene_path("jacobian"));
  scene.cycles = 2;
  const JacobianImage img = assemble_jacobian();
  const auto start = [&] {
    auto m = std::make_unique<Machine>(find_profile("maniac"));
    m->load(img.image);
    m->tape = jacobian_tape(scene);
    m->stop_on_overflow = true;
    return m;
  };
  auto fast = start();
  ASSERT_EQ(fast->run({}).reason, StopReason::Halt);
  auto instrumented = start();
  std::uint64_t hooked = 0;
  instrumented->instruments.record_jumps = true;
  instrumented->instruments.before_order = [&](std::uint32_t) { ++hooked; };
  instrumented->instruments.breakpoints.set(img.slot("sweep"));
  instrumented->instruments.breakpoints.set(img.slot("cycle_end"));
  int breaks = 0;
  Stop s;
  while ((s = instrumented->run({})).reason == StopReason::Breakpoint) ++breaks;
  ASSERT_EQ(s.reason, StopReason::Halt);
  EXPECT_GE(breaks, 2);
  EXPECT_GE(hooked, instrumented->orders);  // the hook saw every order (and each resumed one twice)
  expect_same_run(*fast, *instrumented);
}

}  // namespace
}  // namespace maniac::sim
