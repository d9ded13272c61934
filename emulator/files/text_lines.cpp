#include "emulator/files/text_lines.hpp"

#include <fmt/format.h>

#include <limits>

namespace maniac {

TextFile::TextFile(std::string file_name, std::string contents, std::string_view format, int oldest, int newest)
    : name_(std::move(file_name)), contents_(std::move(contents)) {
  const std::string header = fmt::format("{} {}", format, newest);
  std::string_view rest = contents_;
  int number = 0;
  bool seen_header = false;
  while (!rest.empty()) {
    ++number;
    const size_t end = rest.find('\n');
    std::string_view line = rest.substr(0, end);
    rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.size() > kMaxLine)
      throw InputError({name_, number, static_cast<int>(kMaxLine) + 1},
                       fmt::format("line is {} characters long", line.size()),
                       fmt::format("at most {}", kMaxLine));
    for (size_t i = 0; i < line.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(line[i]);
      if ((c < 0x20 && c != '\t') || c == 0x7f)
        throw InputError({name_, number, static_cast<int>(i) + 1},
                         fmt::format("control character 0x{:02x}", c), "printable text");
    }
    if (const size_t semi = line.find(';'); semi != std::string_view::npos) line = line.substr(0, semi);
    TextLine parsed{number, {}};
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      const size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
      if (i > start) parsed.fields.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
    }
    if (parsed.fields.empty()) continue;
    if (!seen_header) {
      std::string got;
      for (const auto& f : parsed.fields) got += (got.empty() ? "" : " ") + std::string(f.text);
      for (int v = newest; v >= oldest && version_ == 0; --v)
        if (got == fmt::format("{} {}", format, v)) version_ = v;
      if (version_ == 0) {
        std::string expected = fmt::format("\"{}\"", header);
        for (int v = newest - 1; v >= oldest; --v) expected += fmt::format(" or \"{} {}\"", format, v);
        throw InputError({name_, number, 1}, fmt::format("header is \"{}\"", got), expected);
      }
      seen_header = true;
      continue;
    }
    lines_.push_back(std::move(parsed));
  }
  if (!seen_header)
    throw InputError({name_, 0, 0}, "file is empty", fmt::format("a header line \"{}\"", header));
}

void TextFile::fail(const TextLine& line, const Field& field, const std::string& what,
                    const std::string& expected) const {
  throw InputError({name_, line.number, field.column}, what, expected);
}

void TextFile::fail(const TextLine& line, const std::string& what, const std::string& expected) const {
  throw InputError({name_, line.number, 1}, what, expected);
}

std::uint64_t TextFile::octal(const TextLine& line, const Field& field, std::uint64_t limit,
                              const char* what) const {
  std::uint64_t v = 0;
  for (size_t i = 0; i < field.text.size(); ++i) {
    const char c = field.text[i];
    if (c < '0' || c > '7')
      throw InputError({name_, line.number, field.column + static_cast<int>(i)},
                       fmt::format("'{}' in {} \"{}\"", c, what, field.text), "octal digits 0-7");
    v = v * 8 + static_cast<unsigned>(c - '0');
    if (v >= limit)
      fail(line, field, fmt::format("{} {} is too large", what, field.text),
           fmt::format("below {:o} octal", limit));
  }
  return v;
}

Word TextFile::word(const TextLine& line, const Field& field) const {
  return from_bits(octal(line, field, std::uint64_t{1} << kWordBits, "word"));
}

std::int64_t TextFile::decimal(const TextLine& line, const Field& field, std::int64_t min, std::int64_t max,
                               const char* what) const {
  std::string_view t = field.text;
  const bool negative = !t.empty() && t[0] == '-';
  if (negative) t.remove_prefix(1);
  if (t.empty() || t.size() > 19) fail(line, field, fmt::format("bad {} \"{}\"", what, field.text), "a decimal number");
  std::int64_t v = 0;
  for (char c : t) {
    if (c < '0' || c > '9') fail(line, field, fmt::format("bad {} \"{}\"", what, field.text), "a decimal number");
    if (v > (std::numeric_limits<std::int64_t>::max() - (c - '0')) / 10)
      fail(line, field, fmt::format("{} {} is too large", what, field.text), fmt::format("at most {}", max));
    v = v * 10 + (c - '0');
  }
  if (negative) v = -v;
  if (v < min || v > max)
    fail(line, field, fmt::format("{} {} is out of range", what, field.text), fmt::format("{} to {}", min, max));
  return v;
}

void TextFile::expect_fields(const TextLine& line, size_t count, const char* shape) const {
  if (line.fields.size() != count)
    fail(line, line.fields.size() > count ? line.fields[count] : line.fields.back(),
         fmt::format("line has {} field{}", line.fields.size(), line.fields.size() == 1 ? "" : "s"), shape);
}

std::string octal(std::uint64_t v, int digits) { return fmt::format("{:0{}o}", v, digits); }
std::string octal_word(Word w) { return octal(bits(w), 14); }

bool parse_octal_word(std::string_view text, Word& out) {
  if (text.size() != 14) return false;
  std::uint64_t v = 0;
  for (char c : text) {
    if (c < '0' || c > '7') return false;
    v = v * 8 + static_cast<std::uint64_t>(c - '0');
  }
  if (v > kWordMask) return false;
  out = from_bits(v);
  return true;
}

}  // namespace maniac
