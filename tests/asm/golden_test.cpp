// Golden programs: each tests/asm/golden/NAME.mas has its expected listing
// (NAME.lst, with cross-reference) and image (NAME.img), and NAME.tape /
// NAME.drum when it lays out tape or drum data. Set MANIAC_UPDATE_GOLDEN=1 to
// rewrite them after a deliberate change (then read the diff).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "asm/listing.hpp"
#include "emulator/files/atomic_file.hpp"
#include "emulator/image.hpp"
#include "test_support.hpp"

namespace maniac::assembly {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> golden_programs() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(testing::data_path("golden")))
    if (e.path().extension() == ".mas" && e.path().stem().string().find("lib_") != 0)
      names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

void check(const std::string& expected_path, const std::string& actual) {
  if (std::getenv("MANIAC_UPDATE_GOLDEN")) {
    write_file_atomically(expected_path, actual);
    return;
  }
  ASSERT_TRUE(fs::exists(expected_path)) << expected_path << " is missing; run with MANIAC_UPDATE_GOLDEN=1";
  EXPECT_EQ(read_file(expected_path), actual) << expected_path;
}

TEST(Golden, ProgramsGiveTheirListingAndImage) {
  const auto names = golden_programs();
  ASSERT_GE(names.size(), 5u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const std::string source = "golden/" + name + ".mas";
    const Assembly a = assemble(source, read_file(testing::data_path(source)), testing::test_data_reader());
    ASSERT_TRUE(a.ok()) << format_diagnostics(a);
    const std::string base = testing::data_path("golden/" + name);
    check(base + ".lst", format_listing(a, true));
    check(base + ".img", format_image(a.image()));
    // The image file must be one the emulator's reader accepts as the same image.
    EXPECT_EQ(parse_image(name + ".img", format_image(a.image())), a.image());
    if (a.encoded.has_tape) check(base + ".tape", format_tape_file(a));
    if (a.encoded.has_drum) check(base + ".drum", format_drum_file(a));
  }
}

}  // namespace
}  // namespace maniac::assembly
