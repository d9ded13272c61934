// The monitor: a SIMH-like console on the machine (`maniac monitor`).
//
// A Monitor owns one Machine and attaches its debugging aids only through the
// machine's Instruments (breakpoint and watch bitsets, the before_order and
// on_access hooks, jump recording), so `maniac run` never pays for them.
// Commands come one line at a time from a script, standard input or the
// readline front end (monitor_readline.cpp); docs/monitor.md is the reference.
//
// Exit codes of a script: 0 all commands ran and every assertion held;
// 1 a command failed (a file that cannot be read, ...); 2 a bad command;
// 3 an assertion failed; 130 a run was interrupted (Ctrl-C); `quit N` gives N,
// `quit stop` the exit code of the last stop (as `maniac run` gives it).
#pragma once

#include <atomic>
#include <csignal>
#include <cstdint>
#include <fstream>
#include <iosfwd>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "emulator/files/atomic_file.hpp"
#include "emulator/machine.hpp"
#include "emulator/monitor_history.hpp"
#include "emulator/console/monitor_parse.hpp"
#include "emulator/console/monitor_points.hpp"
#include "emulator/run_report.hpp"

namespace maniac::monitor {

// A failed `assert`: its text is the whole message.
class AssertionFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Outcome { Ok, Failed, Usage, AssertFailed, Quit, Interrupted };

inline constexpr int kExitFailed = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitAssert = 3;
inline constexpr int kExitInterrupted = 130;
int exit_code(Outcome o);

// What a run may do before it stops on its own.
struct GoLimit {
  std::uint64_t orders = 0;  // 0: no limit
  Nanoseconds time = 0;      // 0: no limit
};

class Monitor {
 public:
  Monitor(std::ostream& out, std::ostream& err, const std::string& profile = "maniac");
  ~Monitor();
  Monitor(const Monitor&) = delete;
  Monitor& operator=(const Monitor&) = delete;

  // Runs one command line, printing its output and any complaint.
  Outcome execute(std::string_view line);
  // Runs commands to the end (or the first failure, or quit); the exit code.
  int run_script(std::istream& in, const std::string& name);
  // The readline console (monitor_readline.cpp); the exit code.
  int interact();
  // Ends the session: the trace, if on, is renamed into place. The exit code
  // of a session that ended with `code`: a trace that cannot be written
  // makes an otherwise good session fail.
  int end_session(int code);

  // Loads an image, tape, drum or state: `kind` is one of those, or empty to
  // tell by the file's first line. Throws on a bad file.
  void load_file(const std::string& path, std::string kind = {});

  Machine& machine() { return *m_; }
  const Stop& last_stop() const { return last_stop_; }
  const std::string& last_error() const { return last_error_; }
  int quit_code() const { return quit_code_; }
  void set_echo(bool on) { echo_ = on; }
  void set_version(std::string v) { version_ = std::move(v); }  // for `show version` (the program's, given by the CLI)
  // At most `orders` orders in all the runs still to come (run, continue,
  // step, and a breakpoint's continue), each stopping at its order limit once
  // they are spent: `maniac monitor --max-orders`, so a script cannot hang,
  // and the fuzzer, whose inputs write endless loops.
  void limit_orders(std::uint64_t orders) { order_budget_ = orders; }

  // The command a word names (its name, an alias or a unique prefix), or
  // empty: what the line would run.
  static std::string_view command_named(std::string_view word);

  static std::vector<std::string> command_names();  // for completion and help
  static std::vector<std::string> keywords(std::string_view command);

 private:
  struct Command {
    std::string_view name;
    std::string_view aliases;  // space-separated
    std::string_view usage;
    std::string_view summary;
    std::string_view help;     // more lines and examples
    void (Monitor::*handler)(Args&);
    bool runs_machine = false;  // not allowed in a breakpoint's commands
    bool formats = false;       // takes /o /f /i /s
  };
  static const std::vector<Command>& commands();
  static const Command* find_command(std::string_view name);  // a name, an alias or a unique prefix
  static std::vector<std::string> commands_starting(std::string_view prefix);

