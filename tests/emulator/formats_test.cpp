// The machine's text formats: images, tapes and drums are read with located
// errors, and written so that they read back the same.
#include <gtest/gtest.h>

#include "emulator/devices.hpp"
#include "emulator/drum.hpp"
#include "emulator/image.hpp"
#include "emulator/files/input_error.hpp"

namespace maniac {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ImageFormat, RoundTrips) {
  Image im;
  im.set(0, make_word({1, 0144}, {5, 0145}));
  im.set(01777, -1);
  im.start_word = 3;
  im.start_right = true;
  im.symbols.push_back({"loop", 012});
  EXPECT_EQ(parse_image("x.img", format_image(im)), im);
}

// Version 2: a label on a right order keeps its half (sym NAME VALUE R), so
// the monitor stops at that order; version 1 images, without halves, still read.
TEST(ImageFormat, SymbolsKeepTheirHalf) {
  Image im;
  im.set(014, make_word({1, 0144}, {5, 0145}));
  im.symbols.push_back({"loop", 014});
  im.symbols.push_back({"ptens", 014, true});
  const std::string text = format_image(im);
  EXPECT_NE(text.find("maniac-image 2\n"), std::string::npos);
  EXPECT_NE(text.find("sym loop 0014\nsym ptens 0014 R\n"), std::string::npos) << text;
  EXPECT_EQ(parse_image("x.img", text), im);
  const Image old = parse_image("old.img", "maniac-image 1\nsym ptens 0014\n0014 1\n");
  ASSERT_EQ(old.symbols.size(), 1u);
  EXPECT_FALSE(old.symbols[0].right);
  EXPECT_EQ(error_of([] { parse_image("old.img", "maniac-image 1\nsym ptens 0014 R\n"); }),
            "old.img:2:16: error: line has 4 fields (expected sym NAME VALUE)");
  EXPECT_EQ(error_of([] { parse_image("a.img", "maniac-image 2\nsym ptens 0014 L\n"); }),
            "a.img:2:16: error: half \"L\" (expected R (a left half is written without one))");
  EXPECT_EQ(error_of([] { parse_image("a.img", "maniac-image 2\nsym ptens 0014 R R\n"); }),
            "a.img:2:16: error: line has 5 fields (expected sym NAME VALUE [R])");
}

TEST(ImageFormat, ReportsTheFirstBadLine) {
  EXPECT_EQ(error_of([] { parse_image("a.img", "maniac-image 1\n0000 00000000000001\n2000 0\n"); }),
            "a.img:3:1: error: address 2000 is too large (expected below 2000 octal)");
  EXPECT_EQ(error_of([] { parse_image("a.img", "maniac-image 1\n0001 18\n"); }),
            "a.img:2:7: error: '8' in word \"18\" (expected octal digits 0-7)");
  EXPECT_EQ(error_of([] { parse_image("a.img", "maniac-image 1\n0001 1\n0001 2\n"); }),
            "a.img:3:1: error: address 0001 given twice (expected each address once)");
  EXPECT_EQ(error_of([] { parse_image("a.img", "maniac-image 3\n"); }),
            "a.img:1:1: error: header is \"maniac-image 3\" (expected \"maniac-image 2\" or \"maniac-image 1\")");
  EXPECT_EQ(error_of([] { parse_image("a.img", ""); }), "a.img: error: file is empty (expected a header line \"maniac-image 2\")");
  EXPECT_EQ(error_of([] { parse_image("a.img", "maniac-image 1\n0001 20000000000000\n"); }),
            "a.img:2:6: error: word 20000000000000 is too large (expected below 20000000000000 octal)");
  EXPECT_EQ(error_of([] { parse_image("a.img", "maniac-image 1\n0001\n"); }),
            "a.img:2:1: error: line has 1 field (expected ADDRESS WORD, both octal)");
  EXPECT_EQ(error_of([] { parse_image("a.img", std::string("maniac-image 1\n0001 1\x01\n")); }),
            "a.img:2:7: error: control character 0x01 (expected printable text)");
}

TEST(TapeFormat, ReadsWordsInOrder) {
  const Tape t = parse_tape("t.tape", "maniac-tape 1\n; comment\n1\n7777777777777 ; seven\n17777777777777\n");
  ASSERT_EQ(t.words.size(), 3u);
  EXPECT_EQ(t.words[0], 1);
  EXPECT_EQ(t.words[2], -1);
  EXPECT_EQ(parse_tape("t.tape", format_tape(t)), t);
  EXPECT_EQ(error_of([] { parse_tape("t.tape", "maniac-tape 1\n1 2\n"); }),
            "t.tape:2:3: error: line has 2 fields (expected one word (octal) a line)");
}

TEST(DrumFormat, ChecksCapacity) {
  const Drum d = parse_drum("d.drum", "maniac-drum 1\n000005 3\n", 8);
  EXPECT_EQ(d.words[5], 3);
  EXPECT_EQ(parse_drum("d.drum", format_drum(d), 8), d);
  EXPECT_EQ(error_of([] { parse_drum("d.drum", "maniac-drum 1\n10 3\n", 8); }),
            "d.drum:2:1: error: drum address 10 is too large (expected below 10 octal)");
}

}  // namespace
}  // namespace maniac
