// Orders' semantics, by hand-worked examples: the edges the recorded cases
// cannot show on their own (stops and what they leave, control running off
// the end, the order register of a self-rewriting pair, the tape running out).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "emulator/run_report.hpp"
#include "emulator/state.hpp"
#include "tests/emulator/machine_fixture.hpp"

namespace maniac::test {
namespace {

constexpr Word kHalf = Word{1} << 38;

// Runs one order at 0L with the given registers and operand at 0100.
struct One {
  std::unique_ptr<Machine> m;
  Stop stop;
};
One one(Order o, Word a, Word r = 0, Word x = 0, bool stop_on_overflow = false) {
  One t{load({{0, W(o, O(Op::Halt))}, {0100, x}}), {}};
  t.m->a = a;
  t.m->r = r;
  t.m->stop_on_overflow = stop_on_overflow;
  t.stop = t.m->step(1);
  return t;
}

TEST(OrderSemantics, LoadsAndSignsOfTheMostNegativeNumber) {
  EXPECT_EQ(one(O(Op::Load, 0100), 0, 0, kWordMin).m->a, kWordMin);
  auto neg = one(O(Op::LoadNeg, 0100), 0, 0, kWordMin);  // -(-1) = +1 leaves the word: wraps to -1
  EXPECT_EQ(neg.m->a, kWordMin);
  EXPECT_TRUE(neg.m->overflow);
  auto abs = one(O(Op::LoadAbs, 0100), 0, 0, kWordMin);
  EXPECT_EQ(abs.m->a, kWordMin);
  EXPECT_TRUE(abs.m->overflow);
  auto negabs = one(O(Op::LoadNegAbs, 0100), 0, 0, kWordMin);  // -|-1| = -1 fits
  EXPECT_EQ(negabs.m->a, kWordMin);
  EXPECT_FALSE(negabs.m->overflow);
  EXPECT_EQ(one(O(Op::LoadNegAbs, 0100), 0, 0, 5).m->a, -5);
  EXPECT_EQ(one(O(Op::LoadAbs, 0100), 0, 0, -1).m->a, 1);
  EXPECT_EQ(one(O(Op::LoadNeg, 0100), 0, 0, 0).m->a, 0);
}

TEST(OrderSemantics, AddAndSubtractOverflowWrapAndSetTheIndicator) {
  auto a = one(O(Op::Add, 0100), kWordMax, 0, 1);
  EXPECT_EQ(a.m->a, kWordMin);
  EXPECT_TRUE(a.m->overflow);
  EXPECT_EQ(a.m->overflows, 1u);
  EXPECT_EQ(a.stop.reason, StopReason::OrderLimit);  // no stop unless asked
  auto s = one(O(Op::Sub, 0100), 0, 0, kWordMin);  // 0 - (-1) = +1
  EXPECT_EQ(s.m->a, kWordMin);
  EXPECT_TRUE(s.m->overflow);
  auto fits = one(O(Op::Sub, 0100), -1, 0, kWordMin);  // -2^-39 + 1 fits
  EXPECT_EQ(fits.m->a, kWordMax);
  EXPECT_FALSE(fits.m->overflow);
  auto addm = one(O(Op::AddAbs, 0100), kWordMin, 0, kWordMin);  // -1 + |-1| = 0
  EXPECT_EQ(addm.m->a, 0);
  EXPECT_FALSE(addm.m->overflow);
  auto subm = one(O(Op::SubAbs, 0100), 0, 0, kWordMin);  // 0 - |-1| = -1 fits
  EXPECT_EQ(subm.m->a, kWordMin);
  EXPECT_FALSE(subm.m->overflow);
  auto subm2 = one(O(Op::SubAbs, 0100), -1, 0, kWordMin);
  EXPECT_TRUE(subm2.m->overflow);
}

TEST(OrderSemantics, OverflowStopNamesTheOrderAndLeavesControlAfterIt) {
  auto m = load({{0, W(O(Op::Load, 0100), O(Op::Add, 0100))}, {1, W(O(Op::Halt))}, {0100, kHalf}});
  m->stop_on_overflow = true;
  const Stop s = run_all(*m);
  EXPECT_EQ(s.reason, StopReason::Overflow);
  EXPECT_EQ(s.slot, Rt(0));
  EXPECT_EQ(m->control, L(1));  // the order is done; continuing goes on after it
  EXPECT_EQ(m->a, kWordMin);   // 1/2 + 1/2 wrapped
  EXPECT_EQ(m->orders, 2u);
  EXPECT_EQ(exit_code(s.reason), 12);
  EXPECT_EQ(run_all(*m).reason, StopReason::Halt);  // and it can go on
}

TEST(OrderSemantics, MultiplyGivesTheDoubleLengthProduct) {
  // 1/2 * 1/2 = 1/4: A = 1/4, R = 0.
  auto q = one(O(Op::Mul, 0100), 99, kHalf, kHalf);
  EXPECT_EQ(q.m->a, Word{1} << 37);
  EXPECT_EQ(q.m->r, 0);
  // 2^-39 * 2^-39 = 2^-78: all in R's last bit.
  auto tiny = one(O(Op::Mul, 0100), 99, 1, 1);
  EXPECT_EQ(tiny.m->a, 0);
  EXPECT_EQ(tiny.m->r, 1);
  // -2^-39 * 2^-39 = -2^-78: rounded (Planning and Coding, the profiles'
  // choice), A = 0 and R = -1, the signed correction (semantics_test.cpp has
  // the truncated form, A = -2^-39, R = 2^39 - 1).
  auto negtiny = one(O(Op::Mul, 0100), 99, -1, 1);
  EXPECT_EQ(negtiny.m->a, 0);
  EXPECT_EQ(negtiny.m->r, -1);
  // (-1) * (-1) = +1 leaves the word.
  auto big = one(O(Op::Mul, 0100), 99, kWordMin, kWordMin);
  EXPECT_TRUE(big.m->overflow);
  EXPECT_EQ(big.m->a, kWordMin);
  EXPECT_EQ(big.m->r, 0);
  // (-1) * 1/2 = -1/2 exactly.
  auto m = one(O(Op::Mul, 0100), 99, kHalf, kWordMin);
  EXPECT_EQ(m.m->a, -kHalf);
  EXPECT_EQ(m.m->r, 0);
  EXPECT_FALSE(m.m->overflow);
}

TEST(OrderSemantics, DivideQuotientToRRemainderToA) {
  // (1/4) / (3/4) = 1/3: q = trunc(2^37 * 2^39 / (3 * 2^37)) = trunc(2^39 / 3).
  auto d = one(O(Op::Div, 0100), Word{1} << 37, 0, Word{3} << 37);
  EXPECT_EQ(d.m->r, (Word{1} << 39) / 3);
  EXPECT_EQ(d.m->a, ((Word{1} << 39) % 3) << 37);
  // Remainder takes the dividend's sign.
  auto n = one(O(Op::Div, 0100), -(Word{1} << 37), 0, Word{3} << 37);
  EXPECT_EQ(n.m->r, -((Word{1} << 39) / 3));
  EXPECT_EQ(n.m->a, -(((Word{1} << 39) % 3) << 37));
  // -1/2 / 1/2 = -1 exactly fits.
  auto e = one(O(Op::Div, 0100), -kHalf, 0, kHalf);
  EXPECT_EQ(e.stop.reason, StopReason::OrderLimit);
  EXPECT_EQ(e.m->r, kWordMin);
  EXPECT_EQ(e.m->a, 0);
}

TEST(OrderSemantics, DivideCheckStopsAtTheOrderAndLeavesTheRegisters) {
  for (Word divisor : {Word{0}, kHalf, Word{1} << 37, -(Word{1} << 37), Word{-1}}) {
    SCOPED_TRACE(divisor);
    auto d = one(O(Op::Div, 0100), kHalf, 12345, divisor);  // |quotient| >= 1, or no divisor
    EXPECT_EQ(d.stop.reason, StopReason::DivideCheck);
    EXPECT_EQ(d.stop.slot, L(0));
    EXPECT_EQ(d.m->control, L(0));
    EXPECT_EQ(d.m->a, kHalf);
    EXPECT_EQ(d.m->r, 12345);
    EXPECT_EQ(d.m->orders, 1u);
    EXPECT_EQ(d.m->clock, ias().fetch + ias().divide);  // the order's time is charged
    EXPECT_NE(d.stop.detail.find(divisor == 0 ? "zero" : "does not fit"), std::string::npos) << d.stop.detail;
  }
}

TEST(OrderSemantics, ShiftsPastTheWord) {
  auto l40 = one(O(Op::ShiftLeft, 40), 1);
  EXPECT_EQ(l40.m->a, 0);
  EXPECT_TRUE(l40.m->overflow);
  auto l40z = one(O(Op::ShiftLeft, 40), 0);
  EXPECT_FALSE(l40z.m->overflow);
  auto l39 = one(O(Op::ShiftLeft, 39), -1);  // -2^-39 * 2^39 = -1 fits
  EXPECT_EQ(l39.m->a, kWordMin);
  EXPECT_FALSE(l39.m->overflow);
  auto l1 = one(O(Op::ShiftLeft, 1), kHalf);
  EXPECT_EQ(l1.m->a, kWordMin);
  EXPECT_TRUE(l1.m->overflow);
  EXPECT_EQ(one(O(Op::ShiftLeft, 1), -kHalf).m->a, kWordMin);
  EXPECT_EQ(one(O(Op::ShiftRight, 40), -7).m->a, -1);
  EXPECT_EQ(one(O(Op::ShiftRight, 4095), kWordMin).m->a, -1);
  EXPECT_EQ(one(O(Op::ShiftRight, 4095), kWordMax).m->a, 0);
  EXPECT_EQ(one(O(Op::ShiftRight, 1), -1).m->a, -1);  // toward minus infinity
  EXPECT_EQ(one(O(Op::ShiftRight, 2), -5).m->a, -2);
  EXPECT_EQ(one(O(Op::ShiftRight, 39), kWordMin).m->a, -1);
}

TEST(OrderSemantics, AddressStoresTakeTheLowTwelveBitsOfA) {
  const Word target = W(O(Op::Add, 0), O(Op::Sub, 0));
  auto l = one(O(Op::StoreAddrLeft, 0100), from_bits(0xFFFFFFF123ull), 0, target);
  EXPECT_EQ(l.m->memory[0100], W(O(Op::Add, 0x123), O(Op::Sub, 0)));
  auto r = one(O(Op::StoreAddrRight, 0100), from_bits(0xFFFFFFFABCull), 0, target);
  EXPECT_EQ(r.m->memory[0100], W(O(Op::Add, 0), O(Op::Sub, 0xABC)));
}

TEST(OrderSemantics, ConditionalJumpsTakeZeroAsPlus) {
  for (Word a : {Word{0}, Word{1}, kWordMax}) {
    EXPECT_EQ(one(O(Op::JumpPlusLeft, 0200), a).m->control, L(0200)) << a;
    EXPECT_EQ(one(O(Op::JumpPlusRight, 0200), a).m->control, Rt(0200)) << a;
  }
  for (Word a : {Word{-1}, kWordMin}) {
    EXPECT_EQ(one(O(Op::JumpPlusLeft, 0200), a).m->control, Rt(0)) << a;
    EXPECT_EQ(one(O(Op::JumpPlusRight, 0200), a).m->control, Rt(0)) << a;
  }
}

TEST(OrderSemantics, AddressBeyondMemoryIsAStopNotAWrap) {
  for (Order o : {O(Op::Load, 02000), O(Op::Store, 07777), O(Op::JumpLeft, 02000), O(Op::JumpPlusRight, 03000),
                  O(Op::Mul, 02001), O(Op::DrumRead, 04000), O(Op::TapeRead, 02000)}) {
    SCOPED_TRACE(kOrders[o.code].mnemonic);
    auto t = one(o, 0, 0, 0);
    EXPECT_EQ(t.stop.reason, StopReason::AddressOutOfRange);
    EXPECT_EQ(t.stop.slot, L(0));
    EXPECT_EQ(t.m->control, L(0));
    EXPECT_EQ(t.m->memory[0], W(o, O(Op::Halt)));
    EXPECT_EQ(t.m->memory[0100 % 1024], 0);
    EXPECT_NE(t.stop.detail.find(kOrders[o.code].mnemonic), std::string::npos) << t.stop.detail;
    EXPECT_NE(t.stop.detail.find(fmt::format("{:04o}", o.address)), std::string::npos) << t.stop.detail;
  }
  // Shift counts and printer codes are not addresses: no range stop.
  EXPECT_EQ(one(O(Op::ShiftRight, 02000), 5).stop.reason, StopReason::OrderLimit);
}

TEST(OrderSemantics, IllegalOperationCodesStop) {
  for (unsigned code : {27u, 28u, 0100u, 0377u}) {
    for (bool right : {false, true}) {
      auto m = load({{0, right ? W(O(Op::Load, 0100), raw(code, 5)) : W(raw(code, 5), O(Op::Halt))}});
      const Stop s = run_all(*m);
      EXPECT_EQ(s.reason, StopReason::IllegalOrder) << code;
      EXPECT_EQ(s.slot, right ? Rt(0) : L(0));
      EXPECT_EQ(m->control, s.slot);
      EXPECT_NE(s.detail.find(fmt::format("{:03o}", code)), std::string::npos) << s.detail;
      EXPECT_EQ(exit_code(s.reason), 10);
    }
  }
  // A printer code off the printer is illegal too.
  auto p = one(O(Op::PrintChar, 42), 0);
  EXPECT_EQ(p.stop.reason, StopReason::IllegalOrder);
  EXPECT_EQ(p.m->printer.output, "");
}

TEST(OrderSemantics, ControlRunningPastWord1023Stops) {
  auto m = load({{01776, W(O(Op::Load, 0100), O(Op::Add, 0100))}, {01777, W(O(Op::Add, 0100), O(Op::Add, 0100))},
                 {0100, 3}},
                L(01776));
  const Stop s = run_all(*m);
  EXPECT_EQ(s.reason, StopReason::AddressOutOfRange);
  EXPECT_EQ(s.slot, kSlots);  // 2000L: the slot after the last
  EXPECT_EQ(m->orders, 4u);   // all four orders ran; nothing ran at 2000
  EXPECT_EQ(m->a, 12);
  EXPECT_EQ(m->clock, 2 * ias().fetch + 4 * ias().add_type);
  EXPECT_NE(s.detail.find("past the last word"), std::string::npos) << s.detail;
}

TEST(OrderSemantics, HaltStopsAfterItselfAndCanBeContinued) {
  auto m = load({{0, W(O(Op::Load, 0100), O(Op::Halt, 07777))}, {1, W(O(Op::Add, 0100), O(Op::Halt))}, {0100, 3}});
  Stop s = run_all(*m);
  EXPECT_EQ(s.reason, StopReason::Halt);
  EXPECT_EQ(s.slot, Rt(0));
  EXPECT_EQ(m->control, L(1));
  EXPECT_EQ(exit_code(s.reason), 0);
  s = run_all(*m);
  EXPECT_EQ(s.reason, StopReason::Halt);
  EXPECT_EQ(s.slot, Rt(1));
  EXPECT_EQ(m->a, 6);
  EXPECT_EQ(m->orders, 4u);
}

TEST(OrderSemantics, TapeEndStopsBeforeTheOrderAndResumes) {
  auto m = load({{0, W(O(Op::TapeRead, 0100), O(Op::TapeRead, 0101))}, {1, W(O(Op::Halt))}});
  m->tape.words = {11};
  Stop s = run_all(*m);
  EXPECT_EQ(s.reason, StopReason::TapeEnd);
  EXPECT_EQ(s.slot, Rt(0));
  EXPECT_EQ(m->orders, 1u);  // the second INP did not execute
  EXPECT_EQ(m->clock, ias().fetch + ias().tape_word);
  EXPECT_EQ(m->memory[0100], 11);
  m->tape.words.push_back(-22);
  s = run_all(*m);
  EXPECT_EQ(s.reason, StopReason::Halt);
  EXPECT_EQ(m->memory[0101], -22);
  EXPECT_EQ(m->orders, 3u);
  EXPECT_EQ(m->clock, 2 * ias().fetch + 2 * ias().tape_word + ias().halt);
}

TEST(OrderSemantics, PrinterOrders) {
  auto m = load({{0, W(O(Op::PrintWord, 0100), O(Op::PrintChar, 11))},
                 {1, W(O(Op::PrintChar, 16), O(Op::PrintChar, 12))},
                 {2, W(O(Op::PrintWord, 0101), O(Op::Halt))},
                 {0100, kWordMin},
                 {0101, -1}});
  EXPECT_EQ(run_all(*m).reason, StopReason::Halt);
  EXPECT_EQ(m->printer.output, "10000000000000\nA-17777777777777");
}

TEST(OrderSemantics, RToAAndLoadR) {
  auto m = load({{0, W(O(Op::LoadR, 0100), O(Op::RToA))}, {1, W(O(Op::Halt))}, {0100, kWordMin}});
  run_all(*m);
  EXPECT_EQ(m->a, kWordMin);
  EXPECT_EQ(m->r, kWordMin);
}

// A left order that rewrites its own word: the right order was already in the
// order register (both came with one fetch), so the OLD right order runs once;
// the new one runs the next time control comes round.
//   0: LOAD new    | JMPL 10
//   10: STOR 10    | LOAD 20     <- replaced by new = HALT | LOAD 21
//   11: STOR 30    | JMPL 10
std::map<unsigned, Word> self_rewrite_program() {
  return {{0, W(O(Op::Load, 040), O(Op::JumpLeft, 10))},
          {10, W(O(Op::Store, 10), O(Op::Load, 20))},
          {11, W(O(Op::Store, 30), O(Op::JumpLeft, 10))},
          {20, 1111},
          {21, 2222},
          {040, W(O(Op::Halt), O(Op::Load, 21))}};
}
void expect_old_right_order_ran(Machine& m, std::uint64_t orders_before) {
  const Stop s = run_all(m);
  EXPECT_EQ(s.reason, StopReason::Halt);
  EXPECT_EQ(s.slot, L(10));
  EXPECT_EQ(m.memory[30], 1111) << "the right order that came with the fetch must run, not the new one";
  EXPECT_EQ(m.memory[10], W(O(Op::Halt), O(Op::Load, 21)));
  EXPECT_EQ(m.orders - orders_before, 7u);
}

TEST(SelfRewrite, LeftOrderRewritingItsOwnWordRunsTheOldRightOrderOnce) {
  auto m = load(self_rewrite_program());
  expect_old_right_order_ran(*m, 0);
  const Profile& p = ias();
  EXPECT_EQ(m->clock, 4 * p.fetch + 2 * p.add_type + 2 * p.transfer + 2 * p.store + p.halt);
}

// The same after word 10 has been written once before (by the monitor, or by
// any store): the old right order must still run once.
TEST(SelfRewrite, OldRightOrderRunsOnceEvenWhenTheWordWasWrittenBefore) {
  auto m = load(self_rewrite_program());
  m->write(10, m->memory[10]);  // same contents; its orders are re-read when next executed
  expect_old_right_order_ran(*m, 0);
}
TEST(SelfRewrite, OldRightOrderRunsOnceAfterAnEarlierStoreIntoTheWord) {
  auto prog = self_rewrite_program();
  // 0: LOAD 10 | STOR 10  (store word 10's own contents back)   1: LOAD new | JMPL 10
  prog[0] = W(O(Op::Load, 10), O(Op::Store, 10));
  prog[1] = W(O(Op::Load, 040), O(Op::JumpLeft, 10));
  auto m = load(prog);
  m->step(2);
  expect_old_right_order_ran(*m, 2);
}

// The IAS way: the left order modifies its own word's right address.
TEST(SelfRewrite, StarIntoItsOwnWordTakesEffectNextTimeRound) {
  // 0: LOAD c21   | JMPL 10
  // 10: STAR 10   | ADD 20       <- becomes ADD 21
  // 11: STOR 30   | LOAD 31
  // 12: ADD one   | STOR 31       count in 31
  // 13: SUB two   | JGEL 14
  // 14/15 ... second time round: halt after
  auto m = load({{0, W(O(Op::Load, 040), O(Op::JumpLeft, 10))},
                 {10, W(O(Op::StoreAddrRight, 10), O(Op::Add, 20))},
                 {11, W(O(Op::Store, 30), O(Op::Load, 31))},
                 {12, W(O(Op::Add, 041), O(Op::Store, 31))},
                 {13, W(O(Op::Sub, 042), O(Op::JumpPlusLeft, 14))},
                 {14, W(O(Op::Load, 30), O(Op::Halt))},
                 {15, W(O(Op::Halt))},
                 {20, 1000},
                 {21, 2000},
                 {040, 21},
                 {041, 1},
                 {042, 2}});
  // First pass: A = 21 + M[20] = 1021, stored in 30; count 1; 1 - 2 < 0 falls to 13R... which is JGEL not taken,
  // then 14L LOAD 30 and halt. The ADD ran with the old address 20.
  Stop s = run_all(*m);
  EXPECT_EQ(s.reason, StopReason::Halt);
  EXPECT_EQ(m->memory[30], 1021);
  EXPECT_EQ(m->memory[10], W(O(Op::StoreAddrRight, 10), O(Op::Add, 21)));
  // Second time round the new address is used.
  m->control = L(0);
  s = run_all(*m);
  EXPECT_EQ(m->memory[30], 21 + 2000);
}

TEST(SelfRewrite, WriteFromOutsideIsSeenByTheNextExecution) {
  auto m = load({{0, W(O(Op::Load, 0100), O(Op::Halt))}, {0100, 5}, {0101, 7}});
  run_all(*m);
  EXPECT_EQ(m->a, 5);
  m->write(0, W(O(Op::Load, 0101), O(Op::Halt)));
  m->control = L(0);
  run_all(*m);
  EXPECT_EQ(m->a, 7);
}

// A drum read over the word being executed: the old right order still runs once.
TEST(SelfRewrite, DrumReadOverItsOwnWord) {
  auto m = load({{0, W(O(Op::Load, 040), O(Op::JumpLeft, 10))},
                 {10, W(O(Op::DrumRead, 10), O(Op::Load, 20))},
                 {11, W(O(Op::Store, 30), O(Op::JumpLeft, 10))},
                 {20, 1111},
                 {21, 2222},
                 {040, 1 << 20}});  // one word from drum address 0
  m->drum.words[0] = W(O(Op::Halt), O(Op::Load, 21));
  EXPECT_EQ(run_all(*m).reason, StopReason::Halt);
  EXPECT_EQ(m->memory[30], 1111);
  EXPECT_EQ(m->memory[10], W(O(Op::Halt), O(Op::Load, 21)));
}

// How the 1953 programs step through a table: a whole order word stored over
// code that has run, with the same operations and new addresses. The next
// run of the word takes the new addresses (the loop patches the decoded
// slots instead of decoding again); a shift's new count, which its time
// depends on, is decoded again and timed by it.
//   0: JMPL 10    10: <old word>, its right order JMPL 1    1: LOAD 40 | STOR 10
//   2: LOAD 102 | JMPL 10       3: HALT       40: <new word>, its right order JMPL 3
std::unique_ptr<Machine> rewritten(Word old_word, Word new_word) {
  return load({{0, W(O(Op::JumpLeft, 10))},
               {1, W(O(Op::Load, 040), O(Op::Store, 10))},
               {2, W(O(Op::Load, 0102), O(Op::JumpLeft, 10))},
               {3, W(O(Op::Halt))},
               {10, old_word},
               {040, new_word},
               {0100, 5},
               {0101, 7},
               {0102, 3}});
}
TEST(SelfRewrite, AStoredOrderWithTheSameOperationTakesItsNewAddress) {
  auto m = rewritten(W(O(Op::Load, 0100), O(Op::JumpLeft, 1)), W(O(Op::Load, 0101), O(Op::JumpLeft, 3)));
  EXPECT_EQ(run_all(*m).reason, StopReason::Halt);
  EXPECT_EQ(m->a, 7);  // LOAD 101, not LOAD 100
  EXPECT_EQ(m->orders, 10u);
}
TEST(SelfRewrite, AStoredShiftWithANewCountIsTimedByIt) {
  auto m = rewritten(W(O(Op::ShiftLeft, 1), O(Op::JumpLeft, 1)), W(O(Op::ShiftLeft, 5), O(Op::JumpLeft, 3)));
  EXPECT_EQ(run_all(*m).reason, StopReason::Halt);
  EXPECT_EQ(m->a, 3 << 5);
  const Profile& p = m->profile();
  EXPECT_EQ(m->breakdown().class_time[static_cast<int>(TimeClass::Shift)],
            order_time(p, Op::ShiftLeft, 1) + order_time(p, Op::ShiftLeft, 5));
}

// A stop at the old right order names that order, not what the word now holds
// (found by fuzz_machine_run: the new word's code was looked up in the order
// table). 0: STOR 0 | STAR 2000 (A, the new word 0, holds an unknown code).
// Also after the stop's machine is saved and read again, before the order ran.
TEST(SelfRewrite, StopAtTheOldRightOrderNamesIt) {
  const Word unknown = W(raw(0123, 5), raw(0123, 5));
  for (bool via_state : {false, true}) {
    SCOPED_TRACE(via_state ? "through a saved state" : "one run");
    auto m = load({{0, W(O(Op::Store, 0), O(Op::StoreAddrRight, 02000))}});
    m->a = unknown;
    if (via_state) {
      const Stop before = m->step(1);
      EXPECT_EQ(before.reason, StopReason::OrderLimit);
      // The stop before it names the order that will run there, not the word's new right half.
      EXPECT_NE(describe_stop(*m, before).find("at 0000 R (STAR   2000)"), std::string::npos) << describe_stop(*m, before);
      *m = parse_state("buffered.state", format_state(*m));
    }
    const Stop s = run_all(*m);
    EXPECT_EQ(s.reason, StopReason::AddressOutOfRange);
    EXPECT_EQ(s.slot, Rt(0));
    EXPECT_EQ(m->memory[0], unknown);
    EXPECT_NE(s.detail.find("STAR 2000"), std::string::npos) << s.detail;
    // And the stop once it ran names the order that ran, not the word's new right half.
    EXPECT_NE(describe_stop(*m, s).find("at 0000 R (STAR   2000)"), std::string::npos) << describe_stop(*m, s);
  }
  // An illegal right order buffered the same way names its own code.
  auto m = load({{0, W(O(Op::Store, 0), raw(0177, 5))}});
  m->a = W(O(Op::Halt), raw(0123, 5));
  const Stop s = run_all(*m);
  EXPECT_EQ(s.reason, StopReason::IllegalOrder);
  EXPECT_NE(s.detail.find("177"), std::string::npos) << s.detail;
}

}  // namespace
}  // namespace maniac::test
