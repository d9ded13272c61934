// The trace and the monitor's history show the order that runs: after a left
// order stores into its own word, the right order that runs is the old one,
// fetched with its pair (the order buffer), not the one now in memory.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "emulator/monitor_history.hpp"
#include "emulator/trace.hpp"
#include "tests/emulator/machine_fixture.hpp"

namespace maniac::test {
namespace {

// 1: LOAD 4 | JMPL 2; 2: STOR 2 | ADD 5; 3: HALT. Word 4 (stored over word 2)
// holds `new_right` as its right order; 5 is five. The STOR rewrites word 2,
// yet the ADD already fetched runs: A ends as word 4 + 5.
std::map<unsigned, Word> self_store(Order new_right) {
  return {{1, W(O(Op::Load, 4), O(Op::JumpLeft, 2))},
          {2, W(O(Op::Store, 2), O(Op::Add, 5))},
          {3, W(O(Op::Halt))},
          {4, W(O(Op::Store, 2), new_right)},
          {5, 5}};
}

std::vector<std::string> traced(Machine& m) {
  std::vector<std::string> lines;
  m.instruments.before_order = [&](std::uint32_t slot) { lines.push_back(trace_line(m, slot)); };
  EXPECT_EQ(run_all(m).reason, StopReason::Halt);
  return lines;
}

TEST(Trace, ShowsTheBufferedRightOrderAfterALeftOrderRewritesItsWord) {
  auto m = load(self_store(O(Op::LoadNeg, 5)), L(1));
  const std::vector<std::string> lines = traced(*m);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[2].substr(0, 19), "0002 L  STOR   0002");
  EXPECT_EQ(lines[3].substr(0, 19), "0002 R  ADD    0005") << lines[3];
  // The machine ran the ADD (A rose by 5) while memory holds the LOADN.
  EXPECT_EQ(m->a, arith::add(m->memory[4], 5).value);
  EXPECT_EQ(order_at(m->memory[2], true).code, static_cast<unsigned>(Op::LoadNeg));
  // Once run, the slot shows memory's order again.
  EXPECT_EQ(disassemble_order(m->order_to_run(Rt(2))), "LOADN  0005");
}

TEST(Trace, AnIllegalNewRightOrderIsNotShownBeforeItRuns) {
  // The stored word's right half is a code outside the order code (0200, a
  // negative number's sign bit): the ADD still runs and the trace says so.
  auto m = load(self_store(raw(0200, 0)), L(1));
  const std::vector<std::string> lines = traced(*m);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[3].substr(0, 19), "0002 R  ADD    0005") << lines[3];
  EXPECT_EQ(disassemble_order(m->order_to_run(Rt(2))), "?200 0000");
}

TEST(Trace, TheHistoryRecordsTheBufferedRightOrder) {
  auto m = load(self_store(O(Op::LoadNeg, 5)), L(1));
  monitor::History history(16);
  m->instruments.history = &history;
  ASSERT_EQ(run_all(*m).reason, StopReason::Halt);
  const auto entries = history.last(16);
  ASSERT_EQ(entries.size(), 5u);
  EXPECT_EQ(monitor::History::format(entries[3]).substr(0, 19), "0002 R  ADD    0005");
}

}  // namespace
}  // namespace maniac::test
