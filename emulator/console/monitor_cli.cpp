// `maniac monitor [IMAGE] [--script FILE]`: the console (emulator/console/monitor.hpp).
#include <fmt/format.h>
#include <unistd.h>

#include <iostream>
#include <memory>
#include <sstream>

#include "emulator/files/atomic_file.hpp"
#include "emulator/cli.hpp"
#include "emulator/console/monitor.hpp"
#include "emulator/files/input_limits.hpp"

namespace maniac {

extern const char* const kVersion;  // made at build time (sim/app/version.cmake), linked into the program
extern const char* const kCommit;

namespace {

struct MonitorOptions {
  std::string image, script, profile = "maniac", tape, drum;
  bool echo = false;
  std::uint64_t max_orders = 0;  // 0: no limit
};

int monitor_command(const MonitorOptions& o) {
  monitor::Monitor mon(std::cout, std::cerr, o.profile);
  mon.set_echo(o.echo);
  if (o.max_orders != 0) mon.limit_orders(o.max_orders);
  mon.set_version(fmt::format("{} (commit {})", kVersion, kCommit));
  try {
    if (!o.image.empty()) mon.load_file(o.image);
    if (!o.tape.empty()) mon.load_file(o.tape, "tape");
    if (!o.drum.empty()) mon.load_file(o.drum, "drum");
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return monitor::kExitFailed;
  }
  if (!o.script.empty()) {
    // Through the one file reader: a folder or /dev/zero is refused, not
    // taken for an empty script.
    std::istringstream in;
    try {
      in.str(read_file(o.script, kMonitorScript));
    } catch (const std::exception& e) {
      std::cerr << fmt::format("error: {}\n", e.what());
      return monitor::kExitFailed;
    }
    return mon.end_session(mon.run_script(in, o.script));
  }
  if (isatty(STDIN_FILENO)) return mon.end_session(mon.interact());
  return mon.end_session(mon.run_script(std::cin, "<stdin>"));
}

}  // namespace

void register_monitor_command(CLI::App& app) {
  auto o = std::make_shared<MonitorOptions>();
  CLI::App* cmd = app.add_subcommand("monitor", "Debug a program on the machine: a SIMH-like console (docs/monitor.md)");
  cmd->add_option("image", o->image, "Memory image or saved state to load first");
  cmd->add_option("--script", o->script, "Run the commands in this file and exit (exit codes in docs/monitor.md)");
  cmd->add_option("--profile", o->profile, "Machine profile: a name in emulator/profiles or a path")->capture_default_str();
  cmd->add_option("--tape", o->tape, "Input tape to load");
  cmd->add_option("--drum", o->drum, "Drum contents to load");
  cmd->add_flag("--echo", o->echo, "Print each command before its output");
  cmd->add_option("--max-orders", o->max_orders,
                  "At most N orders in all the session's runs (then each run stops at its order limit): a script cannot hang")
      ->check(CLI::PositiveNumber);
  cmd->callback([o] {
    const int code = monitor_command(*o);
    if (code != 0) exit_with(code);
  });
}

}  // namespace maniac
