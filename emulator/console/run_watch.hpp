// What `maniac run` does while the machine runs: it runs to the run's limits
// in stretches (checkpoints), counts the passes through a label (--per-pass:
// the label's slot is a stop cell, so the run stays in the fast loop), and on
// a terminal beats every few seconds (orders, machine time, host rate), so an
// endless loop shows. None of it changes the run: a stretch ends as a limit
// does and the next goes on exactly where it stopped.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "emulator/machine.hpp"

namespace maniac {

class RunWatch {
 public:
  RunWatch() = default;
  ~RunWatch();
  RunWatch(const RunWatch&) = delete;
  RunWatch& operator=(const RunWatch&) = delete;

  // Count the passes through `slot` (named `label` in the report) from now on.
  void count_passes(Machine& m, std::uint32_t slot, std::string label);
  // Write a line to `out` every `seconds` of host time while the run runs
  // (a timer signal stops the run between orders; the run goes on).
  void beat_every(Machine& m, double seconds, std::FILE* out);
  // The user's Ctrl-C (or SIGTERM): the run stops, even if a beat was due too.
  static void user_interrupt();

  // The table of passes: set-up, each pass, after the last (empty without count_passes).
  std::string describe_passes(const Machine& m) const;
  std::size_t passes() const { return marks_.empty() ? 0 : marks_.size(); }

  // Runs to the whole run's limits (end_orders, end_time: the machine's own
  // counters; 0 for none). With `every`, the machine is saved to `checkpoint`
  // each time its order count reaches a multiple of it, and when interrupted.
  Stop run_to_limits(Machine& m, std::uint64_t end_orders, Nanoseconds end_time, std::uint64_t every,
                     const std::string& checkpoint);

 private:
  struct Mark {
    std::uint64_t orders;
    Nanoseconds clock;
  };
  // The run stopped: true if it goes on (a pass through the label, a beat).
  bool goes_on(Machine& m, const Stop& stop);
  // The run goes on from where it stopped: standing at the label, that is a pass
  // (a run started at a stop cell runs its order without stopping).
  void going_on(const Machine& m);
  void beat(const Machine& m);

  bool counting_ = false;
  std::uint32_t slot_ = 0;
  std::string label_;
  Mark start_{};
  std::vector<Mark> marks_;
  std::FILE* beat_out_ = nullptr;
  std::chrono::steady_clock::time_point last_beat_{};
  std::uint64_t last_beat_orders_ = 0;
};

}  // namespace maniac
