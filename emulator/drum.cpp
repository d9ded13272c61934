#include "emulator/drum.hpp"

#include <fmt/format.h>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/input_limits.hpp"
#include "emulator/files/text_lines.hpp"

namespace maniac {

Drum parse_drum(const std::string& file_name, std::string contents, std::uint32_t capacity) {
  const TextFile file(file_name, std::move(contents), "maniac-drum", 1);
  Drum drum;
  drum.words.assign(capacity, 0);
  std::vector<bool> seen(capacity, false);
  for (const TextLine& line : file.lines()) {
    file.expect_fields(line, 2, "DRUMADDRESS WORD, both octal");
    const auto address = file.octal(line, line.fields[0], capacity, "drum address");
    if (seen[address])
      file.fail(line, line.fields[0], fmt::format("drum address {} given twice", octal(address, 6)), "each address once");
    seen[address] = true;
    drum.words[address] = file.word(line, line.fields[1]);
  }
  return drum;
}

Drum load_drum(const std::string& path, std::uint32_t capacity) { return parse_drum(path, read_file(path, kDrumFile), capacity); }

std::string format_drum(const Drum& drum) {
  std::string out = "maniac-drum 1\n";
  for (std::size_t a = 0; a < drum.words.size(); ++a)
    if (drum.words[a] != 0) out += fmt::format("{} {}\n", octal(a, 6), octal_word(drum.words[a]));
  return out;
}

void save_drum(const std::string& path, const Drum& drum) { write_file_atomically(path, format_drum(drum)); }

}  // namespace maniac
