// Each room of the project registers its own subcommands of `maniac`; main
// only calls these, so no file knows every command.
#pragma once

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include "emulator/files/input_error.hpp"

namespace maniac {

// One convention for every command of the binary (docs/machine.md, "Exit
// codes"): 0 success, 1 bad input (a located error) or an output that cannot
// be written, 2 a usage error (the command line), 130 interrupted; `maniac
// run` adds its stop codes, the monitor its own (docs/monitor.md).
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInterrupted = 130;

// Writes a message to stderr and never throws: an error must still end the
// command with its code when stderr itself cannot be written (2>/dev/full).
inline void say_error(std::string_view text) noexcept {
  std::fwrite(text.data(), 1, text.size(), stderr);
  std::fflush(stderr);
}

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

// Runs a command's body: a located input error exits 1 with its message, any
// other failure exits 1 named by the command (`maniac WHAT: ...`); exit_with passes.
template <typename F>
void guarded(const char* what, F&& body) {
  try {
    body();
  } catch (const CLI::Error&) {
    throw;
  } catch (const InputError& e) {
    say_error(std::string(e.what()) + "\n");
    exit_with(kExitBadInput);
  } catch (const std::exception& e) {
    say_error(fmt::format("maniac {}: {}\n", what, e.what()));
    exit_with(kExitBadInput);
  }
}

// A whole-number option checked where it is parsed: a sign, a fraction or a
// number past `max` is a usage error naming the option (CLI11 alone would take
// "-1" for an unsigned option as 2^64 - 1).
inline CLI::Option* add_count(CLI::App* app, const std::string& name, std::uint64_t& into, const std::string& about,
                              std::uint64_t min, std::uint64_t max) {
  const std::string flag = name.substr(name.rfind(',') + 1);
  CLI::Option* opt = app->add_option_function<std::string>(
      name,
      [&into, flag, min, max](const std::string& text) {
        std::uint64_t v = 0;
        bool ok = !text.empty() && text.size() <= 20;
        for (char c : text) {
          if (!ok) break;
          const auto digit = static_cast<std::uint64_t>(c - '0');
          ok = c >= '0' && c <= '9' && digit <= max && v <= (max - digit) / 10;
          v = v * 10 + digit;
        }
        if (!ok || v < min)
          throw CLI::ValidationError(flag, fmt::format("\"{}\" is not a whole number from {} to {}", text, min, max));
        into = v;
      },
      about + fmt::format(" [default: {}]", into));
  opt->type_name("N");
  return opt;
}

}  // namespace maniac
