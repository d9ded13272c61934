// The profile's [semantics]: the places where Planning and Coding (1947)
// and the later reading of the IAS order code (Stallings, IASSim) differ,
// each a named machine choice (docs/machine.md, "Machine choices").
#include <gtest/gtest.h>

#include "emulator/files/atomic_file.hpp"
#include "tests/emulator/machine_fixture.hpp"
#include "tests/emulator/profile_error.hpp"

namespace maniac::test {
namespace {

Profile with(void (*choose)(Semantics&)) {
  Profile p = ias();
  choose(p.semantics);
  return p;
}

// One order at word 0 (left), operand at 0100; returns the machine after it.
std::unique_ptr<Machine> after(const Profile& p, Order o, Word a, Word r, Word m100, Word m0101 = 0) {
  auto m = load({{0, W(o, O(Op::Halt))}, {0100, m100}, {0101, m0101}}, 0, p);
  m->a = a;
  m->r = r;
  m->step(1);
  return m;
}

TEST(Semantics, TheShippedProfilesFollowPlanningAndCodingOnRoundingAndStallingsOnTheRest) {
  for (const Profile* p : {&ias(), &maniac_profile()}) {
    EXPECT_EQ(p->semantics.multiply, arith::Rounding::Round) << p->name;
    EXPECT_EQ(p->semantics.address_store, AddressSource::RightEnd) << p->name;
    EXPECT_EQ(p->semantics.shifts, ShiftCodes::LeftIs20) << p->name;
    EXPECT_EQ(p->semantics.order_layout, OrderLayout::OperationFirst) << p->name;
  }
  // The native models' arithmetic (word.hpp's default) is the profiles' choice.
  EXPECT_EQ(arith::kMultiplyRounding, ias().semantics.multiply);
}

TEST(Semantics, ABadChoiceIsRefusedWithItsLocationAndTheChoices) {
  const std::string good = read_file(profile_directory() + "/ias.toml");
  std::string bad = good;
  bad.replace(bad.find("value = \"round\""), 15, "value = \"floor\"");
  EXPECT_NE(profile_error(bad).find("'semantics.multiply' = \"floor\" is not a choice of the model (expected \"round\" or \"truncate\")"),
            std::string::npos) << profile_error(bad);
  EXPECT_EQ(profile_error(bad).rfind("p.toml:", 0), 0u) << profile_error(bad);
  std::string layout = good;
  layout.replace(layout.find("\"operation-first\""), 17, "\"address-first\"");
  EXPECT_NE(profile_error(layout).find("does not run"), std::string::npos) << profile_error(layout);
  std::string missing = good.substr(0, good.find("[semantics]"));
  EXPECT_NE(profile_error(missing).find("missing key 'semantics.multiply'"), std::string::npos) << profile_error(missing);
  std::string number = good;
  number.replace(number.find("value = \"20-left\""), 17, "value = 20");
  EXPECT_NE(profile_error(number).find("'semantics.shifts.value' is not a string"), std::string::npos) << profile_error(number);
}

// P&C order 11: "adding one to digit 40, and effecting the resulting carries";
// R's sign digit made equal to its first digit, so R holds the correction.
TEST(Semantics, MultiplyRoundsAsPlanningAndCodingOrTruncates) {
  const Profile round = with([](Semantics& s) { s.multiply = arith::Rounding::Round; });
  const Profile truncate = with([](Semantics& s) { s.multiply = arith::Rounding::Truncate; });
  // 3 * 2^-39 times 1/2: the product is 1.5 units of A's last place.
  const Word three = 3, half = Word{1} << 38;
  auto r = after(round, O(Op::Mul, 0100), 0, half, three);
  EXPECT_EQ(r->a, 2);               // 1.5 rounds up
  EXPECT_EQ(r->r, -(Word{1} << 38));  // the correction: -1/2 unit, R's sign 1 = its first digit
  auto t = after(truncate, O(Op::Mul, 0100), 0, half, three);
  EXPECT_EQ(t->a, 1);
  EXPECT_EQ(t->r, Word{1} << 38);   // the low digits, sign 0
  // 1.25 units: the same A either way; R keeps what is left.
  auto r2 = after(round, O(Op::Mul, 0100), 0, Word{1} << 37, 5);
  EXPECT_EQ(r2->a, 1);
  EXPECT_EQ(r2->r, Word{1} << 37);
  // Negative: -1.5 units rounds to -1 (halves up), correction -1/2.
  auto r3 = after(round, O(Op::Mul, 0100), 0, half, -3);
  EXPECT_EQ(r3->a, -1);
  EXPECT_EQ(r3->r, -(Word{1} << 38));
  auto t3 = after(truncate, O(Op::Mul, 0100), 0, half, -3);
  EXPECT_EQ(t3->a, -2);
  EXPECT_EQ(t3->r, Word{1} << 38);
  // (-1) * (-1) overflows under both.
  EXPECT_TRUE(after(round, O(Op::Mul, 0100), 0, kWordMin, kWordMin)->overflow);
  EXPECT_TRUE(after(truncate, O(Op::Mul, 0100), 0, kWordMin, kWordMin)->overflow);
}

// P&C Table II, order 18: "the 12 digits 9 to 20 (from the left) in the
// accumulator"; 19: digits 29 to 40. A position mark x * 2^-19 + y * 2^-39 (P&C 8.2).
TEST(Semantics, Order18TakesAsDigits9To20UnderPlanningAndCoding) {
  const Profile pc = with([](Semantics& s) { s.address_store = AddressSource::PlanningAndCoding; });
  const Word mark = static_cast<Word>((std::uint64_t{0123} << 20) | 0456);
  const Word target = W(O(Op::Add, 0), O(Op::Sub, 0));
  auto left_pc = after(pc, O(Op::StoreAddrLeft, 0100), mark, 0, target);
  EXPECT_EQ(left_pc->memory[0100], W(O(Op::Add, 0123), O(Op::Sub, 0)));
  auto right_pc = after(pc, O(Op::StoreAddrRight, 0100), mark, 0, target);
  EXPECT_EQ(right_pc->memory[0100], W(O(Op::Add, 0), O(Op::Sub, 0456)));
  auto left = after(ias(), O(Op::StoreAddrLeft, 0100), mark, 0, target);
  EXPECT_EQ(left->memory[0100], W(O(Op::Add, 0456), O(Op::Sub, 0)));
  // The rewritten order runs with its new address (the decoded slot follows).
  auto m = load({{0, W(O(Op::StoreAddrLeft, 1), O(Op::JumpLeft, 1))}, {1, W(O(Op::Load, 0), O(Op::Halt))}, {0100, 7}}, 0, pc);
  m->a = static_cast<Word>(std::uint64_t{0100} << 20);
  ASSERT_EQ(run_all(*m).reason, StopReason::Halt);
  EXPECT_EQ(m->a, 7);
}

// P&C's left shift, a place at a time: A's digit after the sign into R's right end.
Word shift_into_by_steps(Word r, Word a, unsigned n) {
  std::uint64_t rb = bits(r), ab = bits(a);
  for (unsigned i = 0; i < n; ++i) {
    const std::uint64_t digit = (ab >> 38) & 1;
    ab = (ab << 1) & kWordMask;
    rb = ((rb << 1) | digit) & kWordMask;
  }
  return from_bits(rb);
}

// P&C 7.2: "The form of 20 is a right shift ... 21 is a left shift ... the
// extreme left digit (after the sign digit) in the accumulator is not lost,
// but transferred into the register ... inserted there at the extreme right".
TEST(Semantics, ShiftCodesAsPlanningAndCodingNumbersThem) {
  const Profile pc = with([](Semantics& s) { s.shifts = ShiftCodes::RightIs20; });
  const Word a = static_cast<Word>(0x1234567890 & ((std::uint64_t{1} << 38) - 1)), r = -12345;
  auto right = after(pc, raw(20, 3), a, r, 0);
  EXPECT_EQ(right->a, a >> 3);
  EXPECT_EQ(right->r, r);
  auto left = after(pc, raw(21, 3), a, r, 0);
  EXPECT_EQ(left->a, arith::shift_left(a, 3).value);
  EXPECT_EQ(left->r, shift_into_by_steps(r, a, 3));
  EXPECT_NE(left->r, r);
  // The default: 20 left, 21 right, R untouched.
  auto iassim = after(ias(), raw(20, 3), a, r, 0);
  EXPECT_EQ(iassim->a, arith::shift_left(a, 3).value);
  EXPECT_EQ(iassim->r, r);
  // The time is a shift's, by the count, whichever way it goes.
  EXPECT_EQ(left->clock, ias().fetch + ias().shift + 3 * ias().shift_per_place);
  EXPECT_EQ(right->clock, left->clock);
}

TEST(Semantics, TheLeftShiftIntoRAgainstOnePlaceAtATime) {
  Rng g(2024);
  for (int i = 0; i < 20000; ++i) {
    const Word a = g.word(), r = g.word();
    const unsigned n = static_cast<unsigned>(g.below(8) == 0 ? g.below(4096) : g.below(90));
    ASSERT_EQ(arith::shift_into(r, a, n), shift_into_by_steps(r, a, n < 200 ? n : 200)) << a << " " << r << " " << n;
  }
}

}  // namespace
}  // namespace maniac::test
