// The monitor's history: the last N orders executed, each with the order as
// it was when it ran and A, R and the clock before it (as a trace line has them).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emulator/machine.hpp"

namespace maniac::monitor {

struct HistoryEntry {
  std::uint32_t slot;
  std::uint32_t order;  // the 20 bits of the order
  Word a, r;
  Nanoseconds clock;
};

class History {
 public:
  explicit History(std::size_t capacity = 1000) { resize(capacity); }
  void resize(std::size_t capacity);  // 0 turns the history off; keeps the newest entries
  std::size_t capacity() const { return ring_.size(); }
  std::size_t size() const { return full_ ? ring_.size() : next_; }
  void clear() {
    next_ = 0;
    full_ = false;
  }
  // The order loop records into the history it is given (Instruments::
  // history) before every order, so it is inline, and it keeps the ring's
  // next entry rather than a count to divide.
  void record(std::uint32_t slot, std::uint32_t order, Word a, Word r, Nanoseconds clock) {
    if (ring_.empty()) return;
    ring_[next_] = {slot, order, a, r, clock};
    if (++next_ == ring_.size()) {
      next_ = 0;
      full_ = true;
    }
  }
  // The newest `n` entries, oldest first.
  std::vector<HistoryEntry> last(std::size_t n) const;
  static std::string format(const HistoryEntry& e);  // trace_line's format

 private:
  std::vector<HistoryEntry> ring_;
  std::size_t next_ = 0;  // where the next entry goes
  bool full_ = false;     // the ring has gone round: every entry holds an order
};

}  // namespace maniac::monitor
