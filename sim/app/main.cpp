// maniac: one command for the machine, its assembly language and the 1953 methods.
#include <fmt/core.h>

#include <exception>

#include "emulator/cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{"maniac: the 1953 Los Alamos particle computation on an emulated MANIAC I"};
  app.require_subcommand(1);
  maniac::register_machine_commands(app);
  maniac::register_assembler_commands(app);
  maniac::register_sim_commands(app);
  maniac::register_program_commands(app);
  maniac::register_report_commands(app);
  CLI::App* bench = app.add_subcommand("bench", "Measure: accuracy against run time, stability under stress, emulator speed");
  bench->require_subcommand(1);
  maniac::register_accuracy_commands(*bench);
  maniac::register_stability_commands(*bench);
  maniac::register_speed_commands(*bench);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and friends exit 0; every mistake on the command line exits 2.
    // A command's own result (exit_with) keeps its code.
    const int code = app.exit(e);
    if (dynamic_cast<const CLI::RuntimeError*>(&e) != nullptr) return code;
    return code == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "maniac: {}\n", e.what());
    return 1;
  }
  return 0;
}
