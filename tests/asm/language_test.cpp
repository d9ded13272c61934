// The assembly language feature by feature: each test assembles a few lines
// and checks the words, halves and messages that the manual promises.
#include <gtest/gtest.h>

#include "asm/decimal.hpp"
#include "asm/disassembler.hpp"
#include "asm/listing.hpp"
#include "emulator/orders.hpp"
#include "test_support.hpp"

#include "emulator/charset.hpp"

namespace maniac::assembly {
namespace {

using testing::assemble_text;
using testing::errors_of;

Word word_at(const Assembly& a, unsigned address) { return a.image().words[address]; }
Order left(const Assembly& a, unsigned address) { return order_at(word_at(a, address), false); }
Order right(const Assembly& a, unsigned address) { return order_at(word_at(a, address), true); }
std::uint8_t code(Op op) { return static_cast<std::uint8_t>(op); }

void expect_ok(const Assembly& a) { ASSERT_TRUE(a.ok()) << format_diagnostics(a); }

TEST(Orders, EveryMnemonicAndNotationAssemblesToItsCode) {
  for (const OrderInfo& o : kOrders) {
    std::string operand;
    switch (o.operand) {
      case Operand::None: break;
      case Operand::Memory:
      case Operand::JumpTarget: operand = "12"; break;
      case Operand::Count: operand = "3"; break;
      case Operand::Character: operand = "'A'"; break;
    }
    const std::string by_mnemonic = std::string(o.mnemonic) + " " + operand + "\n";
    std::string by_notation(o.notation);
    if (const size_t x = by_notation.find('x'); x != std::string::npos) by_notation.replace(x, 1, operand);
    else if (!operand.empty()) by_notation += " " + operand;
    for (const std::string& text : {by_mnemonic, by_notation + "\n"}) {
      const Assembly a = assemble_text(text);
      expect_ok(a);
      EXPECT_EQ(left(a, 0).code, code(o.op)) << text;
      const unsigned expected = o.operand == Operand::None ? 0 : o.operand == Operand::Count ? 3 : o.operand == Operand::Character ? 16 : 12;
      EXPECT_EQ(left(a, 0).address, expected) << text;
    }
  }
}

// Stallings' (IASSim's) notation, the order table's third column, assembles
// to the same code as the mnemonic; LOADM (x) stays the mnemonic LOADM.
TEST(Orders, EveryStallingsFormAssemblesToItsCode) {
  for (const OrderInfo& o : kOrders) {
    if (o.stallings.find(' ') == std::string_view::npos) continue;
    std::string text(o.stallings);
    if (const size_t x = text.find('x'); x != std::string::npos) text.replace(x, 1, "12");
    for (const std::string& written : {text, [&] {
           std::string lower;
           for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
           return lower;
         }()}) {
      const Assembly a = assemble_text(written + "\n");
      expect_ok(a);
      EXPECT_EQ(left(a, 0).code, code(o.op)) << written;
      EXPECT_EQ(left(a, 0).address, o.stallings.find('x') == std::string_view::npos ? 0 : 12) << written;
    }
  }
  const Assembly a = assemble_text("x: LOAD M(x + 1)\nJUMP +M(x, 20:39)\nLOADM (x)\nSTOR M(x,28:39)\n");
  expect_ok(a);
  EXPECT_EQ(left(a, 0).code, code(Op::Load));
  EXPECT_EQ(left(a, 0).address, 1);
  EXPECT_EQ(right(a, 0).code, code(Op::JumpPlusRight));
  EXPECT_EQ(left(a, 1).code, code(Op::LoadAbs));
  EXPECT_EQ(right(a, 1).code, code(Op::StoreAddrRight));
}

TEST(Orders, MnemonicsIgnoreCaseAndNotationIgnoresSpaces) {
  const Assembly a = assemble_text("load 5\nS( 5 ) -> Ac -\n");
  expect_ok(a);
  EXPECT_EQ(left(a, 0).code, code(Op::Load));
  EXPECT_EQ(right(a, 0).code, code(Op::LoadNeg));
  EXPECT_EQ(right(a, 0).address, 5);
}

TEST(Orders, WordPrinterNotationWinsOverCharacterNotation) {
  const Assembly a = assemble_text("S(7)->P\n' '->P\n");
  expect_ok(a);
  EXPECT_EQ(left(a, 0).code, code(Op::PrintWord));
  EXPECT_EQ(right(a, 0).code, code(Op::PrintChar));
  EXPECT_EQ(right(a, 0).address, 10);  // space
}

TEST(Orders, ShiftCountDefaultsToOne) {
  const Assembly a = assemble_text("LSH\nRSH 0\nL\nR 7\n");
  expect_ok(a);
  EXPECT_EQ(left(a, 0).address, 1);
  EXPECT_EQ(right(a, 0).address, 0);
  EXPECT_EQ(left(a, 1).code, code(Op::ShiftLeft));
  EXPECT_EQ(left(a, 1).address, 1);
  EXPECT_EQ(right(a, 1).code, code(Op::ShiftRight));
  EXPECT_EQ(right(a, 1).address, 7);
}

TEST(Orders, PrinterCharactersMapByThePrinterTable) {
  const Assembly a = assemble_text("PRC '0'\nPRC '9'\nPRC ' '\nPRC '\\n'\nPRC '-'\nPRC '+'\nPRC '.'\nPRC ','\nPRC 'A'\nPRC 'Z'\n");
  expect_ok(a);
  const unsigned expected[] = {0, 9, 10, 11, 12, 13, 14, 15, 16, 41};
  for (unsigned i = 0; i < 10; ++i) EXPECT_EQ(order_at(word_at(a, i / 2), i % 2).address, expected[i]) << i;
}

TEST(Charset, IsThePrintersTable) {
  EXPECT_EQ(charset::code_of('Q'), 16u + 16u);
  EXPECT_EQ(charset::character(11), '\n');
  EXPECT_FALSE(charset::code_of('a'));
}

TEST(Halves, OrdersPackLeftThenRight) {
  const Assembly a = assemble_text("a: LOAD 1\nb: ADD 2\nc: SUB 3\n");
  expect_ok(a);
  EXPECT_EQ(word_at(a, 0), make_word({code(Op::Load), 1}, {code(Op::Add), 2}));
  EXPECT_EQ(word_at(a, 1), make_word({code(Op::Sub), 3}, kPadOrder));  // the end is padded
}

TEST(Halves, JmpAndJgeChooseByTheTargetsHalf) {
  const Assembly a = assemble_text("l: LOAD 1\nr: ADD 2\nJMP l\nJMP r\nJGE l\nJGE r\nJMP 5\nJMP 5:R\n");
  expect_ok(a);
  EXPECT_EQ(left(a, 1).code, code(Op::JumpLeft));
  EXPECT_EQ(right(a, 1).code, code(Op::JumpRight));
  EXPECT_EQ(left(a, 2).code, code(Op::JumpPlusLeft));
  EXPECT_EQ(right(a, 2).code, code(Op::JumpPlusRight));
  EXPECT_EQ(left(a, 3).code, code(Op::JumpLeft));
  EXPECT_EQ(right(a, 3).code, code(Op::JumpRight));
  EXPECT_EQ(right(a, 3).address, 5);
}

TEST(Halves, ExplicitHalfMustAgreeWithTheLabel) {
  EXPECT_EQ(errors_of("LOAD 1\nr: ADD 2\nJMPL r\n"),
            "test.mas:3:6: error: JMPL works on the left half, but its target is a right half (write :L to mean the "
            "other half, or let JMP choose)\n"
            "JMPL r\n"
            "     ^\n"
            "1 error\n");
  expect_ok(assemble_text("LOAD 1\nr: ADD 2\nJMPL r:L\n"));
}

TEST(Halves, ARightOrderLabelKeepsItsHalfInTheImage) {
  const Assembly a = assemble_text("top: LOAD n\nptens: ADD n\nHALT\nn: .word 1\n");
  expect_ok(a);
  const std::vector<Symbol>& s = a.image().symbols;
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0], (Symbol{"ptens", 0, true}));
  EXPECT_EQ(s[1], (Symbol{"top", 0, false}));
  EXPECT_EQ(s[2], (Symbol{"n", 2, false}));
  // The disassembler writes the label between the word's two orders, so it comes back on the right one.
  const std::string text = disassemble(a.image());
  EXPECT_NE(text.find("; 0000 L\nptens:\n"), std::string::npos) << text;
  const Assembly back = assemble_text(text);
  expect_ok(back);
  EXPECT_EQ(back.image(), a.image());
}

