#include "emulator/trace.hpp"

#include <fmt/format.h>

#include "emulator/files/text_lines.hpp"

namespace maniac {

std::string format_slot(std::uint32_t slot) { return fmt::format("{:04o} {}", slot / 2, slot % 2 ? 'R' : 'L'); }

std::string disassemble_order(Order o) {
  const OrderInfo* info = order_info(o.code);
  if (info == nullptr) return fmt::format("?{:03o} {:04o}", o.code, o.address);
  return fmt::format("{:<6} {:04o}", info->mnemonic, o.address);
}

std::string trace_line(const Machine& m, std::uint32_t slot) {
  const std::string order = slot < kSlots ? disassemble_order(m.order_to_run(slot)) : "(past memory)";
  return fmt::format("{}  {:<11} | A {} R {} | {:.3f}\n", format_slot(slot), order, octal_word(m.a), octal_word(m.r),
                     static_cast<double>(m.clock) / 1000.0);
}

std::string format_time(Nanoseconds t) {
  const double seconds = static_cast<double>(t) / 1e9;
  if (seconds < 60) return fmt::format("{:.6f} s", seconds);
  const auto minutes = static_cast<long long>(seconds / 60);
  if (minutes < 60) return fmt::format("{:.6f} s ({} min {:.1f} s)", seconds, minutes, seconds - 60.0 * minutes);
  return fmt::format("{:.6f} s ({} h {} min {:.1f} s)", seconds, minutes / 60, minutes % 60, seconds - 60.0 * minutes);
}

}  // namespace maniac
