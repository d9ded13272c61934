// The monitor's commands: the table (names, usage, help with examples) and
// what each one does. docs/monitor.md is written from this table.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <ostream>
#include <sstream>

#include "emulator/files/atomic_file.hpp"
#include "emulator/charset.hpp"
#include "emulator/console/monitor.hpp"
#include "emulator/console/raster.hpp"
#include "emulator/files/input_limits.hpp"
#include "emulator/state.hpp"
#include "emulator/files/text_lines.hpp"
#include "emulator/trace.hpp"

namespace maniac::monitor {

const std::vector<Monitor::Command>& Monitor::commands() {
  static const std::vector<Command> table = {
      {"help", "? h", "help [COMMAND]", "list the commands, or explain one",
       "  help            every command with a line about it\n  help break      how to set a breakpoint, with examples\n",
       &Monitor::cmd_help},
      {"load", "", "load [image|tape|drum|state] FILE", "load a memory image, input tape, drum or saved state",
       "Without a kind the file's first line tells (maniac-image, maniac-tape, ...).\n"
       "An image replaces the memory, sets control to its start, clears the registers\n"
       "and the clock, and brings its symbols (`sym NAME VALUE`) for addresses.\n"
       "  load prog.img\n  load tape data.tape\n  load state saved.state\n",
       &Monitor::cmd_load},
      {"save", "", "save [state|drum|printer|image] FILE", "save the whole machine (default), the drum, the printer output or the memory",
       "  save before.state     everything: `restore before.state` goes on exactly from here\n"
       "  save printer out.txt\n  save image patched.img   the memory as an image, with the symbols\n",
       &Monitor::cmd_save},
      {"restore", "", "restore FILE", "restore a saved state (as `load state FILE`)",
       "Breakpoints, watchpoints and symbols are kept; the history starts afresh.\n  restore before.state\n",
       &Monitor::cmd_restore},
      {"reset", "", "reset", "clear registers, clock, counters and devices; control to the image's start; memory kept",
       "  reset\n", &Monitor::cmd_reset},
      {"run", "", "run [N | TIME]", "reset, then run from the start (for N orders or TIME of machine time)",
       "The memory is not reloaded: `load` the image again to start over from it.\n"
       "  run              to a stop (halt, breakpoint, watchpoint, fault, Ctrl-C)\n"
       "  run 1000         at most 1000 orders\n  run 3min         at most 3 minutes of machine time\n",
       &Monitor::cmd_run, true},
      {"continue", "c cont go", "continue [N | TIME]", "go on from control (past a breakpoint there)",
       "  continue\n  c 500            at most 500 more orders\n  c 250ms          at most 250 ms more machine time\n",
       &Monitor::cmd_continue, true},
      {"step", "s", "step [N]", "execute N orders (default 1), showing each with A, R, the next control and the clock",
       "Each line: the order executed, then A, R, control and the clock after it.\n"
       "A step stops early at a breakpoint (other than the first order) or a watchpoint.\n  step\n  s 10\n",
       &Monitor::cmd_step, true},
      {"break", "b", "break LOCATION|code ORDER [count N] [do COMMAND; ...]",
       "stop before an order: at a word, a half-word, or at every order with a code",
       "A word (0012, loop) stops at its first order to run; a half (0012R, loop:R) at that order.\n"
       "`count N` stops on the N-th pass and on every pass after it. `do` runs the\n"
       "commands (separated by ;) when it stops; a final `continue` goes on running.\n"
       "Setting a breakpoint again at the same place replaces it.\n"
       "  break loop\n  break 0012R count 5\n  break code MUL\n"
       "  break loop do examine A; history 3; continue\n",
       &Monitor::cmd_break},
      {"watch", "w", "watch [read|write|access] ADDRESS|FROM..TO", "stop after an order reads or writes a word",
       "Default: access (both). The stop comes after the order, and names it.\n"
       "  watch write xpos\n  watch read 0100..0117\n",
       &Monitor::cmd_watch},
      {"list", "info", "list", "list the breakpoints and watchpoints with their numbers and passes", "  list\n",
       &Monitor::cmd_list},
      {"delete", "del", "delete N... | all", "delete breakpoints and watchpoints by number", "  delete 2\n  delete all\n",
       &Monitor::cmd_delete},
      {"examine", "e x", "examine[/o|/f|/i|/s] [-o|-d|-f|-m] WHAT...", "show registers or memory: octal, fraction and orders",
       "WHAT is a register (A, R, control, clock, orders, overflow, tape), an address\n"
       "(0012, xpos+3) or a range FROM..TO, LO-HI (octal numbers) or LO/N (N words).\n"
       "/o octal only, /f fraction, /i integer, /s orders; SIMH's -o, -f, -d (integer), -m (orders) the same.\n"
       "  examine A R control\n  examine xpos+3\n  e/s 0000..0007\n  ex -m 0-7\n  e 0100/4\n",
       &Monitor::cmd_examine, false, true},
      {"deposit", "d", "deposit [-o|-d|-f] WHAT VALUE | LOCATION ORDER [ADDRESS] [ORDER [ADDRESS]]",
       "set a register or memory: a word (octal, fraction, expression) or orders by mnemonic",
       "Words are octal as printed (17777777777777 is -1 as an integer), or a fraction\n"
       "with a point (-0.25), or an expression (-0o17, loop+1). A word takes two orders,\n"
       "a half one; a range (FROM..TO, LO-HI, LO/N) takes one word for all. SIMH's switches:\n"
       "-d the value is a decimal integer, -o its 40 bits in octal, -f a fraction.\n"
       "  dep -d A -15\n"
       "  deposit A 0o17\n  deposit R -0.5\n  deposit control loop:R\n  deposit xpos 0.125\n"
       "  deposit 0012 LOAD 0100 ADD 0101\n  deposit 0012R JMPL loop\n  deposit 0100..0117 0\n",
       &Monitor::cmd_deposit},
      {"history", "hist", "history [N] | history size N | history clear",
       "the last N orders executed (default 20), as trace lines (A, R and clock before each)",
       "The monitor keeps the last 1000 orders unless told otherwise; `history size 0` turns it off.\n"
       "  history\n  history 5\n  history size 100000\n",
       &Monitor::cmd_history},
      {"jumps", "", "jumps [N]", "the last jumps taken (up to 64), newest first: how did I get here",
       "  jumps\n  jumps 8\n", &Monitor::cmd_jumps},
      {"trace", "", "trace FILE [FROM..TO] | trace off", "write one line per order executed in a range of words to a file",
       "The line is the trace format of `maniac run --trace`:\n"
       "  0012 L  ADD    0145 | A 00000000000000 R 00000000000000 | 1234.567\n"
       "location and half, order, address, A and R before it, the clock in microseconds before it.\n"
       "  trace run.trace\n  trace loop.trace loop..loop+7\n  trace off\n",
       &Monitor::cmd_trace},
      {"show", "", "show clock|registers|breakdown|readaround [N]|raster [BIT] [png FILE]|drum|printer|stop|symbols|profile|points|version|devices",
       "show the machine's clock, time breakdown, read-around report, drum, printer, ...",
       "  show clock        machine time and orders executed\n"
       "  show breakdown    time by order class and by program section (symbols sec_NAME)\n"
       "  show readaround   the worst-disturbed spots (needs `set readaround count`)\n"
       "  show drum         which drum word is under the heads now\n"
       "  show printer      what the printer has printed\n  show stop         why the machine last stopped\n"
       "  show raster       the 32 x 32 spots of a Williams tube: read-around records as shades\n"
       "  show raster 39    tube 39's bits (the low bit of every word)\n"
       "  show raster png face.png      the same as a picture, with a legend\n"
       "  show version      this program's version\n  show devices      the memory, drum, tape and printer\n",
       &Monitor::cmd_show},
      {"registers", "regs", "registers", "A, R, control, clock and the overflow flag on one screen", "  registers\n",
       &Monitor::cmd_show},
      {"set", "", "set readaround POLICY [RATE [SEED]] | set overflow-stop on|off | set profile NAME | set echo on|off | set throttle RATE|1953|off",
       "change how the machine runs",
       "  set readaround count       count disturbances (policies: off count warn stop inject)\n"
       "  set readaround inject 1e-6 7   random bit errors, seed 7\n"
       "  set overflow-stop on       stop when a result leaves the word\n  set profile ias\n"
       "  set throttle 50k           at most 50,000 orders a wall-clock second (1953: the profile's own speed)\n",
       &Monitor::cmd_set},
      {"throttle", "", "throttle [on|off]", "run at the machine's historical speed, or at full speed",
       "With throttle on, a run takes as long on the wall clock as on the machine's.\n  throttle on\n",
       &Monitor::cmd_throttle},
      {"assert", "", "assert WHAT OP VALUE", "check the machine; a failed assertion ends a script with exit code 3",
       "WHAT: A, R, control, clock, orders, overflow, overflows, tape, stop, printer or an address.\n"
       "OP: == != < <= > >=, and contains for printer. Clock values take a unit (bare: ns).\n"
       "  assert A == 0o17\n  assert xpos == 0.25\n  assert control == loop:R\n"
       "  assert clock == 1234.5us\n  assert stop == halt\n  assert printer == \"42\\n\"\n",
       &Monitor::cmd_assert},
      {"echo", "", "echo TEXT...", "print a line (for scripts)", "  echo \"--- after the loop ---\"\n",
       &Monitor::cmd_echo},
      {"do", "", "do FILE [ARG...]", "run the commands in a file, %1..%9 replaced by the arguments (SIMH's do)",
       "It stops at the first command that fails, naming the file and line. %0 is the file's name, %% a per cent sign.\n"
       "  do setup.mon prog.img 0100\n",
       &Monitor::cmd_do},
      {"attach", "", "attach [-r] tape|printer|drum FILE", "bind a device to a file for the session (SIMH's attach)",
       "tape: read the file as the input tape (as load tape). printer: what it prints from\n"
       "now on goes to the file, which appears whole at detach or at the session's end.\n"
       "drum: load the file (none yet: a blank drum) and write the drum back to it at\n"
       "detach or at the session's end; -r leaves the file unchanged. show devices lists them.\n"
       "  attach tape problem1.tape\n  attach printer run.out\n  attach drum work.drum\n  attach -r drum seed.drum\n",
       &Monitor::cmd_attach},
      {"detach", "", "detach tape|printer|drum|all", "end an attach: the printer's file appears, the drum is written back",
       "  detach printer\n  detach all\n", &Monitor::cmd_detach},
      {"quit", "q exit", "quit [CODE|stop]", "leave the monitor (exit code CODE, or that of the last stop)",
       "  quit\n  quit stop      exit as `maniac run` would after the last stop\n", &Monitor::cmd_quit},
  };
  return table;
}

std::string_view Monitor::command_named(std::string_view word) {
  const Command* c = find_command(word);
  return c == nullptr ? std::string_view() : c->name;
}

const Monitor::Command* Monitor::find_command(std::string_view name) {
  for (const auto& c : commands()) {
    if (same_word(c.name, name)) return &c;
    std::string_view rest = c.aliases;
    while (!rest.empty()) {
      const auto space = rest.find(' ');
      if (same_word(rest.substr(0, space), name)) return &c;
      if (space == std::string_view::npos) break;
      rest.remove_prefix(space + 1);
    }
  }
  // As SIMH reads them: a unique prefix of a command's name (ex, dep, cont).
  const Command* found = nullptr;
  for (const auto& c : commands())
    if (name.size() >= 2 && name.size() < c.name.size() && same_word(c.name.substr(0, name.size()), name)) {
      if (found != nullptr) return nullptr;
      found = &c;
    }
  return found;
}

std::vector<std::string> Monitor::commands_starting(std::string_view prefix) {
  std::vector<std::string> out;
  for (const auto& c : commands())
    if (prefix.size() < c.name.size() && same_word(c.name.substr(0, prefix.size()), prefix)) out.emplace_back(c.name);
  return out;
}

std::vector<std::string> Monitor::command_names() {
  std::vector<std::string> out;
  for (const auto& c : commands()) out.emplace_back(c.name);
  return out;
}

std::vector<std::string> Monitor::keywords(std::string_view command) {
  const Command* c = find_command(command);
  if (c == nullptr) return {};
  const std::string_view n = c->name;
  if (n == "help") return command_names();
  if (n == "load") return {"image", "tape", "drum", "state"};
  if (n == "save") return {"state", "drum", "printer", "image"};
  if (n == "show") return {"clock", "registers", "breakdown", "readaround", "drum", "printer", "stop", "symbols", "profile", "points", "version", "devices", "raster"};
  if (n == "set") return {"readaround", "overflow-stop", "profile", "echo", "throttle", "off", "count", "warn", "stop", "inject", "on"};
  if (n == "break") return {"code", "count", "do"};
  if (n == "watch") return {"read", "write", "access"};
  if (n == "history") return {"size", "clear"};
  if (n == "trace") return {"off"};
  if (n == "throttle") return {"on", "off"};
  if (n == "delete") return {"all"};
  if (n == "attach") return {"tape", "printer", "drum", "-r"};
  if (n == "detach") return {"tape", "printer", "drum", "all"};
  if (n == "examine" || n == "deposit" || n == "assert")
    return {"A", "R", "control", "clock", "orders", "overflow", "overflows", "tape", "stop", "printer"};
  return {};
}

namespace {

enum class Register { None, A, R, Control, Clock, Orders, Overflow, Overflows, Tape };

Register register_named(std::string_view t) {
  if (same_word(t, "A") || same_word(t, "acc")) return Register::A;
  if (same_word(t, "R") || same_word(t, "mq")) return Register::R;
  if (same_word(t, "control") || same_word(t, "C") || same_word(t, "pc")) return Register::Control;
  if (same_word(t, "clock")) return Register::Clock;
  if (same_word(t, "orders")) return Register::Orders;
  if (same_word(t, "overflow")) return Register::Overflow;
  if (same_word(t, "overflows")) return Register::Overflows;
  if (same_word(t, "tape")) return Register::Tape;
  return Register::None;
}

std::string fraction_text(Word w) { return fmt::format("{:+}", to_fraction(w)); }

bool on_off(Args& a) {
  const std::string t = a.next("on or off");
  if (same_word(t, "on")) return true;
  if (same_word(t, "off")) return false;
  a.fail(fmt::format("expected on or off, got \"{}\"", t));
}

}  // namespace

std::string Monitor::order_text(std::uint32_t order20) const {
  const Order o = split_order(order20);
  std::string text = disassemble_order(o);
  const OrderInfo* info = order_info(o.code);
  if (info && (info->operand == Operand::Memory || info->operand == Operand::JumpTarget) && o.address < kMemoryWords) {
    const std::string name = symbols_.name_of(o.address);
    if (!name.empty()) text += fmt::format(" ({})", name);
  }
  return text;
}

std::string Monitor::symbolic(Word w) const {
  return order_text(order_bits(w, false)) + " | " + order_text(order_bits(w, true));
}

std::string Monitor::examine_word(std::uint32_t address, char format) const {
  const Word w = m_->memory[address];
  std::string label;
  for (const auto& s : symbols_.all())
    if (s.value == address) label += (label.empty() ? "  <" : ", ") + s.name + (s.right ? ":R" : "");
  if (!label.empty()) label += ">";
  switch (format) {
    case 'o': return fmt::format("{:04o}: {}\n", address, octal_word(w));
    case 'f': return fmt::format("{:04o}: {}\n", address, fraction_text(w));
    case 'i': return fmt::format("{:04o}: {}\n", address, w);
    case 's': return fmt::format("{:04o}: {}{}\n", address, symbolic(w), label);
    default: return fmt::format("{:04o}: {}  {:<24}  {}{}\n", address, octal_word(w), fraction_text(w), symbolic(w), label);
  }
}

void Monitor::cmd_help(Args& a) {
  if (a.done()) {
    std::string out = "commands (help COMMAND for more and examples):\n";
    for (const auto& c : commands()) out += fmt::format("  {:<10} {}\n", c.name, c.summary);
    out += "Addresses and words are octal, counts decimal; 0d15 decimal, 0o17 octal, 0.5 a fraction.\n";
    print(out);
    return;
  }
  const std::string name = a.next("a command");
  a.expect_end();
  const Command* c = find_command(name);
  if (c == nullptr) a.fail(fmt::format("unknown command \"{}\" (help alone lists them)", name));
  std::string out = fmt::format("{}\n  {}\n", c->usage, c->summary);
  if (!c->aliases.empty()) out += fmt::format("  also: {}\n", c->aliases);
  out += c->help;
  print(out);
}

void Monitor::cmd_load(Args& a) {
  std::string kind;
  for (const char* k : {"image", "tape", "drum", "state"})
    if (a.remaining() > 1 && a.accept(k)) kind = k;
  const std::string path = a.next("a file to load");
  a.expect_end();
  load_file(path, kind);
}

void Monitor::cmd_save(Args& a) {
  std::string kind = "state";
  for (const char* k : {"state", "drum", "printer", "image"})
    if (a.remaining() > 1 && a.accept(k)) kind = k;
  const std::string path = a.next("a file to write");
  a.expect_end();
  if (kind == "state") {
    save_state(path, *m_);
    print(fmt::format("saved the machine to {}\n", path));
  } else if (kind == "drum") {
    save_drum(path, m_->drum);
    print(fmt::format("saved the drum to {}\n", path));
  } else if (kind == "printer") {
    write_file_atomically(path, m_->printer.output);
    print(fmt::format("saved {} characters of printer output to {}\n", m_->printer.output.size(), path));
  } else {
    Image image;
    for (std::uint32_t w = 0; w < kMemoryWords; ++w)
      if (m_->memory[w] != 0) image.set(w, m_->memory[w]);
    image.start_word = start_slot_ / 2;
    image.start_right = start_slot_ % 2 == 1;
    image.symbols = symbols_.all();
    save_image(path, image);
    print(fmt::format("saved {} words of memory to {}\n", image.present.count(), path));
  }
}

void Monitor::cmd_restore(Args& a) {
  const std::string path = a.next("a saved state file");
  a.expect_end();
  load_file(path, "state");
}

void Monitor::cmd_reset(Args& a) {
  a.expect_end();
  sync_printer();
  m_->reset();
  printer_cleared();
  m_->control = start_slot_;
  history_.clear();
  forget_execution();
  last_stop_ = {};
  print(fmt::format("reset: control {}\n", format_slot(m_->control)));
}

GoLimit Monitor::parse_limit(Args& a) {
  GoLimit limit;
  if (a.done()) return limit;
  const std::string t = a.peek()->text;
  if (const auto time = parse_time(t, false)) {
    a.next("");
    if (*time == 0) a.fail("expected a machine time above zero");
    limit.time = *time;
  } else {
    limit.orders = a.count("a number of orders (decimal) or a machine time with a unit (250us, 90s, 3min)");
    a.accept("orders");
  }
  a.expect_end();
  return limit;
}

void Monitor::cmd_run(Args& a) {
  const GoLimit limit = parse_limit(a);
  sync_printer();
  m_->reset();
  printer_cleared();
  m_->control = start_slot_;
  history_.clear();
  forget_execution();
  go(limit, false, true);
}

void Monitor::cmd_continue(Args& a) { go(parse_limit(a), false); }

void Monitor::cmd_step(Args& a) {
  GoLimit limit{1, 0};
  if (!a.done()) limit.orders = a.count("a number of orders to step (decimal, at least 1)");
  a.expect_end();
  go(limit, true);
}

void Monitor::cmd_break(Args& a) {
  Breakpoint b;
  std::string where;
  if (a.accept("code") || a.accept("op")) {
    const std::string t = a.next("an order code (a mnemonic such as MUL, or an octal code)");
    if (const OrderInfo* info = find_mnemonic(t)) {
      b.where = static_cast<std::uint32_t>(info->op);
    } else if (const auto n = parse_number(t, 8); n && *n < 256) {
      b.where = static_cast<std::uint32_t>(*n);
    } else {
      a.fail(fmt::format("expected an order code (a mnemonic such as MUL, or an octal code below 400), got \"{}\"", t));
    }
    b.kind = Breakpoint::Kind::Code;
    const OrderInfo* info = order_info(b.where);
    where = fmt::format("every {} order", info ? std::string(info->mnemonic) : fmt::format("code {:03o}", b.where));
  } else {
    const Location loc = a.location(symbols_, "a location (0012, loop, 0012R, loop:R) or code ORDER");
    if (loc.right) {
      b.kind = Breakpoint::Kind::Half;
      b.where = loc.slot();
      where = format_slot(b.where);
    } else {
      b.kind = Breakpoint::Kind::Word;
      b.where = loc.word;
      where = fmt::format("{:04o}", loc.word);
    }
  }
  while (!a.done()) {
    if (a.accept("count")) {
      b.count = a.count("a count of passes (decimal, at least 1)");
    } else if (a.accept("do")) {
      b.actions = split_actions(a.rest());
      if (b.actions.empty()) a.fail("expected commands after do");
      for (const auto& act : b.actions) {
        const auto t = tokenize(act);
        const Command* c = t.empty() ? nullptr : find_command(t[0].text.substr(0, t[0].text.find('/')));
        if (c == nullptr) a.fail(fmt::format("unknown command \"{}\" after do", t.empty() ? act : t[0].text));
        if (c->runs_machine && &act != &b.actions.back())
          a.fail(fmt::format("\"{}\" can only be the last command after do (as continue)", t[0].text));
        if (c->runs_machine && c->handler != &Monitor::cmd_continue)
          a.fail(fmt::format("\"{}\" cannot be run by a breakpoint (only a final continue)", t[0].text));
      }
    } else {
      a.fail(fmt::format("unexpected \"{}\" (expected count N or do COMMANDS)", a.peek()->text));
    }
  }
  const int id = points_.add_break(std::move(b));
  changed_memory();
  print(fmt::format("breakpoint {} at {}\n", id, where));
}

void Monitor::cmd_watch(Args& a) {
  Watchpoint w;
  if (a.accept("read")) w.reads = true;
  else if (a.accept("write")) w.writes = true;
  else {
    a.accept("access");
    w.reads = w.writes = true;
  }
  const Range r = a.range(symbols_, "an address or a range FROM..TO");
  a.expect_end();
  w.first = r.first;
  w.last = r.last;
  const int id = points_.add_watch(w);
  changed_memory();
  const std::string what = w.reads && w.writes ? "reads and writes" : w.reads ? "reads" : "writes";
  print(r.first == r.last ? fmt::format("watchpoint {} on {} of {:04o}\n", id, what, r.first)
                          : fmt::format("watchpoint {} on {} of {:04o}..{:04o}\n", id, what, r.first, r.last));
}

void Monitor::cmd_list(Args& a) {
  a.expect_end();
  if (points_.all().empty()) {
    print("no breakpoints or watchpoints\n");
    return;
  }
  std::string out;
  for (const auto& p : points_.all()) out += points_.describe(p) + "\n";
  print(out);
}

void Monitor::cmd_delete(Args& a) {
  if (a.accept("all")) {
    a.expect_end();
    points_.clear();
    changed_memory();
    print("deleted every breakpoint and watchpoint\n");
    return;
  }
  std::vector<int> ids;
  ids.push_back(static_cast<int>(a.count("a breakpoint or watchpoint number (list shows them), or all", 1, 1u << 30)));
  while (!a.done()) ids.push_back(static_cast<int>(a.count("a breakpoint or watchpoint number", 1, 1u << 30)));
  for (int id : ids)
    if (std::none_of(points_.all().begin(), points_.all().end(), [&](const Point& p) { return p.id == id; }))
      a.fail(fmt::format("there is no breakpoint or watchpoint {} (list shows them)", id));
  for (int id : ids) points_.remove(id);
  changed_memory();
  print(fmt::format("deleted {}\n", ids.size() == 1 ? fmt::format("{}", ids[0]) : fmt::format("{} points", ids.size())));
}

void Monitor::cmd_examine(Args& a) {
  const char sw = take_switches(a);
  if (a.done()) a.fail("expected a register (A, R, control, clock, ...) or an address");
  std::string out;
  const char f = sw != 0 ? sw : format_;
  while (!a.done()) {
    const std::string t = a.peek()->text;
    const Register reg = register_named(t);
    if (reg == Register::None) {
      const Range r = a.range(symbols_, "a register (A, R, control, clock, orders, overflow, tape), an address or a range");
      if (r.last - r.first >= kMemoryWords) a.fail("range too long");
      for (std::uint32_t w = r.first; w <= r.last; ++w) out += examine_word(w, f);
      continue;
    }
    a.next("");
    const Machine& m = *m_;
    switch (reg) {
      case Register::A:
      case Register::R: {
        const Word w = reg == Register::A ? m.a : m.r;
        const char* n = reg == Register::A ? "A" : "R";
        switch (f) {
          case 'o': out += fmt::format("{}: {}\n", n, octal_word(w)); break;
          case 'f': out += fmt::format("{}: {}\n", n, fraction_text(w)); break;
          case 'i': out += fmt::format("{}: {}\n", n, w); break;
          case 's': out += fmt::format("{}: {}\n", n, symbolic(w)); break;
          default: out += fmt::format("{}: {}  {:<24}  ({})\n", n, octal_word(w), fraction_text(w), w);
        }
        break;
      }
      case Register::Control: {
        const std::string order = m.control < kSlots ? order_text(order_bits(m.memory[m.control / 2], m.control % 2 == 1))
                                                     : std::string("past the end of memory");
        const std::string name = m.control < kSlots ? symbols_.name_of(m.control / 2) : "";
        out += fmt::format("control: {}  ({}){}\n", format_slot(m.control), order, name.empty() ? "" : "  <" + name + ">");
        break;
      }
      case Register::Clock:
        out += fmt::format("clock: {} ns = {}\n", m.clock, format_time(m.clock));
        break;
      case Register::Orders: out += fmt::format("orders: {}\n", m.orders); break;
      case Register::Overflow:
        out += fmt::format("overflow: {} ({} overflows)\n", m.overflow ? 1 : 0, m.overflows);
        break;
      case Register::Overflows: out += fmt::format("overflows: {}\n", m.overflows); break;
      case Register::Tape:
        out += fmt::format("tape: next word {} of {}\n", m.tape.position, m.tape.words.size());
        break;
      case Register::None: break;
    }
  }
  print(out);
}

namespace {

// One order written as MNEMONIC [ADDRESS] (or ?CODE ADDRESS); consumes its words.
std::uint32_t parse_order(Args& a, const Symbols& symbols) {
  const std::string t = a.next("an order (a mnemonic such as LOAD, and its address)");
  std::uint32_t code;
  const OrderInfo* info = find_mnemonic(t);
  if (info != nullptr) {
    code = static_cast<std::uint32_t>(info->op);
  } else if (t.size() > 1 && t[0] == '?' && parse_number(t.substr(1), 8) && *parse_number(t.substr(1), 8) < 256) {
    code = static_cast<std::uint32_t>(*parse_number(t.substr(1), 8));
  } else {
    a.fail(fmt::format("expected an order mnemonic (LOAD, ADD, JMPL, ...; help deposit), got \"{}\"", t));
  }
  std::uint32_t address = 0;
  const Token* next = a.peek();
  const bool has_address = next && next->text != "|" && !find_mnemonic(next->text) && !(next->text[0] == '?' && !next->quoted);
  if (info != nullptr && info->operand == Operand::Character && has_address && next->quoted) {
    const std::string c = a.next("");
    const auto code_of = c.size() == 1 ? charset::code_of(c[0]) : std::nullopt;
    if (!code_of) a.fail(fmt::format("expected a printer character (0-9, A-Z, space, newline, - + . ,), got \"{}\"", c));
    address = *code_of;
  } else if (has_address) {
    const std::string at = a.next("");
    std::string why;
    const auto v = evaluate(at, symbols, why);
    if (!v) a.fail(fmt::format("expected the order's address, got {}", why));
    if (*v < 0 || *v > static_cast<std::int64_t>(kAddressMask))
      a.fail(fmt::format("expected an address of 0-7777 (octal) for {}, got {}", t, at));
    address = static_cast<std::uint32_t>(*v);
  } else if (info == nullptr || info->operand != Operand::None) {
    a.fail(fmt::format("expected an address after {}", t));
  }
  return join_order({static_cast<std::uint8_t>(code), static_cast<std::uint16_t>(address)});
}

bool is_order_word(const Token* t) {
  return t != nullptr && !t->quoted && (find_mnemonic(t->text) != nullptr || (t->text.size() > 1 && t->text[0] == '?'));
}

}  // namespace

// SIMH's switches before the arguments (-o octal, -d decimal, -f fraction,
// -m symbolic: orders): the format they ask for, or 0 for none.
char Monitor::take_switches(Args& a) {
  char format = 0;
  while (const Token* t = a.peek()) {
    if (t->quoted || t->text.size() != 2 || t->text[0] != '-' || !std::isalpha(static_cast<unsigned char>(t->text[1]))) break;
    switch (std::tolower(static_cast<unsigned char>(t->text[1]))) {
      case 'o': format = 'o'; break;
      case 'd': format = 'i'; break;
      case 'f': format = 'f'; break;
      case 'm': format = 's'; break;
      default: a.fail(fmt::format("unknown switch {} (expected -o octal, -d decimal, -f fraction or -m orders)", t->text));
    }
    a.next("");
  }
  return format;
}

// A word to deposit, read as the switch asks: -d a signed decimal integer,
// -o the 40 bits in octal, -f a fraction; otherwise any of the word forms.
Word Monitor::deposit_word(Args& a, char format, std::string_view what) {
  if (format != 'i' && format != 'o' && format != 'f') return a.word(symbols_, what);
  const std::string t = a.next(what);
  if (format == 'f') {
    Word w;
    const auto f = parse_fraction(t.find('.') == std::string::npos ? t + ".0" : t);
    if (!f || !from_fraction(*f, w)) a.fail(fmt::format("expected a fraction -1 <= x < 1 (-f), got \"{}\"", t));
    return w;
  }
  const bool negative = format == 'i' && t.starts_with('-');
  const auto n = parse_number(std::string_view(t).substr(negative ? 1 : 0), format == 'i' ? 10 : 8);
  if (format == 'o') {
    if (!n || *n > kWordMask) a.fail(fmt::format("expected the word's 40 bits in octal (-o), got \"{}\"", t));
    return from_bits(*n);
  }
  if (!n || *n > static_cast<std::uint64_t>(kWordMax) + (negative ? 1 : 0))
    a.fail(fmt::format("expected a decimal integer from {} to {} (-d), got \"{}\"", kWordMin, kWordMax, t));
  return negative ? -static_cast<Word>(*n) : static_cast<Word>(*n);
}

void Monitor::cmd_deposit(Args& a) {
  const char format = take_switches(a);
  const std::string what = a.next("a register or an address to deposit into");
  const Register reg = register_named(what);
  Machine& m = *m_;
  if (reg != Register::None) {
    switch (reg) {
      case Register::A:
      case Register::R: {
        const Word w = deposit_word(a, format, "a word (octal such as 0o17, a fraction such as -0.5, or an expression)");
        a.expect_end();
        (reg == Register::A ? m.a : m.r) = w;
        print(fmt::format("{}: {}\n", reg == Register::A ? "A" : "R", octal_word(w)));
        return;
      }
      case Register::Control: {
        const Location loc = a.location(symbols_, "a location (0012, loop, 0012R, loop:R)");
        a.expect_end();
        m.control = loc.slot();
        forget_execution();
        print(fmt::format("control: {}\n", format_slot(m.control)));
        return;
      }
      case Register::Overflow: {
        m.overflow = a.count("0 or 1", 0, 1) == 1;
        a.expect_end();
        print(fmt::format("overflow: {}\n", m.overflow ? 1 : 0));
        return;
      }
      case Register::Tape: {
        const std::uint64_t p = a.count("a tape position (decimal)", 0, m.tape.words.size());
        a.expect_end();
        m.tape.position = p;
        print(fmt::format("tape: next word {} of {}\n", p, m.tape.words.size()));
        return;
      }
      default:
        a.fail(fmt::format("{} cannot be deposited (the clock and the counters are the machine's; reset clears them)", what));
    }
  }
  std::string why;
  if (what.find("..") != std::string::npos || what.find('/') != std::string::npos ||
      (what.find('-') != std::string::npos && std::isdigit(static_cast<unsigned char>(what[0])) &&
       what.find_first_not_of("01234567-") == std::string::npos)) {
    // A range: one word into each.
    Args whole(what, a.command(), "");
    const Range r = whole.range(symbols_, "a range FROM..TO, LO-HI or LO/N");
    const Word w = deposit_word(a, format, "a word for every address of the range");
    a.expect_end();
    for (std::uint32_t x = r.first; x <= r.last; ++x) {
      m.write(x, w);
      changed_word(x);
    }
    print(fmt::format("{:04o}..{:04o}: {}\n", r.first, r.last, octal_word(w)));
    return;
  }
  const Location loc = parse_location(what, symbols_, why);
  if (!why.empty()) a.fail(fmt::format("expected a register (A, R, control, overflow, tape) or an address, got {}", why));
  if (is_order_word(a.peek())) {
    const std::uint32_t first = parse_order(a, symbols_);
    Word w = m.memory[loc.word];
    if (loc.right) {
      a.expect_end();
      const std::uint64_t shift = *loc.right ? 0 : kOrderBits;
      w = from_bits((bits(w) & ~(std::uint64_t{kOrderMask} << shift)) | (std::uint64_t{first} << shift));
    } else {
      a.accept("|");
      if (!is_order_word(a.peek()))
        a.fail(fmt::format("expected a second order for the right half of {:04o} (or name one half: {:04o}L)", loc.word,
                           loc.word));
      const std::uint32_t second = parse_order(a, symbols_);
      a.expect_end();
      w = from_bits((std::uint64_t{first} << kOrderBits) | second);
    }
    m.write(loc.word, w);
    changed_word(loc.word);
    print(examine_word(loc.word, 's'));
    return;
  }
  if (loc.right && !loc.half_of_label)
    a.fail(fmt::format("a half-word takes an order (MNEMONIC ADDRESS), not a word; to set the word write {:04o}", loc.word));
  const Word w = deposit_word(a, format, "a word (octal, a fraction such as 0.25, an expression) or orders by mnemonic");
  a.expect_end();
  m.write(loc.word, w);
  changed_word(loc.word);
  print(examine_word(loc.word, 0));
}

void Monitor::cmd_history(Args& a) {
  std::size_t n = 20;
  if (a.accept("size")) {
    const std::uint64_t size = a.count("a history size (decimal, 0 turns it off)", 0, 100'000'000);
    a.expect_end();
    history_.resize(size);
    print(size ? fmt::format("history: the last {} orders are kept\n", size) : "history: off\n");
    return;
  }
  if (a.accept("clear")) {
    a.expect_end();
    history_.clear();
    print("history cleared\n");
    return;
  }
  if (!a.done()) n = a.count("a number of orders (decimal)");
  a.expect_end();
  if (history_.capacity() == 0) {
    print("the history is off (history size N turns it on)\n");
    return;
  }
  const auto entries = history_.last(n);
  if (entries.empty()) {
    print("no orders in the history\n");
    return;
  }
  std::string out;
  for (const auto& e : entries) out += History::format(e);
  print(out);
}

void Monitor::cmd_jumps(Args& a) {
  std::size_t n = m_->jump_sources.size();
  if (!a.done()) n = a.count("a number of jumps (decimal, up to 64)", 1, m_->jump_sources.size());
  a.expect_end();
  const Machine& m = *m_;
  const std::size_t have = std::min<std::size_t>({n, m.jump_count, m.jump_sources.size()});
  if (have == 0) {
    print("no jumps taken since the last reset\n");
    return;
  }
  std::string out = fmt::format("last {} of {} jumps taken, newest first:\n", have, m.jump_count);
  for (std::size_t i = 0; i < have; ++i) {
    const std::uint32_t slot = m.jump_sources[(m.jump_count - 1 - i) % m.jump_sources.size()];
    std::string order = "(past memory)", target;
    if (slot < kSlots) {
      const Order o = order_at(m.memory[slot / 2], slot % 2 == 1);
      order = order_text(join_order(o));
      const OrderInfo* info = order_info(o.code);
      if (info && info->operand == Operand::JumpTarget)
        target = fmt::format("  -> {}", format_slot(2 * o.address + (info->op == Op::JumpRight || info->op == Op::JumpPlusRight)));
    }
    out += fmt::format("{:>4}  {}  {}{}\n", -static_cast<long>(i) - 1, format_slot(slot), order, target);
  }
  print(out);
}

void Monitor::cmd_trace(Args& a) {
  const std::string path = a.next("a file to trace to, or off");
  if (same_word(path, "off")) {
    a.expect_end();
    if (!trace_.is_open()) {
      print("no trace is being written\n");
      return;
    }
    trace_.commit();
    print(fmt::format("trace {} closed\n", trace_path_));
    return;
  }
  Range r{0, kMemoryWords - 1};
  if (!a.done()) r = a.range(symbols_, "a range of words to trace FROM..TO");
  a.expect_end();
  trace_.commit();
  trace_ = AtomicStream(path);  // throws, naming the path and the reason
  trace_path_ = path;
  trace_range_ = r;
  print(fmt::format("tracing orders at {:04o}..{:04o} to {}\n", r.first, r.last, path));
}

void Monitor::cmd_show(Args& a) {
  const Machine& m = *m_;
  std::string what = "registers";
  if (!same_word(a.command(), "registers") && !same_word(a.command(), "regs"))
    what = a.next("what to show: clock, registers, breakdown, readaround, drum, printer, stop, symbols, profile or points");
  if (same_word(what, "registers") || same_word(what, "regs")) {
    a.expect_end();
    const std::string order = m.control < kSlots ? order_text(order_bits(m.memory[m.control / 2], m.control % 2 == 1)) : "-";
    print(fmt::format("A {}  R {}  control {} ({})  clock {:.3f} us  orders {}  overflow {}\n", octal_word(m.a),
                      octal_word(m.r), format_slot(m.control), order, static_cast<double>(m.clock) / 1000.0, m.orders,
                      m.overflow ? 1 : 0));
  } else if (same_word(what, "clock")) {
    a.expect_end();
    print(fmt::format("clock: {} ns = {}; {} orders executed\n", m.clock, format_time(m.clock), m.orders));
  } else if (same_word(what, "raster")) {
    std::optional<unsigned> bit;
    if (!a.done() && !same_word(a.peek()->text, "png"))
      bit = static_cast<unsigned>(a.count("a tube: a machine bit 0-39 (0 the sign)", 0, 39));
    if (a.accept("png")) {
      const std::string path = a.next("a PNG file to write");
      a.expect_end();
      const std::optional<RasterFace> face = raster_face(m, bit);
      if (!face) a.fail("read-around accounting is off (set readaround count), or give a tube: show raster BIT png FILE");
      check_writable(path);
      write_file_atomically(path, raster_png(*face));
      print(fmt::format("drew the raster ({} x {} spots) in {}\n", ReadAround::kSide, ReadAround::kSide, path));
      return;
    }
    a.expect_end();
    print(draw_raster(m, bit));
  } else if (same_word(what, "version")) {
    a.expect_end();
    print(fmt::format("maniac {}: an emulator of the IAS-family machine MANIAC I, profile {}\n", version_, m.profile().name));
  } else if (same_word(what, "devices")) {
    a.expect_end();
    const Profile& p = m.profile();
    std::string out = fmt::format("memory   Williams tubes, {} words of 40 bits{}\n", kMemoryWords,
                                  image_path_.empty() ? "" : ", loaded from " + image_path_);
    const auto file = [&](std::string_view device, std::string_view how) {
      const std::string f = attached_to(device);
      return f.empty() ? std::string() : fmt::format("; attached to {}{}", f, how);
    };
    out += fmt::format("drum     {} words, {} a track, one revolution {}{}\n", p.drum_words, p.drum_words_per_track,
                       format_time(p.drum_revolution),
                       file("drum", drum_read_only_ ? " (read only)" : " (written back at detach)"));
    out += fmt::format("tape     {} words, next {}{}{}\n", m.tape.words.size(), m.tape.position,
                       m.tape.at_end() ? " (at the end)" : "", file("tape", ""));
    out += fmt::format("printer  {} characters printed{}\n", m.printer.output.size(), file("printer", " (the file whole at detach)"));
    print(out);
  } else if (same_word(what, "breakdown")) {
    a.expect_end();
    print(describe_breakdown(m, sections_));
  } else if (same_word(what, "readaround")) {
    std::size_t n = 8;
    if (!a.done()) n = a.count("a number of spots (decimal)");
    a.expect_end();
    if (m.read_around.policy() == ReadAroundPolicy::Off) print("read-around accounting is off (set readaround count)\n");
    else print(m.read_around.report(n));
  } else if (same_word(what, "drum")) {
    a.expect_end();
    const Profile& p = m.profile();
    if (p.drum_word <= 0 || p.drum_words_per_track == 0) {
      print("this profile has no drum\n");
      return;
    }
    const auto angle = static_cast<std::uint64_t>(m.clock / p.drum_word) % p.drum_words_per_track;
    const auto used = std::count_if(m.drum.words.begin(), m.drum.words.end(), [](Word w) { return w != 0; });
    print(fmt::format("drum: word {} of the {} in each track is under the heads ({:.1f} degrees)\n"
                      "  one word passes in {:.3f} us, a revolution in {:.3f} us; {} of {} drum words are nonzero\n",
                      angle, p.drum_words_per_track, 360.0 * static_cast<double>(angle) / p.drum_words_per_track,
                      p.drum_word / 1000.0, p.drum_revolution / 1000.0, used, m.drum.words.size()));
  } else if (same_word(what, "printer")) {
    a.expect_end();
    if (m.printer.output.empty()) print("(the printer has printed nothing)\n");
    else print(m.printer.output.back() == '\n' ? m.printer.output : m.printer.output + "\n");
  } else if (same_word(what, "stop")) {
    a.expect_end();
    print(last_stop_.reason == StopReason::None ? "the machine has not stopped since it was loaded or reset\n"
                                                : describe_stop(m, last_stop_));
  } else if (same_word(what, "symbols")) {
    a.expect_end();
    if (symbols_.empty()) {
      print("no symbols (an image brings them with sym lines)\n");
      return;
    }
    std::string out;
    for (const auto& s : symbols_.all()) out += fmt::format("  {:<20} {:04o}{}\n", s.name, s.value, s.right ? " R" : "");
    print(out);
  } else if (same_word(what, "profile")) {
    a.expect_end();
    print(describe_profile(m.profile()));
  } else if (same_word(what, "points")) {
    cmd_list(a);
  } else {
    a.fail(fmt::format("cannot show \"{}\"", what));
  }
}

void Monitor::cmd_set(Args& a) {
  const std::string what = a.next("what to set: readaround, overflow-stop, profile or echo");
  if (same_word(what, "readaround")) {
    const std::string name = a.next("a read-around policy: off, count, warn, stop or inject");
    const auto policy = parse_read_around_policy(name);
    if (!policy) a.fail(fmt::format("expected a read-around policy (off, count, warn, stop or inject), got \"{}\"", name));
    double rate = 0;
    std::uint64_t seed = 1;
    if (!a.done()) {
      const std::string t = a.next("");
      char* end = nullptr;
      rate = std::strtod(t.c_str(), &end);
      if (end != t.c_str() + t.size() || !(rate >= 0 && rate <= 1)) a.fail(fmt::format("expected a fault rate from 0 to 1, got \"{}\"", t));
      if (*policy != ReadAroundPolicy::Inject && rate > 0) a.fail("a fault rate needs the inject policy");
    }
    if (!a.done()) seed = a.count("a seed (decimal)", 0);
    a.expect_end();
    m_->read_around = ReadAround(m_->profile(), *policy, rate, seed);
    print(fmt::format("read-around: {}\n", read_around_policy_name(*policy)));
  } else if (same_word(what, "overflow-stop")) {
    m_->stop_on_overflow = on_off(a);
    a.expect_end();
    print(fmt::format("overflow-stop: {}\n", m_->stop_on_overflow ? "on" : "off"));
  } else if (same_word(what, "profile")) {
    const std::string name = a.next("a profile name (maniac, ias) or path");
    a.expect_end();
    m_->set_profile(find_profile(name));
    print(fmt::format("profile: {}\n", m_->profile().name));
  } else if (same_word(what, "echo")) {
    echo_ = on_off(a);
    a.expect_end();
  } else if (same_word(what, "throttle")) {
    // SIMH's form: a rate in orders a second (1000, 50k, 2M), 1953 for the profile's own speed, or off.
    const std::string t = a.next("a rate in orders a second (such as 5000, 50k, 2M), 1953 or off");
    a.expect_end();
    throttle_rate_ = 0;
    throttle_ = false;
    if (same_word(t, "1953")) {
      throttle_ = true;
    } else if (!same_word(t, "off")) {
      std::string digits = t;
      std::uint64_t scale = 1;
      if (!digits.empty() && (digits.back() == 'k' || digits.back() == 'K')) scale = 1000;
      if (!digits.empty() && (digits.back() == 'm' || digits.back() == 'M')) scale = 1'000'000;
      if (scale != 1) digits.pop_back();
      const auto n = parse_number(digits, 10);
      if (!n || *n == 0 || *n > (std::uint64_t{1} << 40) / scale)
        a.fail(fmt::format("expected a rate in orders a second (such as 5000, 50k, 2M), 1953 or off, got \"{}\"", t));
      throttle_rate_ = *n * scale;
    }
    print(throttle_ ? "throttle 1953: runs take the machine's own time\n"
          : throttle_rate_ ? fmt::format("throttle: at most {} orders a second\n", throttle_rate_)
                           : std::string("throttle off: runs go at full speed\n"));
  } else {
    a.fail(fmt::format("cannot set \"{}\"", what));
  }
}

void Monitor::cmd_throttle(Args& a) {
  if (!a.done()) {
    throttle_ = on_off(a);
    throttle_rate_ = 0;
  }
  a.expect_end();
  print(throttle_ ? "throttle on: runs take the machine's own time\n"
        : throttle_rate_ ? fmt::format("throttle: at most {} orders a second\n", throttle_rate_)
                         : std::string("throttle off: runs go at full speed\n"));
}

// SIMH's `do FILE [ARG...]`: the file's commands, with %1..%9 replaced by
// the arguments (%0 the file's name, %% a per cent sign); it stops at the
// first command that fails, naming the file and line, as a script does.
void Monitor::cmd_do(Args& a) {
  const std::string path = a.next("a command file");
  std::vector<std::string> args{path};
  while (!a.done()) args.push_back(a.next(""));
  if (args.size() > 10) a.fail("at most 9 arguments (%1..%9)");
  if (do_depth_ >= 8) a.fail("do files nested more than 8 deep");
  const std::string text = read_file(path, kMonitorScript);
  std::istringstream in(text);
  std::string line, failed;
  int number = 0;
  ++do_depth_;
  const std::string where = where_;
  Outcome last = Outcome::Ok;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::string expanded;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '%' && i + 1 < line.size() && line[i + 1] == '%') {
        expanded += '%';
        ++i;
      } else if (line[i] == '%' && i + 1 < line.size() && line[i + 1] >= '0' && line[i + 1] <= '9') {
        const std::size_t n = static_cast<std::size_t>(line[i + 1] - '0');
        if (n < args.size()) expanded += args[n];
        ++i;
      } else {
        expanded += line[i];
      }
    }
    where_ = fmt::format("{}{}:{}: ", where, path, number);
    last = execute(expanded);
    if (last != Outcome::Ok) break;
  }
  where_ = where;
  --do_depth_;
  if (last == Outcome::Quit) quit_requested_ = true;
  else if (last == Outcome::AssertFailed) throw AssertionFailed(fmt::format("do {}: stopped at line {} (an assertion failed)", path, number));
  else if (last != Outcome::Ok) throw CommandError(fmt::format("do {}: stopped at line {}", path, number));
}

