// A `maniac` command run inside the test's own process, with only the rooms'
// commands it registers (a test links no more of the binary than it needs):
// the exit code CLI11 gives a parse or usage error, else 0 (a command's own
// failure throws out of the callback, as in the binary before main catches it).
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "emulator/cli.hpp"

namespace maniac::testing {

inline int run_in_process(const std::vector<std::string>& args, std::initializer_list<void (*)(CLI::App&)> rooms) {
  CLI::App app{"maniac"};
  app.require_subcommand(1);
  for (auto room : rooms) room(app);
  std::vector<const char*> argv{"maniac"};
  for (const auto& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code();
  }
  return 0;
}

}  // namespace maniac::testing
