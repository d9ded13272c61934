// maniac: one command for the machine, its assembly language and the 1953
// methods: the command line every room registers into (sim/app/main.cpp calls it).
#include <fmt/core.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "emulator/cli.hpp"

namespace maniac {
extern const char* const kVersion;  // the build's own (sim/app/version.cmake)
extern const char* const kCommit;
void set_report_build(const char* version, const char* commit);  // sim/report/cli.cpp: the report's front matter names them
int run_command_line(int argc, char** argv);
}  // namespace maniac

namespace {

// What the command wrote to stdout must have reached it: `maniac disasm
// prog.img > /dev/full` fails, not exits 0 with nothing written.
int check_stdout(int code) {
  std::cout.flush();
  const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || std::cout.fail();
  if (!failed) return code;
  const int err = errno;
  maniac::say_error(fmt::format("maniac: cannot write the standard output: {}\n", std::strerror(err != 0 ? err : EIO)));
  return code == 0 ? maniac::kExitBadInput : code;
}

// The first word that is no option must be a command: named as such when it is not.
bool unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  const std::string word = argv[1];
  std::string names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == word) return false;
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  maniac::say_error(fmt::format("maniac: unknown command \"{}\" (expected one of: {}; maniac --help says what each does)\n",
                                word, names));
  return true;
}

// An example line for every command's --help, kept here in one table so that
// a command without one is seen at a glance (tests/docs: every --help has
// one). A command whose own footer already gives an example keeps it.
void add_examples(CLI::App& app, const std::string& path = "") {
  static const std::vector<std::pair<std::string, std::string>> examples = {
      {"asm", "maniac asm asm/programs/neighbour.mas -o neighbour.img --listing neighbour.lst"},
      {"disasm", "maniac disasm neighbour.img -o neighbour_again.mas"},
      {"monitor", "maniac monitor neighbour.img --tape problem1.tape"},
      {"native", "maniac native --scene problem1 --cycles 36 --csv problem1.csv"},
      {"precision", "maniac precision --scene problem1 --cycles 36"},
      {"reproduce", "maniac reproduce --out out --cycles 100   (then open out/report.html)"},
      {"bench", "maniac bench robustness --quick"},
      {"bench skip", "maniac bench skip --rounds 3"},
      {"bench jobs", "maniac bench jobs run jobs.txt -j 2"},
      {"bench jobs run", "maniac bench jobs run jobs.txt -j 2"},
      {"bench jobs merge", "maniac bench jobs merge results -o merged.jsonl"},
      {"bench accuracy", "maniac bench accuracy --sweep ci --dir out/accuracy"},
      {"bench accuracy list", "maniac bench accuracy list --sweep ci -o jobs.txt"},
      {"bench accuracy run", "maniac bench accuracy run --scene problem1 --engine native -o result.jsonl"},
      {"bench accuracy report", "maniac bench accuracy report merged.jsonl --dir out/accuracy"},
      {"bench robustness", "maniac bench robustness --quick --out out/robustness"},
      {"bench stability", "maniac bench stability --quick --out out/stability"},
      {"bench speed", "maniac bench speed --scene problem1 --cycles 10"},
  };
  for (CLI::App* sub : app.get_subcommands({})) {
    const std::string name = path.empty() ? sub->get_name() : path + " " + sub->get_name();
    const std::string footer = sub->get_footer();
    if (footer.find("Example") == std::string::npos)
      for (const auto& [command, example] : examples)
        if (command == name) sub->footer(footer.empty() ? "Example: " + example : footer + "\nExample: " + example);
    add_examples(*sub, name);
  }
}

}  // namespace

int maniac::run_command_line(int argc, char** argv) {
  CLI::App app{"maniac: the 1953 Los Alamos particle computation on an emulated MANIAC I"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("maniac {} (commit {})", maniac::kVersion, maniac::kCommit));
  app.footer(
      "Exit codes, the same for every command: 0 success; 1 bad input (a located error: file:line:col) or an "
      "output that cannot be written; 2 a usage error (the command line); 130 interrupted (Ctrl-C, SIGTERM). "
      "`maniac run` also stops with its own codes (20 order limit, 21 time limit, ...: docs/machine.md). "
      "Options are spelt alike: -o/--out an output, -j jobs, -q/--quiet less printing. `maniac COMMAND --help` "
      "gives each command's options and an example.");
  maniac::register_machine_commands(app);
  maniac::register_assembler_commands(app);
  maniac::register_sim_commands(app);
  maniac::register_program_commands(app);
  maniac::set_report_build(maniac::kVersion, maniac::kCommit);
  maniac::register_report_commands(app);
  CLI::App* bench = app.add_subcommand("bench", "Measure: accuracy against run time, stability under stress, emulator speed");
  bench->require_subcommand(1);
  maniac::register_accuracy_commands(*bench);
  maniac::register_stability_commands(*bench);
  maniac::register_speed_commands(*bench);
  add_examples(app);
  // maniac's own, after the commands took the footer above as theirs.
  app.footer(app.get_footer() + "\nExample: maniac reproduce --out out   (the report of every program: out/report.html)");
  if (unknown_command(app, argc, argv)) return maniac::kExitUsage;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and friends exit 0; every mistake on the command line exits 2.
    // A command's own result (exit_with) keeps its code.
    int code = 0;
    try {
      code = app.exit(e);
    } catch (...) {
      code = maniac::kExitUsage;
    }
    if (dynamic_cast<const CLI::RuntimeError*>(&e) != nullptr) return check_stdout(code);
    return check_stdout(code == 0 ? 0 : maniac::kExitUsage);
  } catch (const std::exception& e) {
    // Never throws: a message that cannot be written still ends with its code.
    maniac::say_error(fmt::format("maniac: {}\n", e.what()));
    return check_stdout(maniac::kExitBadInput);
  } catch (...) {
    maniac::say_error("maniac: an unexpected error\n");
    return check_stdout(maniac::kExitBadInput);
  }
  return check_stdout(0);
}