// .pair writes two orders as one data word: it starts a word, its label names
// the word (no half), a missing right order is the pad.
TEST(Data, PairWritesOrdersAsADataWord) {
  const Assembly a = assemble_text(
      "        LOAD  x\n"
      "tmpl:   .pair LOAD x | ADD y\n"
      "one:    .pair JMP tmpl\n"
      "        .pair S(y)->Ah- | STOR M(x)\n"
      "x:      .word 1\n"
      "y:      .word 2\n");
  expect_ok(a);
  EXPECT_EQ(word_at(a, 0), make_word({code(Op::Load), 4}, kPadOrder));
  EXPECT_EQ(word_at(a, 1), make_word({code(Op::Load), 4}, {code(Op::Add), 5}));
  EXPECT_EQ(word_at(a, 2), make_word({code(Op::JumpLeft), 1}, kPadOrder));
  EXPECT_EQ(word_at(a, 3), make_word({code(Op::Sub), 5}, {code(Op::Store), 4}));
  for (const Symbol& s : a.image().symbols) EXPECT_FALSE(s.right) << s.name;
  const SymbolInfo* tmpl = const_cast<Program&>(a.program).find("tmpl");
  ASSERT_NE(tmpl, nullptr);
  EXPECT_EQ(tmpl->value.half, Half::None);
  EXPECT_NE(errors_of(".pair\n").find("test.mas:1:1: error: .pair needs an order (.pair LOAD x | ADD y)"), std::string::npos);
  EXPECT_NE(errors_of(".pair LOAD 1 | ADD 2 | SUB 3\n").find("error: .pair takes two orders, separated by one |"), std::string::npos);
  EXPECT_NE(errors_of(".pair .word 3\n").find("error: .pair takes orders"), std::string::npos);
}

