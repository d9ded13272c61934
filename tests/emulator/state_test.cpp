// Saved state: save, restore and continue must end bit-identical (memory,
// registers, clock, devices, read-around counters and time ledger) to a run
// that never stopped, wherever the stop falls.
#include "emulator/state.hpp"

#include <gtest/gtest.h>

#include "emulator/files/input_error.hpp"
#include "emulator/files/sealed_file.hpp"
#include "emulator/files/text_lines.hpp"

namespace maniac {
namespace {

// Reads 16 tape words into 0144.. by rewriting INP's address (no index
// registers), writes them to the drum, reads them back to 0170.., prints two.
Image tape_drum_program() {
  Image im;
  auto w = [&](std::uint32_t at, Order l, Order r) { im.set(at, make_word(l, r)); };
  auto o = [](Op op, std::uint32_t a) { return Order{static_cast<std::uint8_t>(op), static_cast<std::uint16_t>(a)}; };
  w(0, o(Op::TapeRead, 100), o(Op::Load, 91));
  w(1, o(Op::Add, 92), o(Op::Store, 91));
  w(2, o(Op::StoreAddrLeft, 0), o(Op::Sub, 93));
  w(3, o(Op::JumpPlusLeft, 4), o(Op::JumpLeft, 0));
  w(4, o(Op::Load, 94), o(Op::DrumWrite, 100));
  w(5, o(Op::Load, 94), o(Op::DrumRead, 120));
  w(6, o(Op::PrintWord, 120), o(Op::PrintChar, 10));
  w(7, o(Op::PrintWord, 135), o(Op::PrintChar, 11));
  w(8, o(Op::LoadR, 120), o(Op::Mul, 135));
  w(9, o(Op::Halt, 0), o(Op::Halt, 0));
  im.set(91, 100);
  im.set(92, 1);
  im.set(93, 116);
  im.set(94, (Word{16} << 20) | 5);  // 16 words at drum address 5
  return im;
}

Machine loaded(ReadAroundPolicy policy) {
  Machine m(find_profile("maniac"));
  m.load(tape_drum_program());
  for (int i = 0; i < 16; ++i) m.tape.words.push_back((Word{i + 1} << 30) - 7 * i);
  m.read_around = ReadAround(m.profile(), policy);
  return m;
}

TEST(SavedState, ProgramRunsAsWritten) {
  Machine m = loaded(ReadAroundPolicy::Off);
  const Stop stop = m.run({});
  ASSERT_EQ(stop.reason, StopReason::Halt) << stop.detail;
  EXPECT_EQ(m.memory[120], m.tape.words[0]);
  EXPECT_EQ(m.memory[135], m.tape.words[15]);
  EXPECT_EQ(m.drum.words[5 + 15], m.tape.words[15]);
  EXPECT_EQ(m.printer.output, octal_word(m.tape.words[0]) + " " + octal_word(m.tape.words[15]) + "\n");
}

class SaveRestoreContinue : public ::testing::TestWithParam<ReadAroundPolicy> {};

TEST_P(SaveRestoreContinue, IsBitIdenticalWhereverTheStopFalls) {
  Machine whole = loaded(GetParam());
  ASSERT_EQ(whole.run({}).reason, StopReason::Halt);
  for (std::uint64_t split = 1; split < whole.orders; ++split) {
    Machine first = loaded(GetParam());
    ASSERT_EQ(first.run({split, 0}).reason, StopReason::OrderLimit);
    Machine second = parse_state("split.state", format_state(first));
    ASSERT_TRUE(second == first) << "restored state differs at split " << split;
    ASSERT_EQ(second.run({}).reason, StopReason::Halt);
    ASSERT_TRUE(second == whole) << "continued run differs, split after " << split << " orders";
    EXPECT_EQ(format_state(second), format_state(whole));
  }
}

INSTANTIATE_TEST_SUITE_P(Policies, SaveRestoreContinue,
                         ::testing::Values(ReadAroundPolicy::Off, ReadAroundPolicy::Count));

TEST(SavedState, RejectsATruncatedOrCorruptedFile) {
  Machine m = loaded(ReadAroundPolicy::Off);
  m.run({20, 0});
  const std::string text = format_state(m);
  const std::string body = text.substr(0, text.rfind("checksum "));
  const auto message = [](const std::string& name, const std::string& contents) {
    try {
      parse_state(name, contents);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THROW(parse_state("empty.state", ""), InputError);
  // Cut anywhere, or changed in a single digit: rejected before anything is read.
  for (const std::size_t cut : {text.size() / 3, text.size() / 2, text.size() - 1})
    EXPECT_NE(message("cut.state", text.substr(0, cut)).find("ends without its checksum line"), std::string::npos) << cut;
  std::string flipped = text;
  flipped[flipped.find("clock ") + 6] ^= 1;
  EXPECT_NE(message("flipped.state", flipped).find("flipped.state:"), std::string::npos);
  EXPECT_NE(message("flipped.state", flipped).find("does not match the contents"), std::string::npos);
  // A file sealed after a bad edit is read entry by entry, and the entry named.
  std::string corrupt = body;
  corrupt.replace(corrupt.find("clock "), 7, "clock x");
  EXPECT_NE(message("corrupt.state", seal(corrupt)).find("corrupt.state:"), std::string::npos);
  EXPECT_NE(message("corrupt.state", seal(corrupt)).find("clock"), std::string::npos);
  EXPECT_NE(message("unknown.state", seal(body + "bogus 1\n")).find("unknown entry \"bogus\""), std::string::npos);
  // Found by fuzz_machine_files: a profile path that does not exist.
  std::string missing = body;
  missing.replace(missing.find("profile maniac"), 14, "profile mania/c");
  EXPECT_EQ(message("missing.state", seal(missing)),
            "missing.state:2:9: error: profile \"mania/c\" cannot be used (expected a profile name or a readable profile file)");
}

// The read-around seed (what a restart begins from) and the overflows by the
// slot of their order were not saved: a restored machine restarted with seed 1
// and reported no overflow by address.
TEST(SavedState, KeepsTheReadAroundSeedAndTheOverflowsBySlot) {
  Machine m = loaded(ReadAroundPolicy::Off);
  constexpr std::uint64_t kSeed = 0xfedcba9876543210ull;  // both halves, the high bit set
  m.read_around = ReadAround(m.profile(), ReadAroundPolicy::Inject, 1e-3, kSeed);
  ASSERT_EQ(m.run({20, 0}).reason, StopReason::OrderLimit);
  m.overflows_at[5] = 3;
  m.overflows_at[kSlots] = 1;
  const std::string text = format_state(m);
  const Machine back = parse_state("kept.state", text);
  EXPECT_EQ(back.read_around.seed(), kSeed);
  EXPECT_TRUE(back.read_around.restarted(back.profile()) == m.read_around.restarted(m.profile()));
  EXPECT_EQ(back.overflows_at, m.overflows_at);
  EXPECT_EQ(format_state(back), text);
  // A state written before they were kept: the defaults then, seed 1 and no overflows.
  std::string old = text.substr(0, text.rfind("checksum "));
  for (const std::string entry : {"read-around-seed ", "overflow-at ", "overflow-at "}) {
    const std::size_t at = old.find("\n" + entry);
    ASSERT_NE(at, std::string::npos) << entry;
    old.erase(at + 1, old.find('\n', at + 1) - at);
  }
  const Machine before = parse_state("old.state", seal(old));
  EXPECT_EQ(before.read_around.seed(), 1u);
  EXPECT_EQ(before.overflows_at, (std::array<std::uint64_t, kSlots + 1>{}));
  EXPECT_EQ(before.memory, back.memory);  // everything else as saved
  EXPECT_EQ(before.clock, back.clock);
  EXPECT_EQ(before.read_around.accesses(), back.read_around.accesses());
  // A bad entry is named.
  try {
    parse_state("bad.state", seal(old + "overflow-at 5000 1\n"));
    ADD_FAILURE() << "accepted a slot past memory";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.state:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("slot"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace maniac

namespace maniac {
namespace {

TEST(Machine, ResetKeepsTheReadAroundConfiguration) {
  Machine m(find_profile("maniac"));
  m.read_around = ReadAround(m.profile(), ReadAroundPolicy::Inject, 1e-3, 42);
  m.load(tape_drum_program());
  EXPECT_EQ(m.read_around.policy(), ReadAroundPolicy::Inject);
  EXPECT_EQ(m.read_around.error_rate(), 1e-3);
  EXPECT_EQ(m.read_around.seed(), 42u);
}

TEST(Machine, AnInterruptStopsTheFastLoopBetweenChunks) {
  Machine m(find_profile("maniac"));
  Image im;
  im.set(0, make_word({static_cast<std::uint8_t>(Op::JumpLeft), 0}, {0, 0}));  // a loop with no end
  m.load(im);
  m.interrupt = true;
  const Stop stop = m.run({});
  EXPECT_EQ(stop.reason, StopReason::Interrupted);
  EXPECT_FALSE(m.interrupt);
  EXPECT_GT(m.orders, 0u);
  // Limits still hold exactly across chunks.
  Machine n(find_profile("maniac"));
  n.load(im);
  EXPECT_EQ(n.run({10'000'000, 0}).reason, StopReason::OrderLimit);
  EXPECT_EQ(n.orders, 10'000'000u);
  const Nanoseconds before = n.clock;
  EXPECT_EQ(n.run({0, 1'000'000'000}).reason, StopReason::TimeLimit);
  EXPECT_GE(n.clock, before + 1'000'000'000);
  EXPECT_LT(n.clock, before + 1'000'000'000 + n.profile().fetch + n.profile().transfer);
}

TEST(Machine, SetProfileKeepsAnAlreadyFetchedRightOrder) {
  // 0: STOR 0 (the left order rewrites its own word) | ADD 2; then HALT.
  Machine m(find_profile("maniac"));
  Image im;
  im.set(0, make_word({static_cast<std::uint8_t>(Op::Store), 0}, {static_cast<std::uint8_t>(Op::Add), 2}));
  im.set(1, make_word({0, 0}, {0, 0}));
  im.set(2, 5);
  m.load(im);
  m.a = 0;  // storing 0 turns word 0 into HALT | HALT
  ASSERT_EQ(m.run({1, 0}).reason, StopReason::OrderLimit);
  m.set_profile(find_profile("ias"));
  ASSERT_EQ(m.run({1, 0}).reason, StopReason::OrderLimit);
  EXPECT_EQ(m.a, 5);  // the old right order (ADD 2) ran
}

}  // namespace
}  // namespace maniac
