// emulator/outputs and the one reader (issue #20): every output checked
// before any work, all outputs or none, a report folder replaced whole, and
// no input read that is not a regular file of its format's size.
#include "emulator/files/outputs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "emulator/files/atomic_file.hpp"

namespace maniac {
namespace {

namespace fs = std::filesystem;

class OutputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("outputs-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& e : fs::directory_iterator(dir_)) n.push_back(e.path().filename().string());
    std::sort(n.begin(), n.end());
    return n;
  }
  fs::path dir_;
};

TEST_F(OutputsTest, AnOutputThatIsAnInputOrNamedTwiceIsRefusedAtOnce) {
  write_file_atomically(at("prog.mas"), "source\n");
  Outputs o({at("prog.mas")});
  EXPECT_THROW(o.check(at("prog.mas")), std::runtime_error);
  EXPECT_THROW(o.check((dir_ / "." / "prog.mas").string()), std::runtime_error);  // the same file by another name
  o.check(at("prog.img"));
  EXPECT_THROW(o.check(at("prog.img")), std::runtime_error);
  EXPECT_THROW(o.check(at("no/such/folder.img")), std::runtime_error);
  EXPECT_EQ(read_file(at("prog.mas")), "source\n");
}

TEST_F(OutputsTest, OneOutputThatCannotBeWrittenTakesTheOthersWithIt) {
  ASSERT_TRUE(fs::is_character_file("/dev/full"));
  write_file_atomically(at("b.txt"), "old\n");
  Outputs o;
  o.put(at("a.txt"), "new a\n");
  o.put(at("b.txt"), "new b\n");
  o.put("/dev/full", "nowhere\n");
  EXPECT_THROW(o.commit(), std::runtime_error);
  EXPECT_EQ(names(), std::vector<std::string>{"b.txt"});  // no a.txt, no temporary file
  EXPECT_EQ(read_file(at("b.txt")), "old\n");
}

TEST_F(OutputsTest, AStreamIsRenamedWithTheRest) {
  Outputs o;
  AtomicStream& s = o.stream(at("trace.txt"));
  s.write("line 1\n");
  o.put(at("state"), "state\n");
  EXPECT_FALSE(fs::exists(at("trace.txt")));
  o.commit();
  EXPECT_EQ(read_file(at("trace.txt")), "line 1\n");
  EXPECT_EQ(read_file(at("state")), "state\n");
}

TEST_F(OutputsTest, AReportFolderIsReplacedWhole) {
  fs::create_directories(dir_ / "out");
  write_file_atomically(at("out/report.md"), "old report\n");
  write_file_atomically(at("out/gone.png"), "old picture\n");
  replace_folder(at("out"), {{"report.md", "new report\n"}, {"gone.png", "new picture\n"}});
  EXPECT_EQ(read_file(at("out/report.md")), "new report\n");
  EXPECT_EQ(read_file(at("out/gone.png")), "new picture\n");
  EXPECT_EQ(names(), std::vector<std::string>{"out"});  // no .new or .old folder left
  replace_folder(at("fresh"), {{"report.md", "first\n"}});
  EXPECT_EQ(read_file(at("fresh/report.md")), "first\n");
}

TEST_F(OutputsTest, AFolderHoldingOtherFilesIsNotReplaced) {
  fs::create_directories(dir_ / "home");
  write_file_atomically(at("home/thesis.tex"), "years of work\n");
  EXPECT_THROW(replace_folder(at("home"), {{"report.md", "new\n"}}), std::runtime_error);
  EXPECT_EQ(read_file(at("home/thesis.tex")), "years of work\n");
  EXPECT_FALSE(fs::exists(at("home/report.md")));
  EXPECT_EQ(names(), std::vector<std::string>{"home"});
  EXPECT_THROW(replace_folder(".", {{"report.md", "new\n"}}), std::runtime_error);
}

TEST_F(OutputsTest, TheReaderRefusesWhatIsNoRegularFileAndWhatIsTooLarge) {
  EXPECT_THROW(read_file("/dev/zero"), UnreadableFile);
  EXPECT_THROW(read_file(dir_.string()), UnreadableFile);
  write_file_atomically(at("big"), std::string(2000, 'x'));
  EXPECT_THROW(read_file(at("big"), {"a small thing", 1999}), UnreadableFile);
  EXPECT_EQ(read_file(at("big"), {"a small thing", 2000}).size(), 2000u);
  try {
    read_file(at("big"), {"a small thing", 1000});
  } catch (const UnreadableFile& e) {
    EXPECT_EQ(e.reason(), "it is 2000 bytes, more than a small thing can hold (at most 1000 bytes)");
  }
}

}  // namespace
}  // namespace maniac
