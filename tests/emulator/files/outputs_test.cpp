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

// An output folder is made in an existing folder only: a mistyped parent
// (--out reslts/run1) is an error that makes nothing, as it is for a file.
TEST_F(OutputsTest, AnOutputFolderIsMadeOnlyInsideAnExistingOne) {
  make_output_folder(at("out"));
  EXPECT_TRUE(fs::is_directory(dir_ / "out"));
  make_output_folder(at("out"));  // there already
  make_output_folder(at("snap") + "/");
  EXPECT_TRUE(fs::is_directory(dir_ / "snap"));
  try {
    make_output_folder(at("typo/run1"));
    ADD_FAILURE() << "a folder made in a missing one";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot make the folder " + at("typo/run1") + ": the folder " + at("typo") +
                                         " does not exist (expected a new folder inside an existing one: make " + at("typo") + " first)");
  }
  EXPECT_THROW(make_output_folder(at("typo/deeper/run1")), std::runtime_error);
  EXPECT_EQ(names(), (std::vector<std::string>{"out", "snap"}));  // nothing made
  // A file in the way is named.
  write_file_atomically(at("file"), "x\n");
  try {
    make_output_folder(at("file/run1"));
    ADD_FAILURE() << "a folder made in a file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(at("file") + " is not a folder"), std::string::npos) << e.what();
  }
  // A command's own default (out/stability) is made with its parents.
  make_output_folder(at("a/b/c"), true);
  EXPECT_TRUE(fs::is_directory(dir_ / "a" / "b" / "c"));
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

// Before any work, what replace_folder will need: the reproduce of an hour
// must not fail at its end on a folder it could have refused at the start.
TEST_F(OutputsTest, AFolderIsCheckedBeforeTheWork) {
  const auto png_or_md = [](const std::string& n) { return n == "report.md" || n.ends_with(".png"); };
  fs::create_directories(dir_ / "out");
  write_file_atomically(at("out/report.md"), "old\n");
  write_file_atomically(at("out/old.png"), "an earlier run's picture\n");
  EXPECT_NO_THROW(check_replaceable_folder(at("out"), png_or_md));
  EXPECT_NO_THROW(check_replaceable_folder(at("fresh"), png_or_md));  // made at the end
  write_file_atomically(at("out/notes.txt"), "mine\n");
  const auto message = [&](const std::string& dir) {
    try {
      check_replaceable_folder(dir, png_or_md);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(at("out")), "cannot replace the folder " + at("out") +
                                    ": it holds notes.txt, which this command does not write (expected an empty folder or one it wrote)");
  EXPECT_EQ(message(at("no/such")), "cannot write the folder " + at("no/such") + ": the folder " + at("no") +
                                        " does not exist (expected a new folder inside an existing one: make " + at("no") + " first)");
  EXPECT_EQ(message(at("out/notes.txt/x")), "cannot write the folder " + at("out/notes.txt/x") + ": " + at("out/notes.txt") + " is not a folder");
  EXPECT_EQ(read_file(at("out/notes.txt")), "mine\n");
}

// An earlier report's pictures that this one does not draw go with the old folder.
TEST_F(OutputsTest, AReplacedFolderLosesTheOldReportsOtherPictures) {
  fs::create_directories(dir_ / "out");
  write_file_atomically(at("out/report.md"), "old\n");
  write_file_atomically(at("out/old.png"), "an earlier run's picture\n");
  replace_folder(at("out"), {{"report.md", "new\n"}}, [](const std::string& n) { return n.ends_with(".png"); });
  EXPECT_EQ(read_file(at("out/report.md")), "new\n");
  EXPECT_FALSE(fs::exists(at("out/old.png")));
  EXPECT_EQ(names(), std::vector<std::string>{"out"});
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
