#include "emulator/devices.hpp"

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/input_limits.hpp"
#include "emulator/files/text_lines.hpp"

namespace maniac {

Tape parse_tape(const std::string& file_name, std::string contents) {
  const TextFile file(file_name, std::move(contents), "maniac-tape", 1);
  Tape tape;
  for (const TextLine& line : file.lines()) {
    file.expect_fields(line, 1, "one word (octal) a line");
    tape.words.push_back(file.word(line, line.fields[0]));
  }
  return tape;
}

Tape load_tape(const std::string& path) { return parse_tape(path, read_file(path, kTapeFile)); }

std::string format_tape(const Tape& tape) {
  std::string out = "maniac-tape 1\n";
  for (Word w : tape.words) out += octal_word(w) + "\n";
  return out;
}

}  // namespace maniac
