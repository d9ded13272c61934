// emulator/files/text_lines: a printout's word read back (parse_octal_word),
// the one reader the printout declarations and the programs' drivers share,
// against the writer octal_word.
#include "emulator/files/text_lines.hpp"

#include <gtest/gtest.h>

#include <string>

namespace maniac {
namespace {

TEST(ParseOctalWord, ReadsBackEveryWordOctalWordWrites) {
  for (const std::uint64_t b : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{0377}, kWordMask >> 1, (kWordMask >> 1) + 1, kWordMask}) {
    const Word w = from_bits(b);
    Word back = 12345;
    ASSERT_TRUE(parse_octal_word(octal_word(w), back)) << octal_word(w);
    EXPECT_EQ(back, w) << octal_word(w);
  }
}

TEST(ParseOctalWord, SignBitIsTheWordsNegativeHalf) {
  Word w = 0;
  ASSERT_TRUE(parse_octal_word("17777777777777", w));  // 2^40 - 1: all ones
  EXPECT_EQ(w, from_bits(kWordMask));
  EXPECT_LT(w, 0);
  ASSERT_TRUE(parse_octal_word("07777777777777", w));
  EXPECT_GT(w, 0);
}

TEST(ParseOctalWord, RefusesWhatPrwDoesNotPrint) {
  Word w = 77;
  EXPECT_FALSE(parse_octal_word("", w));
  EXPECT_FALSE(parse_octal_word("0000000000000", w));    // 13 digits
  EXPECT_FALSE(parse_octal_word("000000000000000", w));  // 15 digits
  EXPECT_FALSE(parse_octal_word("00000000000008", w));   // not octal
  EXPECT_FALSE(parse_octal_word("0000000000000x", w));
  EXPECT_FALSE(parse_octal_word("-0000000000001", w));
  EXPECT_FALSE(parse_octal_word("20000000000000", w));   // 2^40: more than 40 bits
  EXPECT_FALSE(parse_octal_word("77777777777777", w));
  EXPECT_EQ(w, 77) << "a refused text leaves the word alone";
}

}  // namespace
}  // namespace maniac
