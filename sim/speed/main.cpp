// maniac-speed: `maniac bench speed` on its own, so the measurement builds
// without the rest of the command (and its dispatch variants build quickly).
#include <fmt/core.h>

#include <exception>

#include "emulator/cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{"maniac-speed: the emulator's speed on the neighbour program (maniac bench speed)"};
  app.require_subcommand(1);
  CLI::App* bench = app.add_subcommand("bench", "Measure");
  bench->require_subcommand(1);
  maniac::register_speed_commands(*bench);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    fmt::print(stderr, "maniac-speed: {}\n", e.what());
    return 1;
  }
  return 0;
}
