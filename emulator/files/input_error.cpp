#include "emulator/files/input_error.hpp"

#include <fmt/format.h>

namespace maniac {

std::string format_location(const Location& where) {
  const std::string& file = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line <= 0) return file;
  if (where.column <= 0) return fmt::format("{}:{}", file, where.line);
  return fmt::format("{}:{}:{}", file, where.line, where.column);
}

namespace {
std::string compose(const Location& where, const std::string& what, const std::string& expected) {
  if (expected.empty()) return fmt::format("{}: error: {}", format_location(where), what);
  return fmt::format("{}: error: {} (expected {})", format_location(where), what, expected);
}
}  // namespace

InputError::InputError(Location where, const std::string& what, const std::string& expected)
    : std::runtime_error(compose(where, what, expected)), where_(std::move(where)) {}

}  // namespace maniac
