// The machine's text files (memory images, tapes, drums, saved states) share
// one shape: a header line naming the format and version, then lines of
// whitespace-separated fields, ';' starting a comment. This splits them and
// parses octal fields with exact locations, so every reader reports alike.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "emulator/files/input_error.hpp"
#include "emulator/word.hpp"

namespace maniac {

struct Field {
  std::string_view text;
  int column;  // 1-based
};

struct TextLine {
  int number;  // 1-based
  std::vector<Field> fields;
};

class TextFile {
 public:
  // Checks the header "<format> <version>" and splits the rest. Lines longer
  // than kMaxLine, NUL bytes and other control characters are errors.
  TextFile(std::string file_name, std::string contents, std::string_view format, int version)
      : TextFile(std::move(file_name), std::move(contents), format, version, version) {}
  // A format read in versions oldest..newest: version() says which this file is.
  TextFile(std::string file_name, std::string contents, std::string_view format, int oldest, int newest);
  int version() const { return version_; }

  const std::vector<TextLine>& lines() const { return lines_; }
  const std::string& name() const { return name_; }

  [[noreturn]] void fail(const TextLine& line, const Field& field, const std::string& what,
                         const std::string& expected = {}) const;
  [[noreturn]] void fail(const TextLine& line, const std::string& what, const std::string& expected = {}) const;

  // Octal number of at most max_digits digits and below limit.
  std::uint64_t octal(const TextLine& line, const Field& field, std::uint64_t limit, const char* what) const;
  Word word(const TextLine& line, const Field& field) const;
  // Decimal number, optionally negative, within [min, max].
  std::int64_t decimal(const TextLine& line, const Field& field, std::int64_t min, std::int64_t max,
                       const char* what) const;  // 1-14 octal digits, < 2^40
  void expect_fields(const TextLine& line, size_t count, const char* shape) const;

  static constexpr size_t kMaxLine = 4096;

 private:
  std::string name_;
  std::string contents_;
  std::vector<TextLine> lines_;
  int version_ = 0;
};

std::string octal_word(Word w);  // exactly 14 octal digits
// The inverse, for a printout's words (PRW prints exactly 14 octal digits):
// false, `out` untouched, for any other length, a non-octal digit or a value
// of more than 40 bits.
bool parse_octal_word(std::string_view text, Word& out);
std::string octal(std::uint64_t v, int digits);

}  // namespace maniac
