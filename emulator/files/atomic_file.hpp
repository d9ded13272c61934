// Output files are written whole or not at all: into a temporary file beside
// the target, flushed, then renamed over it. A reader never sees half a file,
// and a failure (full disk, unwritable folder) leaves the old file untouched.
// A device or pipe (/dev/stdout) is written in place, never replaced.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace maniac {

// Throws std::runtime_error naming the path and the system's reason.
void write_file_atomically(const std::string& path, std::string_view contents);

// The one reader of every input file. Before reading any of it, it refuses a
// folder, anything that is not a regular file (/dev/zero or a pipe would be
// read until memory runs out) and a file larger than its format can hold:
// `limit` names the format and its largest size (emulator/files/input_limits.hpp).
struct FileLimit {
  const char* holds;    // "a memory image"
  std::uint64_t bytes;  // the largest file of that format
};
// What read_file throws: the whole message ("cannot read PATH: it is a
// folder"), and the reason alone for a reader that names the file itself.
class UnreadableFile : public std::runtime_error {
 public:
  UnreadableFile(const std::string& message, std::string reason) : std::runtime_error(message), reason_(std::move(reason)) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};
inline constexpr FileLimit kAnyFile{"a file of this project", std::uint64_t{1} << 30};
std::string read_file(const std::string& path, FileLimit limit = kAnyFile);  // throws std::runtime_error
// The same, for a file a user gave: a failure is an InputError naming the
// file, with `expected` ("a readable scene file").
std::string read_input_file(const std::string& path, const std::string& expected, FileLimit limit = kAnyFile);

// An output written as it is made (the monitor's trace), still whole or absent
// to a reader: it goes to a temporary file beside the target, renamed onto it
// by commit(). Dropped uncommitted, the temporary file is removed and the
// target left as it was. A write error is kept and reported by commit(), so
// a run that writes a line per order is not cut short in the middle.
class AtomicStream {
 public:
  AtomicStream() = default;
  explicit AtomicStream(std::string path);  // throws std::runtime_error
  ~AtomicStream();
  AtomicStream(AtomicStream&& other) noexcept;
  AtomicStream& operator=(AtomicStream&& other) noexcept;

  bool is_open() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  void write(std::string_view text);
  void commit();  // throws std::runtime_error naming the path and the reason
  // commit() in two steps, so that several outputs are renamed together
  // (emulator/files/outputs.hpp): prepare() writes out, flushes and closes the
  // temporary file (a failure removes it), publish() renames it onto the target.
  void prepare();
  void publish();

 private:
  void flush_buffer();
  void discard();
  std::string path_, temp_, buffer_;
  int fd_ = -1;
  int error_ = 0;
  bool in_place_ = false;  // a device or pipe, written as it goes and never renamed
  bool prepared_ = false;
};

// Throws std::runtime_error unless a file can be made beside `path` (its
// folder exists and takes a new file) and `path` is not a folder. A device
// or pipe passes: it is written in place.
void check_writable(const std::string& path);

}  // namespace maniac
