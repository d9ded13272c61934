// The printout declarations (emulator/printout.hpp): their grammar, their
// place in the image, and a printout read by them.
#include "emulator/printout.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "emulator/image.hpp"

namespace maniac {
namespace {

std::vector<PrintoutShape> shapes(std::initializer_list<const char*> texts) {
  std::vector<PrintoutShape> out;
  for (const char* t : texts) out.push_back(parse_printout_shape(t, {"decl", 1, 1}));
  return out;
}

std::string error_of(const std::string& text) {
  try {
    parse_printout_shape(text, {"p.mas", 7, 10});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PrintoutShape, ReadsAndWritesBack) {
  const PrintoutShape s = parse_printout_shape("cycle  E  E1:18 E2:-2 from 1 -- the energies", {});
  EXPECT_EQ(s.role, PrintoutShape::Role::Cycle);
  EXPECT_EQ(s.tag, "E");
  ASSERT_EQ(s.fields.size(), 2u);
  EXPECT_EQ(s.fields[1].name, "E2");
  EXPECT_EQ(s.fields[1].scale, -2);
  EXPECT_EQ(s.first_cycle, 1);
  EXPECT_EQ(s.note, "the energies");
  EXPECT_EQ(format_printout_shape(s), "cycle E E1:18 E2:-2 from 1 -- the energies");
  EXPECT_EQ(parse_printout_shape(format_printout_shape(s), {}), s);
  EXPECT_TRUE(parse_printout_shape("dump - x:6 y:6", {}).tag.empty());
}

TEST(PrintoutShape, ABadDeclarationIsLocatedAtItsWord) {
  // Column 10 is the declaration's first character: the bad word is 6 further on.
  EXPECT_EQ(error_of("cycle E E1 E2:18").substr(0, 12), "p.mas:7:18: ");
  EXPECT_NE(error_of("cycle E E1 E2:18").find("'E1' is not NAME:SCALE"), std::string::npos);
  EXPECT_NE(error_of("line E E1:18").find("'line' is no role"), std::string::npos);
  EXPECT_NE(error_of("stop - c:39").find("a stop line has a tag"), std::string::npos);
  EXPECT_NE(error_of("dump P").find("at least one field"), std::string::npos);
  EXPECT_NE(error_of("stop T c:39 from 2").find("only a cycle line"), std::string::npos);
  EXPECT_NE(error_of("cycle E E1:999").find("beyond"), std::string::npos);
  EXPECT_NE(error_of("cycle E E1:18 ; x").find("';'"), std::string::npos);
  EXPECT_NE(error_of("cycle 00000000000001 E1:18").find("cannot be a tag"), std::string::npos);
}

TEST(PrintoutShape, TwoDeclarationsOfOneLineConflict) {
  EXPECT_EQ(printout_conflict(shapes({"cycle E a:1 b:2", "dump P x:6 y:6", "stop T c:39"})), "");
  EXPECT_NE(printout_conflict(shapes({"stop T c:39", "stop T d:39"})), "");
  EXPECT_NE(printout_conflict(shapes({"cycle E a:1", "cycle F b:1"})), "");
  // An untagged cycle line and an unmarked dump of as many words: told apart by the dump's count.
  EXPECT_EQ(printout_conflict(shapes({"cycle - a:1 b:1", "dump - x:6 y:6"})), "");
}

TEST(PrintoutShape, TheImageKeepsThemInOrder) {
  Image image;
  image.printout = shapes({"cycle E E1:18 E2:18 -- energies", "dump P x:6 y:6"});
  image.set(3, 5);
  const std::string text = format_image(image);
  EXPECT_NE(text.find("\nprintout cycle E E1:18 E2:18 -- energies\nprintout dump P x:6 y:6\n"), std::string::npos) << text;
  EXPECT_EQ(parse_image("x.img", text), image);
  try {
    parse_image("x.img", "maniac-image 1\nprintout cycle E E1\n");
    FAIL() << "accepted a bad declaration";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 11), "x.img:2:18:") << e.what();
  }
}

const char* kNeighbourLike = "E 00100000000000 00200000000000\nE 00300000000000 00400000000000\nP\n04000000000000 14000000000000\n";

TEST(DecodePrintout, ReadsEachWordAtItsScale) {
  const auto s = shapes({"cycle E E1:18 E2:18", "dump P x:6 y:6"});
  const DecodedPrintout d = decode_printout(s, kNeighbourLike, "run.out");
  ASSERT_EQ(d.cycles.size(), 2u);
  EXPECT_EQ(d.cycles[0].cycle, 0);
  EXPECT_EQ(d.cycles[1].cycle, 1);
  // 0010...: 2^-6 of the word, times 2^18 = 4096.
  EXPECT_DOUBLE_EQ(d.cycles[0].row.values[0], 4096);
  EXPECT_DOUBLE_EQ(d.cycles[0].row.values[1], 8192);
  EXPECT_DOUBLE_EQ(d.cycles[1].row.values[0], 3 * 4096);
  ASSERT_EQ(d.dumps.size(), 1u);
  EXPECT_EQ(d.dumps[0].after_cycle, 1);
  ASSERT_EQ(d.dumps[0].rows.size(), 1u);
  EXPECT_DOUBLE_EQ(d.dumps[0].rows[0].values[0], 32);   // 0.5 x 2^6
  EXPECT_DOUBLE_EQ(d.dumps[0].rows[0].values[1], -32);  // a negative word
  const std::string table = format_decoded_printout(d);
  EXPECT_NE(table.find("cycle     E1     E2\n    0   4096   8192\n    1  12288  16384\n"), std::string::npos) << table;
}

TEST(DecodePrintout, AnUnmarkedDumpIsTheLastRows) {
  const auto s = shapes({"cycle - E1:12 E2:12 from 1", "dump - x:6 y:6", "stop T cycle:39"});
  const std::string text = "00100000000000 00200000000000\n04000000000000 02000000000000\n04000000000000 01000000000000\n";
  const DecodedPrintout d = decode_printout(s, text, "run.out", 2);
  ASSERT_EQ(d.cycles.size(), 1u);
  EXPECT_EQ(d.cycles[0].cycle, 1);
  ASSERT_EQ(d.dumps.size(), 1u);
  EXPECT_EQ(d.dumps[0].rows.size(), 2u);
  EXPECT_DOUBLE_EQ(d.dumps[0].rows[1].values[1], 8);
  const DecodedPrintout stopped = decode_printout(s, "00100000000000 00200000000000\nT 00000000000002\n", "run.out");
  ASSERT_EQ(stopped.stops.size(), 1u);
  EXPECT_DOUBLE_EQ(stopped.stops[0].row.values[0], 2);
  EXPECT_THROW(decode_printout(s, "T 00000000000002\n", "run.out", 1), InputError);  // the last line is no dump row
}

TEST(DecodePrintout, ALineNoDeclarationMatchesIsLocated) {
  const auto s = shapes({"cycle E E1:18 E2:18", "dump P x:6 y:6"});
  const auto error = [&](const std::string& text) {
    try {
      decode_printout(s, text, "run.out");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("E 00100000000000 00200000000000\nQ 1\n").substr(0, 12), "run.out:2:1:");
  EXPECT_EQ(error("E 00100000000000 0020000000000x\n").substr(0, 13), "run.out:1:18:");
  EXPECT_NE(error("00100000000000 00200000000000\n").find("matches no line"), std::string::npos);  // untagged before any dump
  EXPECT_NE(error("printer output:\nE 00100000000000 00200000000000\n").find("run.out:1:1:"), std::string::npos);
  EXPECT_THROW(decode_printout({}, "", "run.out"), InputError);
}

}  // namespace
}  // namespace maniac
