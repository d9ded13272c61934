// Helpers shared by the assembler's tests: in-memory sources and the test
// data folder.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "asm/assembler.hpp"
#include "emulator/files/atomic_file.hpp"

namespace maniac::assembly::testing {

inline std::string data_path(const std::string& relative) { return std::string(MANIAC_TEST_DATA) + "/" + relative; }

// Reads include files from the test data folder, so that messages name them
// by their short, stable paths (bad/loop_a.mas rather than /work/...).
inline FileReader test_data_reader() {
  const FileReader disk = disk_reader();
  return [disk](const std::string& path, std::string& contents, std::string& error) {
    return disk(data_path(path), contents, error);
  };
}

// Includes from a map of names to texts.
inline FileReader memory_reader(std::map<std::string, std::string> files) {
  return [files](const std::string& path, std::string& contents, std::string& error) {
    const auto it = files.find(path);
    if (it == files.end()) {
      error = "No such file or directory";
      return false;
    }
    contents = it->second;
    return true;
  };
}

inline Assembly assemble_text(const std::string& text, std::map<std::string, std::string> files = {}) {
  return assemble("test.mas", text, memory_reader(std::move(files)));
}

inline std::string errors_of(const std::string& text) { return format_diagnostics(assemble_text(text)); }

}  // namespace maniac::assembly::testing
