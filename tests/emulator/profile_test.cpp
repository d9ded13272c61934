// Machine profiles: every shipped profile loads, gives every constant a
// provenance and a source, and bad files are refused with a location.
#include "emulator/profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "emulator/files/atomic_file.hpp"
#include "tests/emulator/profile_error.hpp"

namespace maniac {
namespace {

TEST(Profile, EveryShippedProfileLoadsWithProvenance) {
  const auto names = available_profiles();
  ASSERT_GE(names.size(), 2u);
  for (const auto& name : names) {
    const Profile p = find_profile(name);
    EXPECT_EQ(p.name, name);
    EXPECT_EQ(p.memory_words, 1024u);
    EXPECT_GT(p.constants.size(), 20u);
    for (const auto& c : p.constants) EXPECT_FALSE(c.source.empty()) << name << " " << c.key;
    EXPECT_EQ(p.drum_revolution, p.drum_word * p.drum_words_per_track);
  }
  // The BRL 1955 survey's IAS figures plus the 25 us access; its MANIAC figures as given.
  EXPECT_EQ(find_profile("ias").fetch, 25'000);
  EXPECT_EQ(find_profile("ias").add_type, 56'000);
  EXPECT_EQ(find_profile("ias").multiply, 645'000);
  EXPECT_EQ(find_profile("ias").divide, 945'000);
  EXPECT_EQ(find_profile("maniac").add_type, 80'000);
  EXPECT_EQ(find_profile("maniac").multiply, 1'000'000);
  EXPECT_EQ(find_profile("maniac").divide, 1'000'000);
  // A teletypewriter of the period: 6 characters a second.
  EXPECT_EQ(find_profile("maniac").printer_char, 166'666'667);
}

TEST(Profile, RefusesBadFilesWithTheirLocation) {
  const std::string good = read_file(profile_directory() + "/ias.toml");
  const auto lines = std::count(good.begin(), good.end(), '\n');
  EXPECT_EQ(test::profile_error(good + "\n[extra]\nx = 1\n"),
            "p.toml:" + std::to_string(lines + 2) + ":1: error: unknown key 'extra' (expected name, title, [time], [memory], [drum] or [semantics])");
  std::string misspelt = good;
  misspelt.replace(misspelt.find("multiply ="), 10, "multipli =");
  EXPECT_NE(test::profile_error(misspelt).find("unknown key 'time.multipli'"), std::string::npos) << test::profile_error(misspelt);
  std::string unlabelled = good;
  unlabelled.replace(unlabelled.find("\"sourced\""), 9, "\"guessed\"");
  EXPECT_NE(test::profile_error(unlabelled).find("bad provenance"), std::string::npos) << test::profile_error(unlabelled);
  // toml++ 3.3 has undefined behaviour on some non-ASCII text (found by fuzz_machine_files).
  EXPECT_EQ(test::profile_error("name = \"\xd0\x9f\"\n"), "p.toml:1:9: error: character 0xd0 (expected ASCII text)");
  EXPECT_EQ(test::profile_error("name = [\n"), test::profile_error("name = [\n"));
  EXPECT_NE(test::profile_error("name = [\n").find("p.toml:"), std::string::npos);
}

}  // namespace
}  // namespace maniac
