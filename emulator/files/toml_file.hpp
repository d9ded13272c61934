// Reading a TOML file (profiles, scenes) with located errors. Text must be
// ASCII: toml++ 3.3 (Debian 12) reaches an "unreachable" point, undefined
// behaviour, on some non-ASCII characters (found by fuzz_machine_files), so
// they are refused before the parser sees them.
#pragma once

#include <string>
#include <toml++/toml.h>

#include "emulator/files/input_error.hpp"

namespace maniac {

toml::table parse_toml(const std::string& file_name, const std::string& text);
Location location_of(const std::string& file_name, const toml::source_region& region);

}  // namespace maniac
