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
  Word word;  // the order's word as it was (the loop records it whole: its order is taken out when shown)
  Word a, r;
  Nanoseconds clock;
  std::uint32_t order() const { return slot < kSlots ? order_bits(word, slot % 2 == 1) : 0; }  // its 20 bits
};

class History {
 public:
  explicit History(std::size_t capacity = 1000) { resize(capacity); }
  History(const History&) = delete;  // it points into its own ring (the loop holds it by pointer)
  History& operator=(const History&) = delete;
  void resize(std::size_t capacity);  // 0 turns the history off; keeps the newest entries
  std::size_t capacity() const { return ring_.size(); }
  std::size_t size() const { return full_ ? ring_.size() : static_cast<std::size_t>(next_ - ring_.data()); }
  void clear() {
    next_ = ring_.data();
    full_ = false;
  }
  // The order loop records into the history it is given (Instruments::
  // history) before every order, so it is inline, and it keeps a pointer to
  // the ring's next entry rather than a count to divide.
  void record(std::uint32_t slot, Word word, Word a, Word r, Nanoseconds clock) {
    if (next_ == end_) return;  // no ring (capacity 0)
    *next_ = {slot, word, a, r, clock};
    if (++next_ == end_) {
      next_ = ring_.data();
      full_ = true;
    }
  }
  // The newest `n` entries, oldest first.
  std::vector<HistoryEntry> last(std::size_t n) const;
  static std::string format(const HistoryEntry& e);  // trace_line's format

 private:
  std::vector<HistoryEntry> ring_;
  HistoryEntry* next_ = nullptr;  // where the next entry goes
  HistoryEntry* end_ = nullptr;   // the ring's end (== next_ only for no ring)
  bool full_ = false;             // the ring has gone round: every entry holds an order
};

}  // namespace maniac::monitor
