#include "emulator/run_report.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "emulator/trace.hpp"

namespace maniac {

std::string describe_stop(const Machine& m, const Stop& stop) {
  std::string where;
  // The order that ran there (a fault, a halt, a stop once the order was
  // done) or runs there next (a breakpoint, a limit, the tape's end): a right
  // order its left order has just rewritten is the buffered old one either
  // way, not what the word now holds.
  const bool ran = stop.reason != StopReason::TapeEnd && stop.reason != StopReason::OrderLimit && stop.reason != StopReason::TimeLimit &&
                   stop.reason != StopReason::Breakpoint && stop.reason != StopReason::Interrupted && stop.reason != StopReason::None;
  if (stop.slot < kSlots)
    where = fmt::format(" at {} ({})", format_slot(stop.slot), disassemble_order(ran ? m.order_run(stop.slot) : m.order_to_run(stop.slot)));
  return fmt::format("stopped: {}{}{}\n", stop_name(stop.reason), where, stop.detail.empty() ? "" : ": " + stop.detail);
}

std::string describe_overflows(const Machine& m, std::size_t most) {
  std::vector<std::uint32_t> slots;
  for (std::uint32_t s = 0; s < kSlots; ++s)
    if (m.overflows_at[s] != 0) slots.push_back(s);
  std::stable_sort(slots.begin(), slots.end(), [&](std::uint32_t a, std::uint32_t b) { return m.overflows_at[a] > m.overflows_at[b]; });
  std::uint64_t counted = 0;
  for (std::uint32_t s : slots) counted += m.overflows_at[s];
  if (slots.empty()) return {};
  std::string out = fmt::format("overflows by order ({} order{}):\n", slots.size(), slots.size() == 1 ? "" : "s");
  for (std::size_t i = 0; i < slots.size() && i < most; ++i)
    out += fmt::format("  {}  {:<11} {:>12}\n", format_slot(slots[i]), disassemble_order(order_at(m.memory[slots[i] / 2], slots[i] % 2 == 1)),
                       m.overflows_at[slots[i]]);
  if (slots.size() > most) out += fmt::format("  ({} more order{})\n", slots.size() - most, slots.size() - most == 1 ? "" : "s");
  if (counted < m.overflows) out += fmt::format("  ({} before this machine was loaded from a saved state)\n", m.overflows - counted);
  return out;
}

std::vector<Section> sections_of(const std::vector<Symbol>& symbols) {
  std::vector<Section> out;
  for (const auto& s : symbols)
    if (s.name.starts_with("sec_") && s.value < kMemoryWords) out.push_back({s.name.substr(4), s.value});
  std::stable_sort(out.begin(), out.end(), [](const Section& a, const Section& b) { return a.first_word < b.first_word; });
  return out;
}

std::vector<SectionTime> time_by_section(const Breakdown& b, const std::vector<Section>& sections) {
  std::vector<SectionTime> out;
  if (sections.empty() || sections.front().first_word > 0) out.push_back({"(before the first section)", 0, 0});
  for (const auto& s : sections) out.push_back({s.name, 0, 0});
  size_t at = 0;
  const size_t offset = (sections.empty() || sections.front().first_word > 0) ? 1 : 0;
  for (std::uint32_t slot = 0; slot < kSlots; ++slot) {
    while (at < sections.size() && sections[at].first_word <= slot / 2) ++at;
    SectionTime& t = out[at == 0 ? 0 : at - 1 + offset];
    t.orders += b.slot_orders[slot];
    t.time += b.slot_time[slot];
  }
  return out;
}

std::string describe_breakdown(const Machine& m, const std::vector<Section>& sections) {
  const Breakdown b = m.breakdown();
  const double total = std::max<double>(1, static_cast<double>(b.total()));
  std::string out = fmt::format("orders executed: {}\nmachine time: {}\n", m.orders, format_time(m.clock));
  if (m.overflows) {
    out += fmt::format("overflows: {} (the overflow flag is set)\n", m.overflows);
    out += describe_overflows(m, 8);
  }
  out += fmt::format("time by order class:\n  {:<14} {:>12} {:>16} {:>7}\n", "class", "orders", "seconds", "share");
  out += fmt::format("  {:<14} {:>12} {:>16.6f} {:>6.1f}%\n", "order fetch", b.fetches, b.fetch_time / 1e9,
                     100.0 * static_cast<double>(b.fetch_time) / total);
  for (int c = 0; c < kTimeClassCount; ++c) {
    if (b.class_orders[c] == 0 && b.class_time[c] == 0) continue;
    out += fmt::format("  {:<14} {:>12} {:>16.6f} {:>6.1f}%\n", time_class_name(static_cast<TimeClass>(c)),
                       b.class_orders[c], b.class_time[c] / 1e9, 100.0 * static_cast<double>(b.class_time[c]) / total);
  }
  if (!sections.empty()) {
    out += fmt::format("time by program section:\n  {:<22} {:>12} {:>16} {:>7}\n", "section", "orders", "seconds", "share");
    for (const auto& s : time_by_section(b, sections))
      if (s.orders || s.time)
        out += fmt::format("  {:<22} {:>12} {:>16.6f} {:>6.1f}%\n", s.name, s.orders, s.time / 1e9,
                           100.0 * static_cast<double>(s.time) / total);
  }
  return out;
}

}  // namespace maniac
