#include "emulator/image.hpp"

#include <fmt/format.h>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/input_limits.hpp"
#include "emulator/files/text_lines.hpp"

namespace maniac {

namespace {
bool valid_symbol(std::string_view s) {
  if (s.empty()) return false;
  auto head = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == '.'; };
  if (!head(s[0])) return false;
  for (char c : s)
    if (!head(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}
}  // namespace

Image parse_image(const std::string& file_name, std::string contents) {
  const TextFile file(file_name, std::move(contents), "maniac-image", 1, 2);
  Image image;
  bool seen_start = false;
  for (const TextLine& line : file.lines()) {
    const Field& first = line.fields[0];
    if (first.text == "start") {
      if (line.fields.size() != 2 && line.fields.size() != 3)
        file.fail(line, "start line has the wrong number of fields", "start ADDRESS [L|R]");
      if (seen_start) file.fail(line, first, "second start line", "at most one");
      seen_start = true;
      image.start_word = static_cast<std::uint32_t>(file.octal(line, line.fields[1], kMemoryWords, "start address"));
      if (line.fields.size() == 3) {
        const auto half = line.fields[2].text;
        if (half != "L" && half != "R") file.fail(line, line.fields[2], fmt::format("half \"{}\"", half), "L or R");
        image.start_right = half == "R";
      }
    } else if (first.text == "sym") {
      if (file.version() == 1 || line.fields.size() != 4) file.expect_fields(line, 3, file.version() == 1 ? "sym NAME VALUE" : "sym NAME VALUE [R]");
      if (!valid_symbol(line.fields[1].text))
        file.fail(line, line.fields[1], fmt::format("bad symbol name \"{}\"", line.fields[1].text),
                  "a letter, '_' or '.', then letters, digits, '_' or '.'");
      const bool right = line.fields.size() == 4;
      if (right && line.fields[3].text != "R")
        file.fail(line, line.fields[3], fmt::format("half \"{}\"", line.fields[3].text), "R (a left half is written without one)");
      image.symbols.push_back({std::string(line.fields[1].text),
                               static_cast<std::uint32_t>(file.octal(line, line.fields[2], 1u << 20, "symbol value")), right});
    } else if (first.text == "printout") {
      if (line.fields.size() < 2) file.fail(line, "printout line without its declaration", "printout ROLE TAG NAME:SCALE ...");
      // The declaration as written, its own spacing kept: from its first field to its last.
      const char* from = line.fields[1].text.data();
      const char* to = line.fields.back().text.data() + line.fields.back().text.size();
      image.printout.push_back(parse_printout_shape(std::string(from, to), {file.name(), line.number, line.fields[1].column}));
    } else {
      file.expect_fields(line, 2, "ADDRESS WORD, both octal");
      const auto address = static_cast<std::uint32_t>(file.octal(line, first, kMemoryWords, "address"));
      if (image.present.test(address))
        file.fail(line, first, fmt::format("address {} given twice", octal(address, 4)), "each address once");
      image.set(address, file.word(line, line.fields[1]));
    }
  }
  return image;
}

Image load_image(const std::string& path) { return parse_image(path, read_file(path, kImageFile)); }

std::string format_image(const Image& image) {
  std::string out = "maniac-image 2\n";
  if (image.start_word != 0 || image.start_right)
    out += fmt::format("start {} {}\n", octal(image.start_word, 4), image.start_right ? 'R' : 'L');
  for (const auto& s : image.symbols) out += fmt::format("sym {} {}{}\n", s.name, octal(s.value, 4), s.right ? " R" : "");
  for (const auto& p : image.printout) out += "printout " + format_printout_shape(p) + "\n";
  for (std::uint32_t a = 0; a < kMemoryWords; ++a)
    if (image.present.test(a)) out += fmt::format("{} {}\n", octal(a, 4), octal_word(image.words[a]));
  return out;
}

void save_image(const std::string& path, const Image& image) { write_file_atomically(path, format_image(image)); }

}  // namespace maniac
