#include "emulator/monitor_history.hpp"

#include <fmt/format.h>

#include "emulator/files/text_lines.hpp"
#include "emulator/trace.hpp"

namespace maniac::monitor {

void History::resize(std::size_t capacity) {
  std::vector<HistoryEntry> kept = last(capacity);
  ring_.assign(capacity, HistoryEntry{});
  end_ = ring_.data() + ring_.size();
  clear();
  if (capacity == 0) end_ = next_ = nullptr;
  for (const auto& e : kept) record(e.slot, e.word, e.a, e.r, e.clock);
}

std::vector<HistoryEntry> History::last(std::size_t n) const {
  std::vector<HistoryEntry> out;
  if (ring_.empty()) return out;
  n = std::min<std::size_t>(n, size());
  const auto next = static_cast<std::size_t>(next_ - ring_.data());
  for (std::size_t i = (next + ring_.size() - n) % ring_.size(); out.size() < n; i = (i + 1) % ring_.size())
    out.push_back(ring_[i]);
  return out;
}

std::string History::format(const HistoryEntry& e) {
  const std::string order = e.slot < kSlots ? disassemble_order(split_order(e.order())) : "(past memory)";
  return fmt::format("{}  {:<11} | A {} R {} | {:.3f}\n", format_slot(e.slot), order, octal_word(e.a), octal_word(e.r),
                     static_cast<double>(e.clock) / 1000.0);
}

}  // namespace maniac::monitor
