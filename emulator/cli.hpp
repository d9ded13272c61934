// Each room of the project registers its own subcommands of `maniac`; main
// only calls these, so no file knows every command.
#pragma once

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <exception>

#include "emulator/input_error.hpp"

namespace maniac {

void register_machine_commands(CLI::App& app);    // emulator/: run, monitor
void register_monitor_command(CLI::App& app);     // emulator/monitor_cli.cpp
void register_assembler_commands(CLI::App& app);  // asm/: asm, disasm
void register_sim_commands(CLI::App& app);        // sim/: native, precision, ...
void register_program_commands(CLI::App& app);    // sim/programs/: tape, compare, ...
void register_report_commands(CLI::App& app);     // sim/report/: reproduce
// The subcommands of `maniac bench`, one room each.
void register_accuracy_commands(CLI::App& bench);   // sim/accuracy/
void register_stability_commands(CLI::App& bench);  // sim/stability/
void register_speed_commands(CLI::App& bench);      // sim/speed/

// Ends the current command with this exit code (and no further message).
[[noreturn]] inline void exit_with(int code) { throw CLI::RuntimeError(code); }

// Runs a command's body: a located input error exits 2 with its message, any
// other failure exits 1 named by the command (`maniac WHAT: ...`); exit_with passes.
template <typename F>
void guarded(const char* what, F&& body) {
  try {
    body();
  } catch (const CLI::Error&) {
    throw;
  } catch (const InputError& e) {
    fmt::print(stderr, "{}\n", e.what());
    exit_with(2);
  } catch (const std::exception& e) {
    fmt::print(stderr, "maniac {}: {}\n", what, e.what());
    exit_with(1);
  }
}

}  // namespace maniac