TEST(Conditionals, IfElseEndifByValuesKnownWhereRead) {
  const Assembly a = assemble_text(
      ".equ DEBUG, 1\n"
      ".equ N, DEBUG + 2\n"
      ".if N - 3\n"
      "        LOAD  1\n"
      ".else\n"
      "        ADD   2\n"
      ".endif\n"
      ".if DEBUG\n"
      "  .if 0\n"
      "        SUB   3\n"
      "  .else\n"
      "        STOR  4\n"
      "  .endif\n"
      ".endif\n"
      ".macro TWICE flag\n"
      ".if flag\n"
      "        ADD   5\n"
      ".endif\n"
      "        ADD   6\n"
      ".endm\n"
      "        TWICE 0\n"
      "        TWICE 1\n");
  expect_ok(a);
  EXPECT_EQ(word_at(a, 0), make_word({code(Op::Add), 2}, {code(Op::Store), 4}));
  EXPECT_EQ(word_at(a, 1), make_word({code(Op::Add), 6}, {code(Op::Add), 5}));
  EXPECT_EQ(left(a, 2).code, code(Op::Add));
  EXPECT_EQ(left(a, 2).address, 6);
  EXPECT_NE(errors_of(".endif\n").find("test.mas:1:1: error: .endif without .if"), std::string::npos);
  EXPECT_NE(errors_of(".if 1\nHALT\n").find("test.mas:1:1: error: .if without .endif"), std::string::npos);
  EXPECT_NE(errors_of(".if 1\n.else\n.else\n.endif\n").find("test.mas:3:1: error: .else twice"), std::string::npos);
  for (const char* text : {"x: .word 1\n.if x\n.endif\n", ".if x\n.endif\nx: .word 1\n", ".equ y, x\nx: .word 1\n.if y\n.endif\n"})
    EXPECT_NE(errors_of(text).find("is not an .equ defined above: expected numbers and .equ names defined above, not labels)"),
              std::string::npos)
        << errors_of(text);
  EXPECT_EQ(errors_of(".if 1\n.endif junk\n"), "test.mas:2:8: error: unexpected text after .endif\n.endif junk\n       ^~~~\n1 error\n");
}

