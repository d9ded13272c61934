// maniac annotate: each source line carries the orders and machine time of the
// words it assembled, a macro call those of its expansion, and the sections
// (sec_NAME) theirs; everything adds up to the run's totals.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <sstream>
#include <string>

#include "asm/annotate.hpp"
#include "emulator/machine.hpp"
#include "emulator/profile.hpp"
#include "test_support.hpp"

namespace maniac::assembly {
namespace {

using testing::assemble_text;

// The annotated line that ends with `source` (its line number and text).
std::string line_of(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l.ends_with(source)) return l;
  return "(no line " + source + ")";
}
std::string orders_column(const std::string& line) { return line.substr(0, 12); }

// Counts down n = 2, 1, 0, -1: three passes of the loop's four orders, then HALT.
const char* kCountdown =
    "sec_main:\n"
    "loop:   LOAD  n\n"
    "        SUB   one\n"
    "        STOR  n\n"
    "        JGE   loop\n"
    "        HALT\n"
    "sec_data:\n"
    "n:      .word 2\n"
    "one:    .word 1\n";

TEST(Annotate, EachLineCarriesItsExecutionsAndTime) {
  const Assembly a = assemble_text(kCountdown);
  ASSERT_TRUE(a.ok()) << format_diagnostics(a);
  const Profile p = find_profile("ias");
  Machine m(p);
  m.load(a.image());
  ASSERT_EQ(m.run({1000, 0}).reason, StopReason::Halt);
  ASSERT_EQ(m.orders, 13u);
  const std::string text = annotate(a, m.breakdown(), "countdown");
  EXPECT_NE(text.find("; maniac annotate: countdown\n; 13 orders, "), std::string::npos) << text;
  const std::string load = line_of(text, "    2  loop:   LOAD  n");
  EXPECT_EQ(orders_column(load), "           3") << text;
  // A left order's time includes its pair's fetch.
  EXPECT_NE(load.find(fmt::format("{:.6f}", 3 * (p.fetch + p.add_type) / 1e9)), std::string::npos) << load;
  EXPECT_EQ(orders_column(line_of(text, "    3          SUB   one")), "           3");
  EXPECT_EQ(orders_column(line_of(text, "    5          JGE   loop")), "           3");
  EXPECT_EQ(orders_column(line_of(text, "    6          HALT")), "           1");
  EXPECT_EQ(orders_column(line_of(text, "    8  n:      .word 2")), "           0");  // a word, never run
  EXPECT_EQ(orders_column(line_of(text, "    1  sec_main:")), "           .");   // no words of its own
  EXPECT_EQ(orders_column(line_of(text, "sec_main")), "          13") << text;
  EXPECT_EQ(orders_column(line_of(text, "sec_data")), "           0") << text;
  EXPECT_NE(line_of(text, "sec_main").find("100.0%"), std::string::npos);
}

TEST(Annotate, AMacroCallCarriesItsExpansion) {
  const Assembly a = assemble_text(
      ".macro TWICE x\n"
      "        ADD   x\n"
      "        ADD   x\n"
      ".endm\n"
      "        LOAD  one\n"
      "        TWICE one\n"
      "        HALT\n"
      "one:    .word 1\n");
  ASSERT_TRUE(a.ok()) << format_diagnostics(a);
  Machine m(find_profile("ias"));
  m.load(a.image());
  ASSERT_EQ(m.run({1000, 0}).reason, StopReason::Halt);
  const std::string text = annotate(a, m.breakdown(), "macro");
  EXPECT_EQ(orders_column(line_of(text, "    6          TWICE one")), "           2") << text;
  EXPECT_EQ(orders_column(line_of(text, "    2          ADD   x")), "           .") << text;  // the definition
}

}  // namespace
}  // namespace maniac::assembly
