// Files a run goes on from (saved machine states, native checkpoints) end
// with a line "checksum H", H being the FNV-1a 64-bit hash of every byte
// before that line, as 16 hexadecimal digits. A file cut short or damaged is
// then rejected whole, before any of it is read: never loaded half.
#pragma once

#include <string>
#include <string_view>

namespace maniac {

std::string seal(std::string body);  // body + "checksum H\n"
// Checks that the file begins with `header` (a whole first line) and ends with
// a checksum line that matches; returns the body. Throws InputError.
std::string_view unseal(const std::string& file_name, std::string_view contents, std::string_view header);

}  // namespace maniac