namespace {

template <typename T>
bool compare(const T& x, std::string_view op, const T& y) {
  if (op == "==") return x == y;
  if (op == "!=") return x != y;
  if (op == "<") return x < y;
  if (op == "<=") return x <= y;
  if (op == ">") return x > y;
  return x >= y;
}

std::string normal_stop_name(std::string_view s) {
  std::string out;
  for (char c : s) out += (c == '-' || c == '_') ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n') out += "\\n";
    else if (c == '"' || c == '\\') (out += '\\') += c;
    else out += c;
  }
  return out + "\"";
}

}  // namespace

void Monitor::cmd_assert(Args& a) {
  const std::string lhs = a.next("what to check (A, R, control, clock, orders, overflow, tape, stop, printer or an address)");
  const std::string op = a.next("a comparison (==, !=, <, <=, >, >= or contains)");
  static const std::vector<std::string> ops = {"==", "!=", "<", "<=", ">", ">=", "contains"};
  if (std::find(ops.begin(), ops.end(), op) == ops.end())
    a.fail(fmt::format("expected a comparison (==, !=, <, <=, >, >= or contains), got \"{}\"", op));
  const Machine& m = *m_;
  const auto failed = [&](const std::string& actual, const std::string& expected) {
    throw AssertionFailed(fmt::format("assertion failed: {} is {}, expected {} {}", lhs, actual, op, expected));
  };
  const auto numeric_only = [&] {
    if (op == "contains") a.fail(fmt::format("contains applies to printer, not {}", lhs));
  };
  if (same_word(lhs, "printer")) {
    const std::string want = a.next("a quoted string");
    a.expect_end();
    if (op != "==" && op != "!=" && op != "contains") a.fail("printer takes ==, != or contains");
    const std::string& have = m.printer.output;
    const bool ok = op == "contains" ? have.find(want) != std::string::npos : (op == "==") == (have == want);
    if (!ok) failed(quoted(have), quoted(want));
    return;
  }
  numeric_only();
  if (same_word(lhs, "stop")) {
    const std::string want = a.next("a stop name (halt, breakpoint, watchpoint, order-limit, ...)");
    a.expect_end();
    if (op != "==" && op != "!=") a.fail("stop takes == or !=");
    std::string have = normal_stop_name(stop_name(last_stop_.reason));
    if (last_stop_.reason == StopReason::None) have = "none";
    const std::string w = normal_stop_name(want);
    bool known = w == "none";
    for (int r = 0; r <= static_cast<int>(StopReason::Interrupted); ++r)
      if (normal_stop_name(stop_name(static_cast<StopReason>(r))) == w) known = true;
    if (!known) a.fail(fmt::format("expected a stop name (halt, breakpoint, watchpoint, order-limit, time-limit, ...), got \"{}\"", want));
    if (!compare(have, op, w)) failed(have, w);
    return;
  }
  const Register reg = register_named(lhs);
  switch (reg) {
    case Register::A:
    case Register::R: {
      const Word want = a.word(symbols_, "a word (octal such as 0o17, a fraction such as 0.5, or an expression)");
      a.expect_end();
      const Word have = reg == Register::A ? m.a : m.r;
      if (!compare(have, op, want)) failed(octal_word(have), octal_word(want));
      return;
    }
    case Register::Control: {
      const Location want = a.location(symbols_, "a location (0012, loop:R)");
      a.expect_end();
      if (!compare(m.control, op, want.slot())) failed(format_slot(m.control), format_slot(want.slot()));
      return;
    }
    case Register::Clock: {
      const Nanoseconds want = a.time("a machine time (nanoseconds, or with a unit: 12.5us, 3ms)", true);
      a.expect_end();
      if (!compare(m.clock, op, want)) failed(fmt::format("{} ns", m.clock), fmt::format("{} ns", want));
      return;
    }
    case Register::Orders:
    case Register::Overflow:
    case Register::Overflows:
    case Register::Tape: {
      const std::uint64_t want = a.count("a decimal number", 0);
      a.expect_end();
      const std::uint64_t have = reg == Register::Orders      ? m.orders
                                 : reg == Register::Overflow  ? (m.overflow ? 1 : 0)
                                 : reg == Register::Overflows ? m.overflows
                                                              : m.tape.position;
      if (!compare(have, op, want)) failed(fmt::format("{}", have), fmt::format("{}", want));
      return;
    }
    case Register::None: break;
  }
  std::string why;
  const Location loc = parse_location(lhs, symbols_, why);
  if (!why.empty()) a.fail(fmt::format("expected a register, stop, printer or an address to check, got {}", why));
  if (loc.right && (!loc.half_of_label || is_order_word(a.peek()))) {
    const Token* t = a.peek();
    if (!is_order_word(t)) a.fail("a half-word is compared with an order (MNEMONIC ADDRESS)");
    const std::uint32_t want = parse_order(a, symbols_);
    a.expect_end();
    const std::uint32_t have = order_bits(m.memory[loc.word], *loc.right);
    if (!compare(have, op, want)) failed(order_text(have), order_text(want));
    return;
  }
  const Word want = a.word(symbols_, "a word (octal, a fraction such as 0.5, or an expression)");
  a.expect_end();
  const Word have = m.memory[loc.word];
  if (!compare(have, op, want)) failed(octal_word(have), octal_word(want));
}

void Monitor::cmd_echo(Args& a) {
  std::string out;
  while (!a.done()) {
    if (!out.empty()) out += ' ';
    out += a.next("");
  }
  print(out + "\n");
}

void Monitor::cmd_quit(Args& a) {
  int code = 0;
  if (a.accept("stop")) {
    code = maniac::exit_code(last_stop_.reason);
  } else if (!a.done()) {
    code = static_cast<int>(a.count("an exit code (0-255) or stop", 0, 255));
  }
  a.expect_end();
  quit_code_ = code;
  quit_requested_ = true;
}

}  // namespace maniac::monitor
