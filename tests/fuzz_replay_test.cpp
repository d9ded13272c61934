// A fuzz target's checks as a plain test: every file in its folder of
// tests/fuzz/ (the seeds, and each input a fuzzer once found trouble with,
// named crash-*) goes through LLVMFuzzerTestOneInput, which aborts on a
// failed check. Built with the target's own source outside the fuzz build, so
// the normal and the sanitizer suites replay them (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "emulator/files/atomic_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

TEST(MANIAC_FUZZ_TARGET, EveryInputOfItsFolderEndsCleanly) {
  std::vector<std::filesystem::path> inputs;
  for (const auto& e : std::filesystem::directory_iterator(MANIAC_FUZZ_INPUTS)) inputs.push_back(e.path());
  std::sort(inputs.begin(), inputs.end());
  ASSERT_FALSE(inputs.empty()) << MANIAC_FUZZ_INPUTS;
  for (const auto& p : inputs) {
    std::cerr << "input " << p.filename().string() << "\n";  // shown when one aborts
    const std::string bytes = maniac::read_file(p.string());
    EXPECT_EQ(LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0);
  }
}
