#include "emulator/files/toml_file.hpp"

#include <fmt/format.h>

namespace maniac {

Location location_of(const std::string& file_name, const toml::source_region& region) {
  return {file_name, static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
}

toml::table parse_toml(const std::string& file_name, const std::string& text) {
  int line = 1, column = 1;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x80 || c == 0 || (c < 0x20 && c != '\n' && c != '\r' && c != '\t'))
      throw InputError({file_name, line, column}, fmt::format("character 0x{:02x}", c), "ASCII text");
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  try {
    return toml::parse(text, file_name);
  } catch (const toml::parse_error& e) {
    throw InputError(location_of(file_name, e.source()), std::string(e.description()), "a TOML file");
  }
}

}  // namespace maniac
