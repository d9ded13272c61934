#include "emulator/files/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <stdexcept>
#include <utility>

#include "emulator/files/input_error.hpp"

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
  const auto status = std::filesystem::status(path_, ec);  // follows a symbolic link
  if (std::filesystem::is_directory(status)) throw std::runtime_error("cannot write " + path_ + ": it is a folder");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) fail("open", path_, errno);
    in_place_ = true;
    return;
  }
  fd_ = create_temporary(path_, target_of(path_), temp_);
}

AtomicStream::~AtomicStream() { discard(); }

AtomicStream::AtomicStream(AtomicStream&& other) noexcept { *this = std::move(other); }

AtomicStream& AtomicStream::operator=(AtomicStream&& other) noexcept {
  if (this != &other) {
    discard();
    path_ = std::move(other.path_);
    temp_ = std::exchange(other.temp_, std::string());
    buffer_ = std::move(other.buffer_);
    fd_ = std::exchange(other.fd_, -1);
    error_ = std::exchange(other.error_, 0);
    in_place_ = std::exchange(other.in_place_, false);
    prepared_ = std::exchange(other.prepared_, false);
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

void AtomicStream::prepare() {
  if (fd_ < 0) return;
  flush_buffer();
  if (error_ != 0) {
    const int err = error_;
    discard();
    fail("write", path_, err);
  }
  const int fd = std::exchange(fd_, -1);
  if (in_place_) {
    if (::close(fd) != 0) fail("close", path_, errno);
    return;
  }
  if (::fsync(fd) != 0 || ::fchmod(fd, 0644) != 0) {
    const int err = errno;
    ::close(fd);
    ::unlink(std::exchange(temp_, std::string()).c_str());
    fail("flush", path_, err);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(std::exchange(temp_, std::string()).c_str());
    fail("close", path_, err);
  }
  prepared_ = true;
}

void AtomicStream::publish() {
  if (!prepared_) return;
  prepared_ = false;
  const std::filesystem::path target = target_of(path_);
  const std::string temp = std::exchange(temp_, std::string());
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    fail("rename a temporary file onto", path_, err);
  }
  sync_folder(path_, target);
}

void AtomicStream::commit() {
  prepare();
  publish();
}

void AtomicStream::discard() {
  if (fd_ >= 0) ::close(std::exchange(fd_, -1));
  if (!in_place_ && !temp_.empty()) ::unlink(std::exchange(temp_, std::string()).c_str());
  prepared_ = false;
  buffer_.clear();
  error_ = 0;
}

void check_writable(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) throw std::runtime_error("cannot write " + path + ": it is a folder");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) return;  // written in place
  std::string temp;
  const int fd = create_temporary(path, target_of(path), temp);
  ::close(fd);
  ::unlink(temp.c_str());
}

std::string read_file(const std::string& path, FileLimit limit) {
  const auto refuse = [&](const char* verb, const std::string& reason) {
    return UnreadableFile(std::string("cannot ") + verb + " " + path + ": " + reason, reason);
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw refuse("open", std::strerror(errno));
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw refuse("read", std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw refuse("read", "it is a folder");
  if (!S_ISREG(st.st_mode)) throw refuse("read", "it is not a regular file (a device, pipe or socket)");
  const auto too_large = [&](std::uint64_t size) {
    return refuse("read", "it is " + std::to_string(size) + " bytes, more than " + limit.holds + " can hold (at most " +
                              std::to_string(limit.bytes) + " bytes)");
  };
  if (static_cast<std::uint64_t>(st.st_size) > limit.bytes) throw too_large(static_cast<std::uint64_t>(st.st_size));
  // A file may grow while it is read (or say size 0, as /proc does): never
  // more than the limit is taken.
  std::string contents(static_cast<size_t>(st.st_size), '\0');
  size_t done = 0;
  for (;;) {
    if (done == contents.size()) {
      if (contents.size() > limit.bytes) throw too_large(contents.size());
      contents.resize(std::min<std::uint64_t>(limit.bytes + 1, contents.size() + 65536));
    }
    const ssize_t n = ::read(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw refuse("read", std::strerror(errno));
    if (n == 0) break;
    done += static_cast<size_t>(n);
  }
  contents.resize(done);
  return contents;
}

std::string read_input_file(const std::string& path, const std::string& expected, FileLimit limit) {
  try {
    return read_file(path, limit);
  } catch (const UnreadableFile& e) {
    throw InputError({path, 0, 0}, e.reason(), expected);
  }
}

}  // namespace maniac