TEST(Halves, LeftForcesANewWordWithThePadOrder) {
  const Assembly a = assemble_text("LOAD 1\n.left\nx: ADD 2\n");
  expect_ok(a);
  EXPECT_EQ(right(a, 0).code, kPadOrder.code);
  EXPECT_EQ(right(a, 0).address, kPadOrder.address);
  EXPECT_EQ(left(a, 1).code, code(Op::Add));
  EXPECT_EQ(a.image().symbols.size(), 1u);
  EXPECT_EQ(a.image().symbols[0].value, 1u);
}

TEST(Halves, DataAlwaysStartsAWord) {
  const Assembly a = assemble_text("LOAD d\nd: .word 7\n");
  expect_ok(a);
  EXPECT_EQ(left(a, 0).address, 1);
  EXPECT_EQ(word_at(a, 1), 7);
}

TEST(Halves, StaPicksTheAddressFieldByHalf) {
  const Assembly a = assemble_text("LOAD 1\nexit: JMPL 0\nSTA exit\n");
  expect_ok(a);
  EXPECT_EQ(left(a, 1).code, code(Op::StoreAddrRight));
  EXPECT_NE(errors_of(".word 0\nx: .word 0\nSTA x\n").find("STA cannot tell"), std::string::npos);
}

TEST(Expressions, ArithmeticOctalDotAndPrecedence) {
  const Assembly a = assemble_text(".equ A, 2 + 3 * 4\n.equ B, (2 + 3) * 4\n.equ C, -0o10 + 20\n.word A, B, C, . , .+1\n");
  expect_ok(a);
  EXPECT_EQ(word_at(a, 0), 14);
  EXPECT_EQ(word_at(a, 1), 20);
  EXPECT_EQ(word_at(a, 2), 12);
  EXPECT_EQ(word_at(a, 3), 0);  // '.' in a data list is the statement's first word
  EXPECT_EQ(word_at(a, 4), 1);
}

TEST(Expressions, LabelPlusNumberKeepsTheHalf) {
  const Assembly a = assemble_text("LOAD 0\nr: ADD 0\nJMP r+1\nJMP r-r\n");
  expect_ok(a);
  EXPECT_EQ(left(a, 1).code, code(Op::JumpRight));
  EXPECT_EQ(left(a, 1).address, 1);
  EXPECT_EQ(right(a, 1).code, code(Op::JumpLeft));
}

TEST(Expressions, EquMayNameLaterLabelsButNotItself) {
  expect_ok(assemble_text(".equ E, later + 1\nJMP E\nlater: HALT\n"));
  EXPECT_NE(errors_of(".equ A, B\n.equ B, A\nLOAD A\n").find("defined in terms of itself"), std::string::npos);
}

