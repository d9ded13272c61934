// emulator/atomic_file: after the rename the folder is flushed too, so that a
// crash cannot lose the new name. This program has its own fsync (the static
// library's calls bind to it), which notes what each call flushed and whether
// the target was in place by then, and can fail on a folder as a disk would.
#include "emulator/files/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Flush {
  std::string what;  // the flushed file or folder, by its full name
  bool folder;
  std::string target_then;  // the target's contents at that moment ("" if absent)
};
std::vector<Flush> g_flushes;
std::string g_watched;      // the target whose contents each flush notes
int g_folder_error = 0;     // errno that fsync of a folder gives, 0: none

std::string contents_of(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec) ? maniac::read_file(path) : "";
}

}  // namespace

extern "C" int fsync(int fd) {
  char name[4096] = {};
  const ssize_t n = ::readlink(("/proc/self/fd/" + std::to_string(fd)).c_str(), name, sizeof name - 1);
  struct stat st {};
  const bool folder = ::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode);
  g_flushes.push_back({n > 0 ? std::string(name, static_cast<size_t>(n)) : "?", folder, contents_of(g_watched)});
  if (folder && g_folder_error != 0) {
    errno = g_folder_error;
    return -1;
  }
  return static_cast<int>(::syscall(SYS_fsync, fd));
}

namespace maniac {
namespace {

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("atomic-file-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "out");
    dir_ = fs::canonical(dir_);
    target_ = (dir_ / "out" / "run.state").string();
    g_watched = target_;
    g_flushes.clear();
    g_folder_error = 0;
  }
  void TearDown() override {
    g_watched.clear();
    g_folder_error = 0;
    fs::remove_all(dir_);
  }
  // The last two flushes: the temporary file in the target's folder (before the
  // rename), then the folder itself, with the new file in place.
  void expect_file_then_folder(const std::string& written) {
    ASSERT_GE(g_flushes.size(), 2u);
    const Flush& file = g_flushes[g_flushes.size() - 2];
    const Flush& folder = g_flushes.back();
    EXPECT_FALSE(file.folder);
    EXPECT_EQ(fs::path(file.what).parent_path(), dir_ / "out");
    EXPECT_NE(file.target_then, written);
    EXPECT_TRUE(folder.folder);
    EXPECT_EQ(folder.what, (dir_ / "out").string());
    EXPECT_EQ(folder.target_then, written);
  }
  fs::path dir_;
  std::string target_;
};

TEST_F(AtomicFile, WriteFlushesTheFolderAfterTheRename) {
  write_file_atomically(target_, "old\n");
  expect_file_then_folder("old\n");
  g_flushes.clear();
  write_file_atomically(target_, "new\n");
  expect_file_then_folder("new\n");
}

TEST_F(AtomicFile, StreamCommitFlushesTheFolderAfterTheRename) {
  AtomicStream out(target_);
  out.write("line 1\n");
  out.write("line 2\n");
  out.commit();
  expect_file_then_folder("line 1\nline 2\n");
}

TEST_F(AtomicFile, AFileInTheWorkingFolderFlushesThatFolder) {
  const fs::path before = fs::current_path();
  fs::current_path(dir_ / "out");
  g_watched = "run.state";
  write_file_atomically("run.state", "here\n");
  fs::current_path(before);
  ASSERT_FALSE(g_flushes.empty());
  EXPECT_TRUE(g_flushes.back().folder);
  EXPECT_EQ(g_flushes.back().what, (dir_ / "out").string());
}

TEST_F(AtomicFile, AFolderThatCannotBeFlushedIsAnError) {
  g_folder_error = EIO;
  try {
    write_file_atomically(target_, "data\n");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot flush the folder of " + target_ + ": Input/output error");
  }
  // The rename had happened: the file is whole, and no temporary file is left.
  EXPECT_EQ(read_file(target_), "data\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "out"), fs::directory_iterator{}), 1);
}

TEST_F(AtomicFile, AFileSystemWithNothingToFlushInAFolderIsNoError) {
  g_folder_error = EINVAL;
  write_file_atomically(target_, "data\n");
  EXPECT_EQ(read_file(target_), "data\n");
}

}  // namespace
}  // namespace maniac
