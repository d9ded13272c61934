// A profile's text read as the file p.toml: the located error it gives, or
// "(no error)". The profile tests and the semantics tests both ask it.
#pragma once

#include <string>

#include "emulator/files/input_error.hpp"
#include "emulator/profile.hpp"

namespace maniac::test {

inline std::string profile_error(const std::string& text) {
  try {
    parse_profile("p.toml", text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace maniac::test
