#include "asm/source.hpp"

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/input_limits.hpp"

namespace maniac::assembly {

// Through the one reader (emulator/files/atomic_file.hpp): a folder, a device or
// pipe and a file larger than a source can be are refused before any of it
// is read (a regular file of gigabytes was read whole before).
FileReader disk_reader() {
  return [](const std::string& path, std::string& contents, std::string& error) {
    try {
      contents = read_file(path, kAssemblySource);
      return true;
    } catch (const UnreadableFile& e) {
      error = e.reason();
      return false;
    }
  };
}

std::vector<std::string> split_lines(std::string_view contents) {
  std::vector<std::string> lines;
  while (!contents.empty()) {
    const size_t end = contents.find('\n');
    std::string_view line = contents.substr(0, end);
    contents = end == std::string_view::npos ? std::string_view{} : contents.substr(end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.emplace_back(line);
  }
  return lines;
}

size_t char_literal_length(std::string_view text, size_t at) {
  if (at >= text.size() || text[at] != '\'') return 0;
  if (at + 2 < text.size() && text[at + 1] != '\\' && text[at + 2] == '\'') return 3;
  if (at + 3 < text.size() && text[at + 1] == '\\' && text[at + 3] == '\'') return 4;
  return 0;
}

std::string_view code_part(std::string_view line) {
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (const size_t n = char_literal_length(line, i); n > 0) {
      i += n - 1;
    } else if (c == '"') {
      const size_t close = line.find('"', i + 1);
      if (close == std::string_view::npos) return line;
      i = close;
    } else if (c == ';') {
      return line.substr(0, i);
    }
  }
  return line;
}

}  // namespace maniac::assembly
