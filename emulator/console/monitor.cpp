#include "emulator/console/monitor.hpp"

#include <fmt/format.h>

#include <chrono>
#include <istream>
#include <limits>
#include <ostream>
#include <thread>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/input_limits.hpp"
#include "emulator/devices.hpp"
#include "emulator/drum.hpp"
#include "emulator/image.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/run_report.hpp"
#include "emulator/state.hpp"
#include "emulator/files/text_lines.hpp"
#include "emulator/trace.hpp"

namespace maniac::monitor {

std::atomic<Machine*> g_running{nullptr};
volatile std::sig_atomic_t g_prompt_interrupt = 0;

extern "C" void monitor_on_interrupt(int) {
  if (Machine* m = g_running.load()) m->interrupt = true;
  else g_prompt_interrupt = 1;
}

int exit_code(Outcome o) {
  switch (o) {
    case Outcome::Ok:
    case Outcome::Quit: return 0;
    case Outcome::Failed: return kExitFailed;
    case Outcome::Usage: return kExitUsage;
    case Outcome::AssertFailed: return kExitAssert;
    case Outcome::Interrupted: return kExitInterrupted;
  }
  return kExitFailed;
}

namespace {

// Installs the Ctrl-C handler for the length of a run (the console keeps its
// own installed throughout) and names the machine it should stop.
class InterruptScope {
 public:
  InterruptScope(Machine* m, bool handler_installed) : own_(!handler_installed) {
    if (own_) {
      struct sigaction sa {};
      sa.sa_handler = monitor_on_interrupt;
      sigemptyset(&sa.sa_mask);
      sigaction(SIGINT, &sa, &previous_);
    }
    g_running.store(m);
  }
  ~InterruptScope() {
    g_running.store(nullptr);
    if (own_) sigaction(SIGINT, &previous_, nullptr);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  bool own_;
  struct sigaction previous_ {};
};

constexpr Nanoseconds kThrottleSlice = 10'000'000;  // 10 ms of machine time between looks at the wall clock

}  // namespace

Monitor::Monitor(std::ostream& out, std::ostream& err, const std::string& profile)
    : out_(out), err_(err), m_(std::make_unique<Machine>(find_profile(profile))) {
  attach();
}

Monitor::~Monitor() { end_session(0); }

int Monitor::end_session(int code) {
  const auto finish = [&](auto&& step) {
    try {
      step();
    } catch (const std::exception& e) {
      err_ << "error: " << e.what() << "\n";
      if (code == 0) code = kExitFailed;
    }
  };
  finish([&] { trace_.commit(); });  // the session ended: the trace is whole
  // The attached printer's file appears whole, the attached drum is written back.
  for (const char* device : {"printer", "drum"})
    if (!attached_to(device).empty()) finish([&] { print(detach(device)); });
  out_.flush();
  return code;
}

void Monitor::attach() {
  Instruments& in = m_->instruments;
  in.record_jumps = true;
  in.history = &history_;
  in.before_order = [this](std::uint32_t slot) {
    previous_slot_ = slot;
    if (trace_.is_open() && slot / 2 >= trace_range_.first && slot / 2 <= trace_range_.last)
      trace_.write(trace_line(*m_, slot));
  };
  points_.apply(*m_);
}

void Monitor::changed_word(std::uint32_t word) { points_.refresh_word(*m_, word); }
void Monitor::changed_memory() { points_.apply(*m_); }
void Monitor::forget_execution() { previous_slot_.reset(); }

void Monitor::print(std::string_view text) { out_ << text; }

void Monitor::complain(std::string_view message) {
  last_error_ = std::string(message);
  err_ << where_ << (message.starts_with("assertion failed") ? "" : "error: ") << message << "\n";
  err_.flush();
}

void Monitor::load_file(const std::string& path, std::string kind) {
  // The largest format it may be; each parser then holds it to its own.
  std::string contents = read_file(path, kStateFile);
  if (kind.empty()) {
    const std::string head = contents.substr(0, contents.find_first_of(" \t\r\n"));
    if (head == "maniac-image") kind = "image";
    else if (head == "maniac-tape") kind = "tape";
    else if (head == "maniac-drum") kind = "drum";
    else if (head == "maniac-state") kind = "state";
    else throw InputError({path, 1, 1}, "not a file the monitor can load",
                          "maniac-image, maniac-tape, maniac-drum or maniac-state on the first line");
  }
  if (kind == "image") {
    const Image image = parse_image(path, std::move(contents));
    sync_printer();
    m_->load(image);
    printer_cleared();
    symbols_ = Symbols(image.symbols);
    sections_ = sections_of(image.symbols);
    start_slot_ = m_->control;
    image_path_ = path;
    history_.clear();
    forget_execution();
    changed_memory();
    last_stop_ = {};
    print(fmt::format("loaded image {}: {} words, {} symbols, start {}\n", path, image.present.count(),
                      image.symbols.size(), format_slot(start_slot_)));
  } else if (kind == "tape") {
    m_->tape = parse_tape(path, std::move(contents));
    tape_file_.clear();  // another tape is in: attach tape names its file again
    print(fmt::format("loaded tape {}: {} words\n", path, m_->tape.words.size()));
  } else if (kind == "drum") {
    m_->drum = parse_drum(path, std::move(contents), m_->profile().drum_words);
    print(fmt::format("loaded drum {}\n", path));
  } else if (kind == "state") {
    auto fresh = std::make_unique<Machine>(parse_state(path, std::move(contents)));
    sync_printer();
    m_ = std::move(fresh);
    printer_cleared();  // what the state had printed is not printed again
    history_.clear();
    forget_execution();
    attach();
    last_stop_ = {};
    print(fmt::format("restored state {}: control {}, clock {}\n", path, format_slot(m_->control),
                      format_time(m_->clock)));
  } else {
    throw CommandError(fmt::format("load: unknown kind \"{}\" (expected image, tape, drum or state)", kind));
  }
}

Stop Monitor::go(const GoLimit& limit, bool show_each, bool check_first) {
  // The limits count what this run has executed, not the machine's totals: a
  // breakpoint's `reset; continue` sets those back to 0 and would otherwise
  // never reach its limit.
  std::uint64_t orders_left = limit.orders ? limit.orders : std::numeric_limits<std::uint64_t>::max();
  Nanoseconds time_left = limit.time ? limit.time : std::numeric_limits<Nanoseconds>::max();
  const bool order_limited = limit.orders != 0 || order_budget_;
  if (order_budget_) orders_left = std::min(orders_left, *order_budget_);
  const auto wall_start = std::chrono::steady_clock::now();
  Nanoseconds clock_spent = 0;
  std::uint64_t orders_spent = 0;
  m_->interrupt = false;
  InterruptScope scope(m_.get(), interactive_);
  bool past_break = !check_first;  // the order at control runs even where a breakpoint is set
  for (;;) {
    Machine& m = *m_;
    const std::uint64_t orders_before = m.orders;
    const Nanoseconds clock_before = m.clock;
    // What this pass ran, taken off the limits and the session's budget.
    const auto spend = [&] {
      const std::uint64_t ran = m.orders - orders_before;
      orders_left -= ran;
      orders_spent += ran;
      time_left -= m.clock - clock_before;
      clock_spent += m.clock - clock_before;
      if (order_budget_) *order_budget_ -= ran;
    };
    Stop s;
    if (orders_left == 0) {
      s = {StopReason::OrderLimit, m.control, {}};
    } else if (time_left <= 0) {
      s = {StopReason::TimeLimit, m.control, {}};
    } else if (!past_break && m.instruments.breakpoints.test(m.control)) {
      s = {StopReason::Breakpoint, m.control, {}};  // the machine's run goes past one at control
    } else if (show_each) {
      const std::uint32_t at = m.control;
      const std::uint32_t order = at < kSlots ? join_order(m.order_to_run(at)) : 0;  // the order buffer's, after a self-store
      s = m.step(1);
      spend();
      if (m.orders != orders_before)
        print(fmt::format("{}  {:<11}  A {} R {}  next {}  clock {:.3f} us\n", format_slot(at),
                          at < kSlots ? disassemble_order(split_order(order)) : "(past memory)", octal_word(m.a),
                          octal_word(m.r), format_slot(m.control), static_cast<double>(m.clock) / 1000.0));
      if (s.reason == StopReason::OrderLimit && orders_left > 0) {
        past_break = false;
        continue;
      }
    } else {
      RunLimits rl;
      rl.max_orders = order_limited ? orders_left : 0;
      rl.max_time = limit.time ? time_left : 0;
      if (throttle_) rl.max_time = rl.max_time ? std::min(rl.max_time, kThrottleSlice) : kThrottleSlice;
      // At a rate: slices of a hundredth of a second's orders.
      const std::uint64_t slice = throttle_rate_ > 0 ? std::max<std::uint64_t>(1, throttle_rate_ / 100) : 0;
      if (slice != 0) rl.max_orders = rl.max_orders ? std::min(rl.max_orders, slice) : slice;
      s = m.run(rl);
      spend();
      if (throttle_) {
        std::this_thread::sleep_until(wall_start + std::chrono::nanoseconds(clock_spent));
        if (s.reason == StopReason::TimeLimit && time_left > 0) continue;
      }
      if (slice != 0) {
        std::this_thread::sleep_until(wall_start + std::chrono::duration<double>(static_cast<double>(orders_spent) /
                                                                                  static_cast<double>(throttle_rate_)));
        if (s.reason == StopReason::OrderLimit && orders_left > 0) continue;
      }
    }
    past_break = false;
    if (s.reason == StopReason::Breakpoint) {
      Point* p = points_.hit(m, s.slot, previous_slot_);
      if (p == nullptr) {
        past_break = true;
        continue;
      }
      last_stop_ = s;
      report_stop(s, p);
      std::vector<std::string> actions = p->bp.actions;
      bool resume = false;
      if (!actions.empty() && (same_word(actions.back(), "continue") || same_word(actions.back(), "c"))) {
        resume = true;
        actions.pop_back();
      }
      in_actions_ = true;
      for (const auto& action : actions) {
        const Outcome o = execute(action);
        if (o != Outcome::Ok) {
          pending_ = o;
          resume = false;
          break;
        }
      }
      in_actions_ = false;
      if (resume) {
        past_break = true;
        continue;
      }
      return s;
    }
    last_stop_ = s;
    if (!(show_each && s.reason == StopReason::OrderLimit)) report_stop(s, nullptr);
    if (s.reason == StopReason::Interrupted) pending_ = interactive_ ? Outcome::Ok : Outcome::Interrupted;
    return s;
  }
}

void Monitor::report_stop(const Stop& s, const Point* bp) {
  std::string text = describe_stop(*m_, s);
  if (bp != nullptr) {
    text.pop_back();
    text += fmt::format(" [breakpoint {}, pass {}]\n", bp->id, bp->bp.hits);
  }
  if (s.reason == StopReason::Watchpoint && previous_slot_ && *previous_slot_ < kSlots && *previous_slot_ != s.slot)
    text += fmt::format("  by {} ({})\n", format_slot(*previous_slot_),
                        order_text(order_bits(m_->memory[*previous_slot_ / 2], *previous_slot_ % 2 == 1)));
  print(text);
}

Outcome Monitor::execute(std::string_view line) {
  std::vector<Token> tokens;
  try {
    tokens = tokenize(line);
  } catch (const CommandError& e) {
    complain(e.what());
    return Outcome::Usage;
  }
  if (tokens.empty()) return Outcome::Ok;
  if (echo_) print(fmt::format("{}{}\n", in_actions_ ? "  + " : "maniac> ", line));
  std::string name = tokens[0].text;
  std::string format;
  if (const auto slash = name.find('/'); slash != std::string::npos && slash > 0) {
    format = name.substr(slash + 1);
    name.resize(slash);
  }
  const Command* c = find_command(name);
  if (c == nullptr) {
    const std::vector<std::string> could = commands_starting(name);
    if (could.size() > 1) {
      std::string list;
      for (const auto& n : could) list += (list.empty() ? "" : ", ") + n;
      complain(fmt::format("command \"{}\" is ambiguous (expected more of one of: {})", name, list));
    } else {
      complain(fmt::format("unknown command \"{}\" (expected a command; \"help\" lists them)", name));
    }
    return Outcome::Usage;
  }
  Outcome result = Outcome::Ok;
  try {
    Args args(line.substr(tokens[0].end), std::string(name), std::string(c->usage));
    if (!format.empty()) {
      if (!c->formats) args.fail(fmt::format("takes no /{} format (only examine does)", format));
      if (format.size() != 1 || std::string_view("ofis").find(format[0]) == std::string_view::npos)
        args.fail(fmt::format("unknown format /{} (expected /o octal, /f fraction, /i integer or /s symbolic)", format));
      format_ = format[0];
    } else {
      format_ = 0;
    }
    if (in_actions_ && c->runs_machine)
      args.fail("a breakpoint's commands cannot run the machine (only a final continue may)");
    (this->*c->handler)(args);
    sync_printer();
    if (quit_requested_) result = Outcome::Quit;
  } catch (const CommandError& e) {
    complain(e.what());
    result = Outcome::Usage;
  } catch (const AssertionFailed& e) {
    complain(e.what());
    result = Outcome::AssertFailed;
  } catch (const std::exception& e) {
    complain(e.what());
    result = Outcome::Failed;
  }
  if (!in_actions_ && pending_ != Outcome::Ok && result == Outcome::Ok) {
    result = pending_;
  }
  if (!in_actions_) pending_ = Outcome::Ok;
  return result;
}

int Monitor::run_script(std::istream& in, const std::string& name) {
  std::string line;
  int number = 0;
  int code = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    where_ = fmt::format("{}:{}: ", name, number);
    const Outcome o = execute(line);
    if (o == Outcome::Quit) {
      code = quit_code_;
      break;
    }
    if (o != Outcome::Ok) {
      code = exit_code(o);
      break;
    }
  }
  where_.clear();
  out_.flush();
  return code;
}

}  // namespace maniac::monitor
