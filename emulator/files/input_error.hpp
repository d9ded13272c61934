// A located complaint about a file a user gave us: every reader of every
// format (images, tapes, drums, profiles, scenes, assembly) reports this way.
#pragma once

#include <stdexcept>
#include <string>

namespace maniac {

struct Location {
  std::string file;
  int line = 0;    // 1-based; 0 when the problem is the file as a whole
  int column = 0;  // 1-based; 0 when the whole line is meant
};

// Formats as "file:line:col: error: what (expected ...)".
class InputError : public std::runtime_error {
 public:
  InputError(Location where, const std::string& what, const std::string& expected = {});
  const Location& where() const { return where_; }

 private:
  Location where_;
};

std::string format_location(const Location& where);

}  // namespace maniac
