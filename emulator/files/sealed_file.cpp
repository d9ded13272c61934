#include "emulator/files/sealed_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>

#include "emulator/files/input_error.hpp"

namespace maniac {

namespace {
constexpr std::string_view kKey = "checksum ";

std::string checksum(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  return fmt::format("{:016x}", h);
}
}  // namespace

std::string seal(std::string body) {
  const std::string sum = checksum(body);
  body += kKey;
  body += sum;
  body += '\n';
  return body;
}

std::string_view unseal(const std::string& file_name, std::string_view contents, std::string_view header) {
  if (contents.empty()) throw InputError({file_name, 0, 0}, "file is empty", fmt::format("a header line \"{}\"", header));
  std::string_view first = contents.substr(0, contents.find('\n'));
  if (!first.empty() && first.back() == '\r') first.remove_suffix(1);
  if (first != header)
    throw InputError({file_name, 1, 1}, fmt::format("header is \"{}\"", first.substr(0, 40)), fmt::format("\"{}\"", header));
  const int lines = static_cast<int>(std::count(contents.begin(), contents.end(), '\n')) + (contents.back() != '\n');
  const std::size_t start = contents.size() >= 2 ? contents.rfind('\n', contents.size() - 2) : std::string_view::npos;
  const std::size_t body_end = start == std::string_view::npos ? 0 : start + 1;
  const std::string_view last = contents.substr(body_end);
  if (contents.back() != '\n' || last.substr(0, kKey.size()) != kKey || last.size() != kKey.size() + 17)
    throw InputError({file_name, lines, 0}, "the file ends without its checksum line (cut short?)",
                     "a last line \"checksum\" and 16 hexadecimal digits");
  const std::string_view body = contents.substr(0, body_end);
  const std::string computed = checksum(body);
  const std::string_view saved = last.substr(kKey.size(), 16);
  if (saved != computed)
    throw InputError({file_name, lines, static_cast<int>(kKey.size()) + 1},
                     fmt::format("checksum {} does not match the contents ({}): the file is damaged", saved, computed),
                     "the file as maniac wrote it");
  return body;
}

}  // namespace maniac
