// Two edges of the machine: a start at a right order, and bit errors that
// read-around injects, which hooks must see as they see a store.
#include <gtest/gtest.h>

#include "emulator/run_report.hpp"
#include "tests/emulator/machine_fixture.hpp"

namespace maniac::test {
namespace {

TEST(RunReport, SectionsAreTheSecUnderscoreLabelsOnly) {
  // One spelling (docs/assembly.md, "Program sections"): a `sec.NAME` symbol
  // (the 1953 programs' images once carried one beside each label) is an
  // ordinary symbol and opens no section; nor does a symbol past memory.
  const std::vector<Symbol> symbols = {{"sec_main", 0}, {"loop", 3}, {"sec.old", 020}, {"sec_data", 040}, {"sec_far", 02000}};
  const std::vector<Section> sections = sections_of(symbols);
  ASSERT_EQ(sections.size(), 2u);
  EXPECT_EQ(sections[0].name, "main");
  EXPECT_EQ(sections[0].first_word, 0u);
  EXPECT_EQ(sections[1].name, "data");
  EXPECT_EQ(sections[1].first_word, 040u);
}

TEST(Machine, StartingAtARightOrderFetchesItsWord) {
  // 0: LOAD 1 | HALT, entered at the right order.
  auto m = machine();
  m->load(image_of({{0, W(O(Op::Load, 1), O(Op::Halt))}, {1, 7}}, Rt(0)));
  EXPECT_EQ(m->clock, ias().fetch);  // charged by the start itself
  ASSERT_EQ(run_all(*m).reason, StopReason::Halt);
  EXPECT_EQ(m->clock, ias().fetch + ias().halt);
  EXPECT_EQ(m->orders, 1u);
  const Breakdown b = m->breakdown();
  EXPECT_EQ(b.fetches, 1u);
  EXPECT_EQ(b.fetch_time, ias().fetch);
  EXPECT_EQ(b.total(), m->clock);
  EXPECT_EQ(b.slot_time[Rt(0)], ias().fetch + ias().halt);
  // The same right order reached by a jump costs the same fetch.
  auto j = load({{0, W(O(Op::Load, 1), O(Op::Halt))}, {1, 7}, {2, W(O(Op::JumpRight, 0))}}, L(2));
  ASSERT_EQ(run_all(*j).reason, StopReason::Halt);
  EXPECT_EQ(j->clock - (ias().fetch + ias().transfer), m->clock);
  // A start at a left order charges nothing before its first order.
  m->load(image_of({{0, W(O(Op::Halt))}}, L(0)));
  EXPECT_EQ(m->clock, 0);
}

TEST(Machine, InjectedBitErrorsReachTheAccessHook) {
  // 0: LOAD 1 | JMPL 0 forever: the program never writes, so until read-around
  // flips a bit the hook sees no write; the order that meets the first error
  // must report it (the flipped word may itself be code).
  auto m = load({{0, W(O(Op::Load, 1), O(Op::JumpLeft, 0))}, {1, 7}}, L(0), maniac_profile());
  m->read_around = ReadAround(m->profile(), ReadAroundPolicy::Inject, 1e-3, 7);
  std::uint64_t writes = 0;
  m->instruments.on_access = [&](std::uint32_t, bool write) { writes += write ? 1 : 0; };
  while (m->read_around.injected() == 0 && m->orders < 100'000) {
    m->step(1);
    if (m->read_around.injected() == 0) {
      ASSERT_EQ(writes, 0u);
    }
  }
  ASSERT_GT(m->read_around.injected(), 0u);
  EXPECT_GE(writes, m->read_around.injected());
}

// The breakpoints' flags count what is set, so any() answers without a scan.
TEST(SlotFlags, AnyFollowsSetAndClear) {
  SlotFlags f;
  EXPECT_FALSE(f.any());
  f.set(7);
  f.set(7);  // twice: still one
  f.set(kSlots);
  EXPECT_TRUE(f.test(7) && f.test(kSlots) && !f.test(6));
  f.set(7, false);
  EXPECT_TRUE(f.any());
  f.set(kSlots, false);
  f.set(3, false);  // never set
  EXPECT_FALSE(f.any());
  f.set(3);
  f.reset();
  EXPECT_FALSE(f.any() || f.test(3));
}

// Overflows are counted by the order that overflowed, so a program that
// relies on the adder's wrap can tell its own wraps from a real overflow.
TEST(Machine, OverflowsAreCountedByOrder) {
  // 0: LOAD big | ADD big (0.75 + 0.75 wraps, each pass); 1: LOAD cnt | SUB one;
  // 2: STOR cnt | JGEL 0 (three passes); 3: LOADN min (-(-1) wraps) | HALT.
  auto m = load({{0, W(O(Op::Load, 4), O(Op::Add, 4))},
                 {1, W(O(Op::Load, 5), O(Op::Sub, 6))},
                 {2, W(O(Op::Store, 5), O(Op::JumpPlusLeft, 0))},
                 {3, W(O(Op::LoadNeg, 7), O(Op::Halt))},
                 {4, Word{3} << 37},
                 {5, 2},
                 {6, 1},
                 {7, kWordMin}});
  ASSERT_EQ(run_all(*m).reason, StopReason::Halt);
  EXPECT_EQ(m->overflows, 4u);
  EXPECT_EQ(m->overflows_at[Rt(0)], 3u);
  EXPECT_EQ(m->overflows_at[L(3)], 1u);
  EXPECT_EQ(describe_overflows(*m, 8), "overflows by order (2 orders):\n"
                                       "  0000 R  ADD    0004            3\n"
                                       "  0003 L  LOADN  0007            1\n");
  EXPECT_EQ(describe_overflows(*m, 1), "overflows by order (2 orders):\n"
                                       "  0000 R  ADD    0004            3\n"
                                       "  (1 more order)\n");
  m->reset();
  EXPECT_EQ(m->overflows_at[Rt(0)], 0u);
  EXPECT_EQ(describe_overflows(*m, 8), "");
}

}  // namespace
}  // namespace maniac::test
