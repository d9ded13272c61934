// Inputs the fuzzer found trouble with (tests/asm/fuzz_regressions/): each
// must now give an image or errors promptly, and an image must round-trip.
#include <gtest/gtest.h>

#include <filesystem>

#include "asm/disassembler.hpp"
#include "asm/listing.hpp"
#include "emulator/files/atomic_file.hpp"
#include "test_support.hpp"

namespace maniac::assembly {
namespace {

namespace fs = std::filesystem;

TEST(FuzzRegressions, EachInputAssemblesOrFailsCleanly) {
  int count = 0;
  for (const auto& e : fs::directory_iterator(testing::data_path("fuzz_regressions"))) {
    SCOPED_TRACE(e.path().string());
    const std::string input = read_file(e.path().string());
    // The fuzzer lets a file include itself; do the same here.
    const Assembly a = assemble("fuzz.mas", input, testing::memory_reader({{"fuzz.mas", input}}));
    if (a.ok()) {
      (void)format_listing(a, true);
      const Assembly back = testing::assemble_text(disassemble(a.image()));
      ASSERT_TRUE(back.ok()) << format_diagnostics(back);
      EXPECT_EQ(back.image(), a.image());
    } else {
      EXPECT_NE(format_diagnostics(a).find(": error: "), std::string::npos);
      EXPECT_LE(a.diagnostics.size(), Reporter::kMaxErrors + 1);
    }
    ++count;
  }
  EXPECT_GE(count, 1);
}

TEST(FuzzRegressions, MacrosThatMultiplyStopWithOneError) {
  // Each level calls the one below twice: 2^30 lines if nothing stopped it.
  std::string text;
  for (int level = 0; level < 30; ++level) {
    text += ".macro M" + std::to_string(level) + "\n";
    if (level == 0) text += "        HALT\n";
    else text += "        M" + std::to_string(level - 1) + "\n        M" + std::to_string(level - 1) + "\n";
    text += ".endm\n";
  }
  text += "        M29\n";
  const Assembly a = testing::assemble_text(text);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(format_diagnostics(a).find("with its macros expanded; assembly stopped here"), std::string::npos);
}

TEST(FuzzRegressions, ManyErrorsAreCappedWithANote) {
  std::string text;
  for (int i = 0; i < 500; ++i) text += "        LAOD 1\n";
  const Assembly a = testing::assemble_text(text);
  EXPECT_EQ(a.diagnostics.size(), Reporter::kMaxErrors + 1);
  EXPECT_NE(format_diagnostics(a).find("too many errors; stopped after the first 200"), std::string::npos);
}

}  // namespace
}  // namespace maniac::assembly
