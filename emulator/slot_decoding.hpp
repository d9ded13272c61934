// The order loop's inline internals, for the sources that run or restore it
// (machine.cpp, order_loop.cpp, state.cpp) and no other: decoding a slot, and
// keeping decoded slots true over stores into code. Declared, with what each
// is for, in Machine's private part (emulator/machine.hpp); inline because
// every store into code and every decode pays for a call.
#pragma once

#include "emulator/machine.hpp"

namespace maniac {

inline Machine::Slot Machine::decode(std::uint32_t slot) const {
  constexpr auto kHaltClass = static_cast<std::uint8_t>(TimeClass::Halt);
  const auto number = static_cast<std::uint16_t>(slot);
  if (slot >= kSlots) return {0, 0, kRanOff, kHaltClass, 0, number};
  const Nanoseconds fetch = slot % 2 == 0 ? profile_.fetch : 0;
  const Order o = order_at(memory[slot / 2], slot % 2 == 1);
  const Decoding& d = decoding_[o.code];
  if (d.check == kMemoryOperand && o.address >= kMemoryWords) return {fetch, o.address, kBadAddress, kHaltClass, 0, number};
  if (d.check == kElsewhere) return decode_elsewhere(slot, o);
  return {d.time + d.per_address * o.address + fetch, o.address, o.code, d.time_class, readdress_below_[o.code], number};
}

inline void Machine::invalidate(std::uint32_t address, std::uint32_t executing) {
  Slot& right = cells_[2 * address + 1].slot;
  make_stale(cells_[2 * address].slot);
  if (executing != 2 * address) {
    make_stale(right);
  } else if (right.op != kBuffered && right.op != kStale) {
    buffered_op_[2 * address + 1] = right.op;
    buffered_code_[2 * address + 1] = static_cast<std::uint8_t>(order_at(memory[address], true).code);
    right.op = kBuffered;
    right.readdress_below = 0;
  }
  decoded_[address] = right.op == kBuffered;
}
inline void Machine::make_stale(Slot& slot) {
  slot.op = kStale;
  slot.readdress_below = 0;
}


inline bool Machine::readdress(std::uint32_t s, std::uint32_t address) {
  // (Inline: the loop's address-modify orders and whole-order stores run it.)
  Slot& slot = cells_[s].slot;
  if (address < slot.readdress_below) {
    slot.address = static_cast<std::uint16_t>(address);
    return true;
  }
  return readdress_timed(s, address);
}

inline bool Machine::readdress_timed(std::uint32_t s, std::uint32_t address) {
  Slot& slot = cells_[s].slot;
  const Decoding& d = decoding_[slot.op];
  if (d.per_address == 0) return false;
  retime(s, d.time + d.per_address * address + (s % 2 == 0 ? profile_.fetch : 0));
  slot.address = static_cast<std::uint16_t>(address);
  return true;
}

inline void Machine::retime(std::uint32_t s, Nanoseconds cost) {
  Cell& c = cells_[s];
  extra_time_[s] += static_cast<Nanoseconds>(c.executions) * (c.slot.cost - cost);
  c.slot.cost = cost;
}

inline bool Machine::read_around_exact(std::uint32_t address, Stop& stop) {
  const auto failure = read_around.access_exact(address, pending_errors_);
  if (!failure && pending_errors_.empty()) [[likely]] return false;
  return read_around_done(failure, stop);
}

}  // namespace maniac