TEST(Data, FractionsRoundToNearestTiesAwayFromZero) {
  const Assembly a = assemble_text(".frac -0.375, 0.5, -1, 0\n"
                                   ".frac 0.0000000000009094947017729282379150390625\n"  // 2^-40: a tie
                                   ".frac -0.0000000000009094947017729282379150390625\n"
                                   ".frac 0.00000000000090949470177292823791503906249\n");
  expect_ok(a);
  EXPECT_EQ(word_at(a, 0), -(Word{3} << 36));
  EXPECT_EQ(word_at(a, 1), Word{1} << 38);
  EXPECT_EQ(word_at(a, 2), kWordMin);
  EXPECT_EQ(word_at(a, 3), 0);
  EXPECT_EQ(word_at(a, 4), 1);
  EXPECT_EQ(word_at(a, 5), -1);
  EXPECT_EQ(word_at(a, 6), 0);
}

TEST(Data, ExactDecimalAgreesWithTheWordLibraryAwayFromTies) {
  // from_fraction goes through a double; away from ties both must agree.
  const char* samples[] = {"0.1", "0.333333333333", "0.999", "0.125", "0.7071067811865476", "1e-3", "2.5e-1"};
  for (const char* s : samples) {
    for (bool negative : {false, true}) {
      Word expected = 0;
      ASSERT_TRUE(from_fraction((negative ? -1 : 1) * std::strtod(s, nullptr), expected));
      const DecimalResult r = decimal_to_word(s, negative, 0);
      ASSERT_TRUE(r.ok) << s;
      EXPECT_EQ(r.word, expected) << s;
    }
  }
}

TEST(Data, ScaledValues) {
  const Assembly a = assemble_text(".scaled 3.25, 4\n.scaled -0.5, -1\n.scaled 100, 7\n");
  expect_ok(a);
  Word w = 0;
  ASSERT_TRUE(from_scaled(3.25, 4, w));
  EXPECT_EQ(word_at(a, 0), w);
  EXPECT_EQ(word_at(a, 1), kWordMin);
  ASSERT_TRUE(from_scaled(100, 7, w));
  EXPECT_EQ(word_at(a, 2), w);
}

TEST(Data, WordsAddressesAndReservations) {
  const Assembly a = assemble_text(".word -1, 0o7777777777777\n.addr 0o1777\nr: .reserve 3\nafter: .word 1\n");
  expect_ok(a);
  EXPECT_EQ(word_at(a, 0), -1);
  EXPECT_EQ(bits(word_at(a, 1)), 07777777777777u);
  EXPECT_EQ(word_at(a, 2), 01777);
  EXPECT_FALSE(a.image().present.test(3));  // reserved words are zero and not written
  EXPECT_EQ(word_at(a, 6), 1);
}

TEST(Sections, TapeAndDrum) {
  const Assembly a = assemble_text("LOAD 0\n.tape\nt: .word 1, 2\n.frac 0.5\n.drum 0o100\nd: .word 5\n.memory\n.word 9\n");
  expect_ok(a);
  EXPECT_EQ(format_tape_file(a), "maniac-tape 1\n00000000000001\n00000000000002\n04000000000000\n");
  EXPECT_EQ(format_drum_file(a), "maniac-drum 1\n000100 00000000000005\n");
  EXPECT_EQ(word_at(a, 1), 9);  // memory resumes after the padded word
}

TEST(Sections, OrdersOnlyInMemory) {
  EXPECT_NE(errors_of(".tape\nLOAD 1\n").find("an order cannot go on the tape"), std::string::npos);
}

TEST(Start, DefaultsToWordZeroLeftAndTakesAHalf) {
  const Assembly a = assemble_text("LOAD 0\nmain: HALT\n.start main\n");
  expect_ok(a);
  EXPECT_EQ(a.image().start_word, 0u);
  EXPECT_TRUE(a.image().start_right);
}

TEST(Macros, ParametersAndLocalLabels) {
  const Assembly a = assemble_text(
      ".macro COUNTDOWN n\n"
      "@top:   LOAD n\n"
      "        JGE  @top\n"
      ".endm\n"
      "COUNTDOWN 5\n"
      "COUNTDOWN 6\n");
  expect_ok(a);
  EXPECT_EQ(word_at(a, 0), make_word({code(Op::Load), 5}, {code(Op::JumpPlusLeft), 0}));
  EXPECT_EQ(word_at(a, 1), make_word({code(Op::Load), 6}, {code(Op::JumpPlusLeft), 1}));
  EXPECT_TRUE(a.image().symbols.empty());  // locals are not the monitor's business
}

