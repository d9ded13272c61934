// The fast loop and the instrumented loop agree exactly (state, clock,
// breakdown); the breakdown adds up to the clock.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "emulator/monitor_history.hpp"
#include "emulator/state.hpp"
#include "tests/emulator/machine_fixture.hpp"

namespace maniac::test {
namespace {

struct Program {
  const char* name;
  std::map<unsigned, Word> words;
  std::uint32_t start;
  std::uint64_t orders;  // run limit
};

std::vector<Program> programs() {
  std::vector<Word> v(200);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<Word>(i * i) - 7000;
  std::vector<Program> ps{
      {"sum loop", SumLoop::program(v), 0, 10'000'000},
      {"particle loop", ParticleLoop::program(64, 3), L(ParticleLoop::kNext), 100'000},
      {"drum and printer",
       {{0, W(O(Op::Load, 0100), O(Op::DrumWrite, 0200))},
        {1, W(O(Op::Load, 0101), O(Op::DrumRead, 0300))},
        {2, W(O(Op::PrintWord, 0300), O(Op::PrintChar, 11))},
        {3, W(O(Op::LoadR, 0102), O(Op::Mul, 0102))},
        {4, W(O(Op::ShiftRight, 3), O(Op::JumpRight, 5))},
        {5, W(O(Op::Halt), O(Op::Div, 0103))},
        {6, W(O(Op::Halt))},
        {0100, (Word{3} << 20) | 40}, {0101, (Word{3} << 20) | 40}, {0102, kWordMax}, {0103, 0},
        {0200, 1}, {0201, -2}, {0202, 3}},
       0, 1000},
      {"self-rewriting pair",
       {{0, W(O(Op::Load, 10), O(Op::Store, 10))},
        {1, W(O(Op::Load, 040), O(Op::JumpLeft, 10))},
        {10, W(O(Op::Store, 10), O(Op::Load, 20))},
        {11, W(O(Op::Store, 30), O(Op::JumpLeft, 10))},
        {20, 1111}, {21, 2222}, {040, W(O(Op::Halt), O(Op::Load, 21))}},
       0, 1000},
  };
  return ps;
}

void expect_same(const Machine& x, const Machine& y, const char* what) {
  EXPECT_EQ(x.a, y.a) << what;
  EXPECT_EQ(x.r, y.r) << what;
  EXPECT_EQ(x.control, y.control) << what;
  EXPECT_EQ(x.clock, y.clock) << what;
  EXPECT_EQ(x.orders, y.orders) << what;
  EXPECT_EQ(x.memory, y.memory) << what;
  EXPECT_EQ(x.overflows, y.overflows) << what;
  const Breakdown bx = x.breakdown(), by = y.breakdown();
  EXPECT_EQ(bx.class_time, by.class_time) << what;
  EXPECT_EQ(bx.class_orders, by.class_orders) << what;
  EXPECT_EQ(bx.fetch_time, by.fetch_time) << what;
  EXPECT_EQ(bx.fetches, by.fetches) << what;
  EXPECT_EQ(bx.slot_time, by.slot_time) << what;
  EXPECT_TRUE(x == y) << what;
}

TEST(Loops, FastAndInstrumentedLoopsAgree) {
  for (const Program& p : programs()) {
    SCOPED_TRACE(p.name);
    auto fast = load(p.words, p.start);
    auto slow = load(p.words, p.start);
    std::uint64_t hooks = 0;
    slow->instruments.before_order = [&](std::uint32_t) { ++hooks; };
    const Stop a = fast->run({p.orders, 0});
    const Stop b = slow->run({p.orders, 0});
    EXPECT_EQ(a.reason, b.reason);
    EXPECT_EQ(a.slot, b.slot);
    EXPECT_EQ(hooks, slow->orders) << "the hook ran before every order";
    EXPECT_GT(fast->orders, 5u);
    expect_same(*fast, *slow, "fast vs instrumented");
  }
}

TEST(Loops, SteppingAndChunkedRunsAgreeWithOneRun) {
  for (const Program& p : programs()) {
    SCOPED_TRACE(p.name);
    auto whole = load(p.words, p.start);
    const Stop w = whole->run({p.orders, 0});
    auto stepped = load(p.words, p.start);
    Stop s;
    for (std::uint64_t i = 0; i < std::min<std::uint64_t>(whole->orders, 5000); ++i) {
      s = stepped->step(1);
      if (s.reason != StopReason::OrderLimit) break;
    }
    if (whole->orders <= 5000) {
      EXPECT_EQ(s.reason, w.reason);
      expect_same(*whole, *stepped, "single steps vs one run");
    }
    auto chunked = load(p.words, p.start);
    Stop c;
    for (std::uint64_t done = 0; done < whole->orders;) {
      c = chunked->run({std::min<std::uint64_t>(997, whole->orders - done), 0});
      done = chunked->orders;
      if (c.reason != StopReason::OrderLimit) break;
    }
    expect_same(*whole, *chunked, "chunks of 997 vs one run");
  }
}

TEST(Loops, TimeLimitStopsAfterTheOrderThatReachesIt) {
  auto m = load({{0, W(O(Op::Load, 0100), O(Op::JumpLeft, 0))}});
  const Stop s = m->run({0, us(10'000)});
  EXPECT_EQ(s.reason, StopReason::TimeLimit);
  EXPECT_GE(m->clock, us(10'000));
  EXPECT_LT(m->clock, us(10'000) + ias().fetch + ias().add_type);
}

TEST(Breakdown, ClassTotalsPlusFetchEqualTheClock) {
  for (const Program& p : programs()) {
    SCOPED_TRACE(p.name);
    auto m = load(p.words, p.start, distinct_profile());
    m->run({p.orders, 0});
    const Breakdown b = m->breakdown();
    Nanoseconds classes = 0, slots = 0;
    std::uint64_t orders = 0, slot_orders = 0;
    for (int c = 0; c < kTimeClassCount; ++c) {
      classes += b.class_time[c];
      orders += b.class_orders[c];
    }
    for (std::uint32_t s = 0; s <= kSlots; ++s) {
      slots += b.slot_time[s];
      slot_orders += b.slot_orders[s];
    }
    EXPECT_EQ(classes + b.fetch_time, m->clock);
    EXPECT_EQ(b.total(), m->clock);
    EXPECT_EQ(slots, m->clock);
    EXPECT_EQ(orders, m->orders);
    EXPECT_EQ(slot_orders, m->orders);
    EXPECT_EQ(b.fetch_time, static_cast<Nanoseconds>(b.fetches) * distinct_profile().fetch);
  }
}

TEST(Breakdown, PerClassTimesOfAKnownProgram) {
  const Profile p = distinct_profile();
  // 0: LOAD a | MUL b     1: JMPR 2     2: HALT | SHR 5     3: HALT
  auto m = load({{0, W(O(Op::Load, 0100), O(Op::Mul, 0101))},
                 {1, W(O(Op::JumpRight, 2))},
                 {2, W(O(Op::Halt), O(Op::ShiftRight, 5))},
                 {3, W(O(Op::Halt))},
                 {0100, 3}},
                0, p);
  m->r = 0b1101;
  ASSERT_EQ(run_all(*m).reason, StopReason::Halt);
  const Breakdown b = m->breakdown();
  const auto t = [&](TimeClass c) { return b.class_time[static_cast<int>(c)]; };
  EXPECT_EQ(t(TimeClass::AddType), p.add_type);
  EXPECT_EQ(t(TimeClass::Multiply), p.multiply + 3 * p.multiply_per_one_bit);
  EXPECT_EQ(t(TimeClass::Transfer), p.transfer);
  EXPECT_EQ(t(TimeClass::Shift), p.shift + 5 * p.shift_per_place);
  EXPECT_EQ(t(TimeClass::Halt), p.halt);
  EXPECT_EQ(b.fetches, 4u);  // words 0, 1, 3 and the jump's fetch of word 2
  EXPECT_EQ(b.fetch_time, 4 * p.fetch);
  EXPECT_EQ(b.total(), m->clock);
}

// Re-timing with the same profile must not move time between classes.
TEST(Breakdown, SetProfileKeepsTheLedger) {
  auto m = load({{0, W(O(Op::JumpRight, 1))}, {1, W(O(Op::Halt), O(Op::Load, 5))}, {2, W(O(Op::Halt))}});
  run_all(*m);
  const Breakdown before = m->breakdown();
  m->set_profile(ias());
  const Breakdown after = m->breakdown();
  EXPECT_EQ(after.class_time, before.class_time);
  EXPECT_EQ(after.fetch_time, before.fetch_time);
  EXPECT_EQ(after.fetches, before.fetches);
  EXPECT_EQ(after.total(), m->clock);
}

// Orders run under one profile keep that profile's split after a switch.
TEST(Breakdown, SetProfileMidRunKeepsEachPartsSplit) {
  const Profile& a = ias();
  const Profile& b = maniac_profile();
  ASSERT_NE(a.fetch, b.fetch);
  auto m = load(SumLoop::program(std::vector<Word>(10, 1)), 0, a);
  m->run({55, 0});  // five passes
  m->set_profile(b);
  run_all(*m);
  ASSERT_EQ(m->orders, 111u);
  const Breakdown bd = m->breakdown();
  EXPECT_EQ(bd.total(), m->clock);
  EXPECT_EQ(bd.class_time[static_cast<int>(TimeClass::AddType)], 30 * a.add_type + 30 * b.add_type);
  EXPECT_EQ(bd.fetch_time, 30 * a.fetch + 30 * b.fetch);
}

// An address-modify order gives a shift a new count: the slot takes the new
// time in place, and what it charged under the old one stays in its ledger
// (extra time, negative when the new time is longer), exact in both loops
// and through a saved state.
TEST(Loops, AShiftGivenANewCountKeepsItsLedgerExact) {
  const Profile& p = ias();  // a profile from the folder: a saved state names it
  ASSERT_GT(p.shift_per_place, 0);
  // 0: LOAD c1 | STAR 2      the shift's count: 1
  // 2: LOAD x | SHR 0        run twice, with 1 and then 30 places
  // 3: LOAD flag | JGE 5     first pass: on to 5; second: halt
  // 5: LOAD c30 | STAR 2     6: LOAD mone | STOR flag     7: JMPL 2
  const std::map<unsigned, Word> words{
      {0, W(O(Op::Load, 0100), O(Op::StoreAddrRight, 2))}, {1, W(O(Op::JumpLeft, 2))},
      {2, W(O(Op::Load, 0101), O(Op::ShiftRight, 0))},      {3, W(O(Op::Load, 0102), O(Op::JumpPlusLeft, 5))},
      {4, W(O(Op::Halt))},                                   {5, W(O(Op::Load, 0103), O(Op::StoreAddrRight, 2))},
      {6, W(O(Op::Load, 0104), O(Op::Store, 0102))},        {7, W(O(Op::JumpLeft, 2))},
      {0100, 1}, {0101, Word{1} << 35}, {0102, 0}, {0103, 30}, {0104, -1}};
  auto fast = load(words, 0, p);
  auto slow = load(words, 0, p);
  slow->instruments.before_order = [](std::uint32_t) {};
  ASSERT_EQ(run_all(*fast).reason, StopReason::Halt);
  ASSERT_EQ(run_all(*slow).reason, StopReason::Halt);
  expect_same(*fast, *slow, "fast vs instrumented");
  const Breakdown b = fast->breakdown();
  EXPECT_EQ(b.slot_orders[Rt(2)], 2u);
  EXPECT_EQ(b.slot_time[Rt(2)], 2 * p.shift + 31 * p.shift_per_place);
  EXPECT_EQ(b.class_time[static_cast<int>(TimeClass::Shift)], 2 * p.shift + 31 * p.shift_per_place);
  EXPECT_EQ(b.total(), fast->clock);
  // Stopped between the two shifts, the ledger holds the first one's time
  // under the new count as a negative extra; the state keeps it.
  auto half = load(words, 0, p);
  ASSERT_EQ(half->run({12, 0}).reason, StopReason::OrderLimit);
  const std::string saved = format_state(*half);
  EXPECT_NE(saved.find(fmt::format("ledger {} 1 {} ", Rt(2), -29 * p.shift_per_place)), std::string::npos) << saved;
  Machine resumed = parse_state("half.state", saved);
  EXPECT_TRUE(resumed == *half);
  ASSERT_EQ(run_all(resumed).reason, StopReason::Halt);
  expect_same(resumed, *fast, "resumed vs one run");
}

// The history the loop records itself holds the last orders with A, R and
// the clock before each, as the hook sees them; the hook runs only in its words.
TEST(Loops, TheLoopsHistoryAndAHookLimitedToSomeWords) {
  const Program p = programs()[0];  // the sum loop
  auto m = load(p.words, p.start);
  monitor::History history(50);
  std::vector<monitor::HistoryEntry> seen;
  m->instruments.history = &history;
  m->instruments.before_order = [&](std::uint32_t slot) {
    seen.push_back({slot, m->memory[slot / 2], m->a, m->r, m->clock});
  };
  ASSERT_EQ(m->run({777, 0}).reason, StopReason::OrderLimit);
  ASSERT_EQ(seen.size(), 777u);
  const std::vector<monitor::HistoryEntry> last = history.last(50);
  ASSERT_EQ(last.size(), 50u);
  for (std::size_t i = 0; i < last.size(); ++i) {
    const monitor::HistoryEntry& want = seen[seen.size() - 50 + i];
    EXPECT_EQ(last[i].slot, want.slot) << i;
    EXPECT_EQ(last[i].order(), want.order()) << i;
    EXPECT_EQ(last[i].a, want.a) << i;
    EXPECT_EQ(last[i].clock, want.clock) << i;
  }
  auto limited = load(p.words, p.start);
  std::uint64_t in_word_1 = 0, elsewhere = 0;
  limited->instruments.hook_first_word = limited->instruments.hook_last_word = 1;
  limited->instruments.before_order = [&](std::uint32_t slot) { ++(slot / 2 == 1 ? in_word_1 : elsewhere); };
  ASSERT_EQ(limited->run({777, 0}).reason, StopReason::OrderLimit);
  std::uint64_t want = 0;
  for (const auto& e : seen) want += e.slot / 2 == 1;
  EXPECT_EQ(in_word_1, want);
  EXPECT_GT(in_word_1, 0u);
  EXPECT_EQ(elsewhere, 0u);
}

// The fenced loop bounds the orders by the time, so a profile with an order
// of no time runs counted; the limits stop on the same orders either way.
TEST(Loops, AProfileWithAnOrderOfNoTimeStopsOnTheSameOrders) {
  Profile p = distinct_profile();
  p.transfer = 0;
  for (const Program& prog : programs()) {
    SCOPED_TRACE(prog.name);
    for (const std::uint64_t limit : {std::uint64_t{1}, std::uint64_t{2049}, std::uint64_t{5000}, prog.orders}) {
      auto fast = load(prog.words, prog.start, p);
      auto slow = load(prog.words, prog.start, p);
      slow->instruments.before_order = [](std::uint32_t) {};
      const Stop a = fast->run({limit, 0});
      const Stop b = slow->run({limit, 0});
      EXPECT_EQ(a.reason, b.reason) << limit;
      expect_same(*fast, *slow, "no-time profile");
    }
  }
}

}  // namespace
}  // namespace maniac::test