  // Commands (monitor_commands.cpp).
  void cmd_help(Args& a);
  void cmd_load(Args& a);
  void cmd_save(Args& a);
  void cmd_restore(Args& a);
  void cmd_reset(Args& a);
  void cmd_run(Args& a);
  void cmd_continue(Args& a);
  void cmd_step(Args& a);
  void cmd_break(Args& a);
  void cmd_watch(Args& a);
  void cmd_list(Args& a);
  void cmd_delete(Args& a);
  void cmd_examine(Args& a);
  void cmd_deposit(Args& a);
  void cmd_history(Args& a);
  void cmd_jumps(Args& a);
  void cmd_trace(Args& a);
  void cmd_show(Args& a);
  void cmd_set(Args& a);
  void cmd_throttle(Args& a);
  void cmd_assert(Args& a);
  void cmd_echo(Args& a);
  void cmd_quit(Args& a);
  void cmd_do(Args& a);
  void cmd_attach(Args& a);
  void cmd_detach(Args& a);

  // The run loop (monitor.cpp): runs to a stop the user should see, taking
  // breakpoint counts, candidates and command lists into account.
  Stop go(const GoLimit& limit, bool show_each, bool check_first = false);
  GoLimit parse_limit(Args& a);
  void report_stop(const Stop& s, const Point* bp);
  void attach();  // (re)installs the instruments on the machine
  void changed_word(std::uint32_t word);
  void changed_memory();
  void forget_execution();  // control moved by hand: no previous order
  std::string examine_word(std::uint32_t address, char format) const;
  char take_switches(Args& a);  // -o -d -f -m: examine's /o /i /f /s
  Word deposit_word(Args& a, char format, std::string_view what);
  std::string symbolic(Word w) const;
  std::string order_text(std::uint32_t order20) const;
  void print(std::string_view text);
  void complain(std::string_view message);
  // attach/detach (monitor_attach.cpp). The printer's new characters go to
  // its attached file after every command; before the machine's printer is
  // cleared (reset, run, load) what it holds is sent first.
  void sync_printer();
  void printer_cleared() { printer_sent_ = m_->printer.output.size(); }
  std::string detach(std::string_view device);  // what it did, for the user
  std::string attached_to(std::string_view device) const;  // for show devices

  std::ostream& out_;
  std::ostream& err_;
  std::unique_ptr<Machine> m_;
  Symbols symbols_;
  std::vector<Section> sections_;
  std::uint32_t start_slot_ = 0;
  std::string image_path_;
  Points points_;
  History history_;
  std::optional<std::uint32_t> previous_slot_;
  AtomicStream trace_;  // whole or absent to a reader: renamed into place at trace off
  std::string trace_path_;
  Range trace_range_{0, kMemoryWords - 1};
  std::string tape_file_;        // attach tape: the file the tape came from
  AtomicStream printer_file_;    // attach printer: whole or absent to a reader, renamed at detach
  std::size_t printer_sent_ = 0; // characters of the printer's output already in printer_file_
  std::string drum_file_;        // attach drum: written back at detach unless read-only
  bool drum_read_only_ = false;
  Stop last_stop_;
  bool throttle_ = false;             // at the machine's own speed (set throttle 1953, throttle on)
  std::uint64_t throttle_rate_ = 0;   // orders a wall-clock second (set throttle RATE); 0: none
  std::string version_ = "(version not known)";
  int do_depth_ = 0;                  // nested `do` scripts
  std::optional<std::uint64_t> order_budget_;  // orders left to all runs (limit_orders)
  bool echo_ = false;
  bool in_actions_ = false;
  bool interactive_ = false;
  Outcome pending_ = Outcome::Ok;  // a failure inside a breakpoint's commands
  int quit_code_ = 0;
  bool quit_requested_ = false;
  char format_ = 0;                // examine's /o /f /i /s, 0 for all
  std::string where_;              // "file:line: " while a script runs
  std::string last_error_;
};

// Ctrl-C: while a run is going the handler asks that machine to stop between orders.
extern std::atomic<Machine*> g_running;
extern volatile std::sig_atomic_t g_prompt_interrupt;
extern "C" void monitor_on_interrupt(int);

}  // namespace maniac::monitor
