#include "emulator/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "emulator/input_error.hpp"

namespace maniac {

namespace {
[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
  throw std::runtime_error("cannot " + what + " " + path + ": " + std::strerror(err));
}

void write_all(int fd, const std::string& path, const std::string& temp, std::string_view contents) {
  size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      if (!temp.empty()) ::unlink(temp.c_str());
      fail("write", path, err);
    }
    done += static_cast<size_t>(n);
  }
}

// Why no file can be made beside the target, in the user's terms.
[[noreturn]] void fail_to_create(const std::string& path, const std::filesystem::path& target, int err) {
  std::error_code ec;
  const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::filesystem::path up = folder;  // the nearest part of the folder's path that is there
  while (!up.empty() && !std::filesystem::exists(up, ec)) up = up.parent_path();
  if (!up.empty() && !std::filesystem::is_directory(up, ec))
    throw std::runtime_error("cannot write " + path + ": " + up.string() + " is not a folder");
  if (up != folder) throw std::runtime_error("cannot write " + path + ": the folder " + folder.string() + " does not exist");
  fail("create a file in the folder of", path, err);
}

// The file a write goes to: a symbolic link's target (the link is kept).
std::filesystem::path target_of(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec))) {
    const auto named = std::filesystem::canonical(path, ec);
    if (!ec) return named;  // a dangling link is replaced by the file
  }
  return path;
}

// A temporary file beside the target; its descriptor, and its name in `temp`.
int create_temporary(const std::string& path, const std::filesystem::path& target, std::string& temp) {
  temp = target.string() + ".tmp.XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) fail_to_create(path, target, errno);
  return fd;
}

// The new name is an entry of the folder: until the folder itself is flushed,
// a crash after the rename may bring back the old file (or none). A file
// system that cannot flush a folder says EINVAL; it has nothing to flush.
void sync_folder(const std::string& path, const std::filesystem::path& target) {
  const std::string folder = target.has_parent_path() ? target.parent_path().string() : std::string(".");
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail("open the folder of", path, errno);
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(fd);
    fail("flush the folder of", path, err);
  }
  ::close(fd);
}

// Flushes, closes and renames the temporary file onto the target, then flushes
// the folder that holds the new name.
void finish(int fd, const std::string& path, const std::filesystem::path& target, const std::string& temp) {
  if (::fsync(fd) != 0 || ::fchmod(fd, 0644) != 0) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    fail("flush", path, err);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    fail("close", path, err);
  }
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    fail("rename a temporary file onto", path, err);
  }
  sync_folder(path, target);
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view contents) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);  // follows a symbolic link
  if (std::filesystem::is_directory(status)) throw std::runtime_error("cannot write " + path + ": it is a folder");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    // A device or a pipe (/dev/stdout, /dev/full) is written in place: it
    // holds no file a reader could see half of, and must not be replaced.
    const int fd = ::open(path.c_str(), O_WRONLY);
    if (fd < 0) fail("open", path, errno);
    write_all(fd, path, {}, contents);
    if (::close(fd) != 0) fail("close", path, errno);
    return;
  }
  const std::filesystem::path target = target_of(path);
  std::string temp;
  const int fd = create_temporary(path, target, temp);
  write_all(fd, path, temp, contents);
  finish(fd, path, target, temp);
}

AtomicStream::AtomicStream(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  if (std::filesystem::is_directory(path_, ec)) throw std::runtime_error("cannot write " + path_ + ": it is a folder");
  fd_ = create_temporary(path_, target_of(path_), temp_);
}

AtomicStream::~AtomicStream() { discard(); }

AtomicStream::AtomicStream(AtomicStream&& other) noexcept { *this = std::move(other); }

AtomicStream& AtomicStream::operator=(AtomicStream&& other) noexcept {
  if (this != &other) {
    discard();
    path_ = std::move(other.path_);
    temp_ = std::move(other.temp_);
    buffer_ = std::move(other.buffer_);
    fd_ = std::exchange(other.fd_, -1);
    error_ = std::exchange(other.error_, 0);
  }
  return *this;
}

void AtomicStream::write(std::string_view text) {
  if (fd_ < 0 || error_ != 0) return;
  buffer_ += text;
  if (buffer_.size() >= (1u << 16)) flush_buffer();
}

void AtomicStream::flush_buffer() {
  size_t done = 0;
  while (done < buffer_.size() && error_ == 0) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno != EINTR) error_ = errno;
    if (n > 0) done += static_cast<size_t>(n);
  }
  buffer_.clear();
}

void AtomicStream::commit() {
  if (fd_ < 0) return;
  flush_buffer();
  if (error_ != 0) {
    const int err = error_;
    discard();
    fail("write", path_, err);
  }
  const int fd = std::exchange(fd_, -1);
  finish(fd, path_, target_of(path_), temp_);
}

void AtomicStream::discard() {
  if (fd_ < 0) return;
  ::close(std::exchange(fd_, -1));
  ::unlink(temp_.c_str());
  buffer_.clear();
  error_ = 0;
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw std::runtime_error("cannot read " + path + ": it is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read " + path);
  return s.str();
}

std::string read_input_file(const std::string& path, const std::string& expected) {
  try {
    return read_file(path);
  } catch (const std::runtime_error& e) {
    throw InputError({path, 0, 0}, e.what(), expected);
  }
}

}  // namespace maniac
