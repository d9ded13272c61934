#include "emulator/files/home.hpp"

#include <cstdlib>

namespace maniac {

std::string home_directory() {
  if (const char* env = std::getenv("MANIAC_HOME"); env != nullptr && *env != '\0') return env;
  return MANIAC_DEFAULT_HOME;
}

std::string home_path(const std::string& relative) { return home_directory() + "/" + relative; }

}  // namespace maniac
