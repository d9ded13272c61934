// Output files are written whole or not at all: into a temporary file beside
// the target, flushed, then renamed over it. A reader never sees half a file,
// and a failure (full disk, unwritable folder) leaves the old file untouched.
// A device or pipe (/dev/stdout) is written in place, never replaced.
#pragma once

#include <string>
#include <string_view>

namespace maniac {

// Throws std::runtime_error naming the path and the system's reason.
void write_file_atomically(const std::string& path, std::string_view contents);
std::string read_file(const std::string& path);  // throws std::runtime_error
// The same, for a file a user gave: a failure is an InputError naming the
// file, with `expected` ("a readable scene file").
std::string read_input_file(const std::string& path, const std::string& expected);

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

 private:
  void flush_buffer();
  void discard();
  std::string path_, temp_, buffer_;
  int fd_ = -1;
  int error_ = 0;
};

}  // namespace maniac
