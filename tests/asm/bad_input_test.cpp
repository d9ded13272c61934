// Malformed programs: each tests/asm/bad/NAME.mas has NAME.err, the exact
// text the assembler prints (every message, its location, the source line and
// the caret). None of them may produce an image. MANIAC_UPDATE_GOLDEN=1
// rewrites the .err files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "emulator/files/atomic_file.hpp"
#include "test_support.hpp"

namespace maniac::assembly {
namespace {

namespace fs = std::filesystem;

TEST(BadInput, EachFileGivesItsExactMessages) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(testing::data_path("bad")))
    if (e.path().extension() == ".mas" && e.path().stem().string().find("inc_") != 0)
      names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  ASSERT_GE(names.size(), 25u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const std::string source = "bad/" + name + ".mas";
    const Assembly a = assemble(source, read_file(testing::data_path(source)), testing::test_data_reader());
    EXPECT_FALSE(a.ok()) << name << " assembled without error";
    const std::string expected_path = testing::data_path("bad/" + name + ".err");
    const std::string actual = format_diagnostics(a);
    if (std::getenv("MANIAC_UPDATE_GOLDEN")) {
      write_file_atomically(expected_path, actual);
      continue;
    }
    ASSERT_TRUE(fs::exists(expected_path)) << expected_path;
    EXPECT_EQ(read_file(expected_path), actual);
  }
}

}  // namespace
}  // namespace maniac::assembly
