#include "emulator/console/run_watch.hpp"

#include <fmt/format.h>
#include <sys/time.h>

#include <algorithm>
#include <csignal>
#include <limits>

#include "emulator/state.hpp"
#include "emulator/trace.hpp"

namespace maniac {

namespace {

// The beat's timer signal and the user's interrupt: set from signal handlers.
Machine* beating = nullptr;
volatile std::sig_atomic_t beat_due = 0;
volatile std::sig_atomic_t user_stopped = 0;
void (*old_alarm)(int) = SIG_DFL;

extern "C" void on_alarm(int) {
  beat_due = 1;
  if (beating != nullptr) beating->interrupt = true;
}

void set_timer(double seconds) {
  itimerval t{};
  const auto us = static_cast<long long>(seconds * 1e6);
  t.it_interval.tv_sec = static_cast<time_t>(us / 1'000'000);
  t.it_interval.tv_usec = static_cast<suseconds_t>(us % 1'000'000);
  t.it_value = t.it_interval;
  setitimer(ITIMER_REAL, &t, nullptr);
}

}  // namespace

RunWatch::~RunWatch() {
  if (beat_out_ != nullptr) {
    set_timer(0);
    std::signal(SIGALRM, old_alarm);
    beating = nullptr;
    beat_due = 0;
  }
}

void RunWatch::user_interrupt() { user_stopped = 1; }

void RunWatch::count_passes(Machine& m, std::uint32_t slot, std::string label) {
  counting_ = true;
  slot_ = slot;
  label_ = std::move(label);
  start_ = {m.orders, m.clock};
  m.stop_at(slot);
  going_on(m);  // a run that starts at the label passes it first
}

void RunWatch::beat_every(Machine& m, double seconds, std::FILE* out) {
  beat_out_ = out;
  beating = &m;
  beat_due = 0;
  user_stopped = 0;
  last_beat_ = std::chrono::steady_clock::now();
  last_beat_orders_ = m.orders;
  old_alarm = std::signal(SIGALRM, on_alarm);
  set_timer(seconds);
}

void RunWatch::going_on(const Machine& m) {
  if (!counting_ || m.control != slot_) return;
  if (!marks_.empty() && marks_.back().orders == m.orders) return;  // counted already: it has not run since
  marks_.push_back({m.orders, m.clock});
}

void RunWatch::beat(const Machine& m) {
  const auto now = std::chrono::steady_clock::now();
  const double host = std::chrono::duration<double>(now - last_beat_).count();
  const double rate = host > 0 ? static_cast<double>(m.orders - last_beat_orders_) / host : 0;
  fmt::print(beat_out_, "maniac run: {} orders, machine time {}, {:.1f} M orders/s on this host, at {}{}\n", m.orders,
             format_time(m.clock), rate / 1e6, format_slot(m.control),
             counting_ ? fmt::format(", {} passes through {}", marks_.size(), label_) : std::string());
  std::fflush(beat_out_);
  last_beat_ = now;
  last_beat_orders_ = m.orders;
}

bool RunWatch::goes_on(Machine& m, const Stop& stop) {
  if (counting_ && stop.reason == StopReason::Breakpoint && stop.slot == slot_ && m.stops_at(slot_)) {
    going_on(m);
    return true;
  }
  // A stretch that ends at its own limit does not look at the interrupt flag.
  const bool interrupted = stop.reason == StopReason::Interrupted || m.interrupt;
  if (beat_out_ != nullptr && beat_due && interrupted && !user_stopped) {
    beat_due = 0;
    m.interrupt = false;
    beat(m);
    if (stop.reason == StopReason::Interrupted) {
      going_on(m);
      return true;
    }
  }
  return false;
}

Stop RunWatch::run_to_limits(Machine& m, std::uint64_t end_orders, Nanoseconds end_time, std::uint64_t every,
                             const std::string& checkpoint) {
  for (;;) {
    if (end_orders && m.orders >= end_orders) return {StopReason::OrderLimit, m.control, {}};
    if (end_time && m.clock >= end_time) return {StopReason::TimeLimit, m.control, {}};
    const std::uint64_t next = every ? (m.orders / every + 1) * every : 0;
    const bool at_checkpoint = every && (!end_orders || next < end_orders);
    const std::uint64_t stretch = at_checkpoint ? next - m.orders : end_orders ? end_orders - m.orders : 0;
    Stop stop = m.run({stretch, end_time ? end_time - m.clock : 0});
    if (goes_on(m, stop)) continue;
    // A stretch that ends at its own limit does not look at the interrupt flag.
    if (stop.reason == StopReason::OrderLimit && m.interrupt) {
      m.interrupt = false;
      stop = {StopReason::Interrupted, m.control, {}};
    }
    if (every && stop.reason == StopReason::Interrupted) save_state(checkpoint, m);
    if (!(at_checkpoint && stop.reason == StopReason::OrderLimit && m.orders == next)) return stop;
    save_state(checkpoint, m);
    going_on(m);
  }
}

std::string RunWatch::describe_passes(const Machine& m) const {
  if (!counting_) return {};
  std::string out = fmt::format("passes through {} ({}): {}\n", label_, format_slot(slot_), marks_.size());
  out += fmt::format("  {:<18} {:>14} {:>18}\n", "", "orders", "machine time (s)");
  auto row = [&](const std::string& name, Mark from, Mark to) {
    out += fmt::format("  {:<18} {:>14} {:>18.6f}\n", name, to.orders - from.orders, static_cast<double>(to.clock - from.clock) / 1e9);
  };
  const Mark end{m.orders, m.clock};
  row(marks_.empty() ? "the whole run" : "set-up", start_, marks_.empty() ? end : marks_.front());
  // Every pass, up to a screenful: the first 40 and the last; the summary covers them all.
  constexpr std::size_t kShown = 40;
  for (std::size_t i = 0; i + 1 < marks_.size(); ++i) {
    if (i < kShown || i + 2 == marks_.size()) row(fmt::format("pass {}", i + 1), marks_[i], marks_[i + 1]);
    else if (i == kShown) out += fmt::format("  ({} passes not shown)\n", marks_.size() - 2 - kShown);
  }
  if (!marks_.empty()) row("after the last", marks_.back(), end);
  if (marks_.size() >= 2) {
    std::uint64_t least_orders = ~std::uint64_t{0}, most_orders = 0;
    Nanoseconds least = std::numeric_limits<Nanoseconds>::max(), most = 0;
    for (std::size_t i = 0; i + 1 < marks_.size(); ++i) {
      least_orders = std::min(least_orders, marks_[i + 1].orders - marks_[i].orders);
      most_orders = std::max(most_orders, marks_[i + 1].orders - marks_[i].orders);
      least = std::min(least, marks_[i + 1].clock - marks_[i].clock);
      most = std::max(most, marks_[i + 1].clock - marks_[i].clock);
    }
    const double n = static_cast<double>(marks_.size() - 1);
    out += fmt::format("  a pass: {:.1f} orders, {:.6f} s of machine time on average (orders {}-{}, {:.6f}-{:.6f} s)\n",
                       static_cast<double>(marks_.back().orders - marks_.front().orders) / n,
                       static_cast<double>(marks_.back().clock - marks_.front().clock) / 1e9 / n, least_orders,
                       most_orders, static_cast<double>(least) / 1e9, static_cast<double>(most) / 1e9);
  }
  return out;
}

}  // namespace maniac