TEST(Macros, ErrorsInsideAnExpansionPointAtTheMacroAndTheCall) {
  EXPECT_EQ(errors_of(".macro M a\n  LOAD a\n.endm\n  M nowhere\n"),
            "test.mas:2:8: error: undefined symbol 'nowhere'\n"
            "  LOAD a\n"
            "       ^\n"
            "test.mas:4:3: note: in expansion of macro M\n"
            "1 error\n");
}

TEST(Macros, SubroutineLinkageConvention) {
  // The caller plants its return in the subroutine's exit order (docs/assembly.md).
  const Assembly a = assemble_text(
      ".macro CALL sub, exit\n"
      "        LOAD @link\n"
      "        STA  exit\n"
      "        JMP  sub\n"
      "@link:  .addr @back\n"
      "@back:\n"
      ".endm\n"
      "        CALL twice, twice_exit\n"
      "        HALT\n"
      "twice:  ADD 0\n"
      "twice_exit: JMPL 0\n");
  expect_ok(a);
  EXPECT_EQ(left(a, 0).code, code(Op::Load));
  EXPECT_EQ(left(a, 0).address, 2);
  EXPECT_EQ(right(a, 0).code, code(Op::StoreAddrLeft));  // twice_exit is word 4's left order
  EXPECT_EQ(right(a, 0).address, 4);
  EXPECT_EQ(left(a, 1).code, code(Op::JumpRight));  // twice is word 3's right order
  EXPECT_EQ(left(a, 1).address, 3);
  EXPECT_EQ(word_at(a, 2), 3);  // the return point: word 3, left
  EXPECT_EQ(left(a, 3).code, code(Op::Halt));
}

TEST(Includes, RelativeToTheIncludingFile) {
  const Assembly a = assemble_text(".include \"lib/a.mas\"\nLOAD x\n",
                                   {{"lib/a.mas", ".include \"b.mas\"\n"}, {"lib/b.mas", "x: .word 3\n"}});
  expect_ok(a);
  EXPECT_EQ(word_at(a, 0), 3);
  EXPECT_EQ(left(a, 1).address, 0);
}

TEST(Errors, AllErrorsOfAFileInOneRun) {
  const Assembly a = assemble_text("LAOD 1\nLOAD\nLOAD x\n.frac 2\n");
  EXPECT_EQ(a.diagnostics.size(), 4u) << format_diagnostics(a);
}

TEST(Listing, ShowsSymbolsMarksAndMemoryMap) {
  const Assembly a = assemble_text("x: LOAD y\nx: ADD y\n");
  const std::string listing = format_listing(a, true);
  EXPECT_NE(listing.find("redefined at test.mas:2"), std::string::npos) << listing;
  EXPECT_NE(listing.find("undefined"), std::string::npos) << listing;
  EXPECT_NE(listing.find("largest free block 0001-1777 (1023 words)"), std::string::npos) << listing;
}

TEST(Disassembler, ShowsOrdersAndData) {
  const Assembly a = assemble_text("loop: LOAD x\nJMP loop\nPRC '\\n'\nHALT\nx: .frac 0.5\n");
  expect_ok(a);
  const std::string text = disassemble(a.image());
  EXPECT_NE(text.find("JMPL   loop:L"), std::string::npos) << text;
  EXPECT_NE(text.find("PRC    '\\n'"), std::string::npos) << text;
  EXPECT_NE(text.find(".word  0o04000000000000"), std::string::npos) << text;
  const Assembly back = assemble_text(text);
  expect_ok(back);
  EXPECT_EQ(back.image(), a.image());
}

}  // namespace
}  // namespace maniac::assembly
