#include "emulator/machine.hpp"

#include <fmt/format.h>

#include <limits>
#include <stdexcept>

#include "emulator/charset.hpp"
#include "emulator/files/text_lines.hpp"
#include "emulator/slot_decoding.hpp"

namespace maniac {

std::string_view stop_name(StopReason r) {
  switch (r) {
    case StopReason::None: return "running";
    case StopReason::Halt: return "halt";
    case StopReason::IllegalOrder: return "illegal order";
    case StopReason::DivideCheck: return "divide check";
    case StopReason::Overflow: return "overflow";
    case StopReason::AddressOutOfRange: return "address out of range";
    case StopReason::DrumAddressOutOfRange: return "drum address out of range";
    case StopReason::ReadAroundFault: return "read-around fault";
    case StopReason::TapeEnd: return "end of input tape";
    case StopReason::OrderLimit: return "order limit";
    case StopReason::TimeLimit: return "time limit";
    case StopReason::Breakpoint: return "breakpoint";
    case StopReason::Watchpoint: return "watchpoint";
    case StopReason::Interrupted: return "interrupted";
  }
  return "?";
}

int exit_code(StopReason r) {
  switch (r) {
    case StopReason::None:
    case StopReason::Halt: return 0;
    case StopReason::IllegalOrder: return 10;
    case StopReason::DivideCheck: return 11;
    case StopReason::Overflow: return 12;
    case StopReason::AddressOutOfRange: return 13;
    case StopReason::DrumAddressOutOfRange: return 14;
    case StopReason::ReadAroundFault: return 15;
    case StopReason::TapeEnd: return 16;
    case StopReason::OrderLimit: return 20;
    case StopReason::TimeLimit: return 21;
    case StopReason::Breakpoint: return 30;
    case StopReason::Watchpoint: return 31;
    case StopReason::Interrupted: return 130;
  }
  return 1;
}

Nanoseconds order_time(const Profile& p, Op op, std::uint32_t address) {
  switch (kOrders[static_cast<unsigned>(op)].time_class) {
    case TimeClass::AddType: return p.add_type;
    case TimeClass::Multiply: return p.multiply;
    case TimeClass::Divide: return p.divide;
    case TimeClass::Transfer: return p.transfer;
    case TimeClass::Store: return p.store;
    case TimeClass::AddressStore: return p.address_store;
    case TimeClass::Shift: return p.shift + static_cast<Nanoseconds>(address) * p.shift_per_place;
    case TimeClass::Drum: return p.drum_order;
    case TimeClass::Tape: return p.tape_word;
    case TimeClass::Printer:
      if (op == Op::PrintWord) return 14 * p.printer_char;
      return address == charset::kNewLine ? p.printer_line : p.printer_char;
    case TimeClass::Halt: return p.halt;
  }
  return 0;
}

Nanoseconds Breakdown::total() const {
  Nanoseconds t = fetch_time;
  for (auto c : class_time) t += c;
  return t;
}

Usage operator-(const Usage& a, const Usage& b) {
  return {a.one_bits - b.one_bits, a.printer_chars - b.printer_chars, a.printer_lines - b.printer_lines,
          a.drum_words - b.drum_words, a.drum_wait - b.drum_wait, a.one_bits_counted && b.one_bits_counted};
}

Breakdown operator-(const Breakdown& a, const Breakdown& b) {
  Breakdown d;
  d.usage = a.usage - b.usage;
  for (int c = 0; c < kTimeClassCount; ++c) {
    d.class_time[c] = a.class_time[c] - b.class_time[c];
    d.class_orders[c] = a.class_orders[c] - b.class_orders[c];
  }
  d.fetch_time = a.fetch_time - b.fetch_time;
  d.fetches = a.fetches - b.fetches;
  for (std::size_t i = 0; i < d.slot_time.size(); ++i) {
    d.slot_time[i] = a.slot_time[i] - b.slot_time[i];
    d.slot_orders[i] = a.slot_orders[i] - b.slot_orders[i];
  }
  return d;
}

Machine::Machine(Profile profile) {
  drum.words.assign(profile.drum_words, 0);
  set_profile(std::move(profile));
}

void Machine::set_profile(Profile p) {
  // A slot's time must fit 32 bits (the decoding tables and a saved state
  // hold it so); refuse a profile that could overflow it.
  Nanoseconds longest = 0;
  for (const auto& o : kOrders) longest = std::max(longest, order_time(p, o.op, kAddressMask));
  if (longest + p.fetch > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error(fmt::format("profile {}: an order would take {} us, beyond the model's limit of 4294 s",
                                         p.name, (longest + p.fetch) / 1000));
  if (drum.words.size() != p.drum_words) drum.words.resize(p.drum_words, 0);
  for (std::uint32_t s = 0; s <= kSlots; ++s) fold(s);  // under the profile that charged it
  profile_ = std::move(p);
  for (unsigned code = 0; code < decoding_.size(); ++code) {
    const OrderInfo* info = order_info(code);
    if (info == nullptr || info->operand == Operand::Character) {
      decoding_[code] = {0, 0, static_cast<std::uint8_t>(TimeClass::Halt), kElsewhere};
      readdress_below_[code] = 0;
      continue;
    }
    const bool shift = info->time_class == TimeClass::Shift;
    const bool memory_operand = info->operand == Operand::Memory || info->operand == Operand::JumpTarget;
    const auto per_address = static_cast<std::uint32_t>(shift ? profile_.shift_per_place : 0);
    decoding_[code] = {static_cast<std::uint32_t>(order_time(profile_, info->op, 0)), per_address,
                       static_cast<std::uint8_t>(info->time_class), memory_operand ? kMemoryOperand : kPlain};
    readdress_below_[code] = static_cast<std::uint16_t>(per_address != 0 ? 0 : memory_operand ? kMemoryWords : kAddressMask + 1);
  }
  read_around = read_around.restarted(profile_);
  for (std::uint32_t s = 0; s <= kSlots; ++s) {
    if (cells_[s].slot.op == kBuffered) {  // the right order already fetched stays; only its time changes
      cells_[s].slot.cost = static_cast<std::uint32_t>(order_time(profile_, static_cast<Op>(buffered_op_[s]), cells_[s].slot.address));
      continue;
    }
    cells_[s].slot = decode(s);
  }
  decoded_.fill(1);
}

void Machine::load(const Image& image) {
  memory = image.words;
  reset();
  control = 2 * image.start_word + (image.start_right ? 1 : 0);
  // Starting at a right order still reads its word first (a jump there would
  // pay the same fetch): charged here, as a fetch of the starting order.
  if (image.start_right) {
    clock = profile_.fetch;
    add_share(folded_, {control, cells_[control].slot.time_class, 0, 0, profile_.fetch, 1});
  }
}

void Machine::reset() {
  a = r = 0;
  control = 0;
  overflow = false;
  overflows = 0;
  overflows_at.fill(0);
  clock = 0;
  orders = 0;
  usage = {};
  tape.position = 0;
  printer.output.clear();
  warnings.clear();
  jump_count = 0;
  jump_sources.fill(0);
  for (auto& c : cells_) c.executions = 0;
  extra_time_.fill(0);
  folded_ = {};
  read_around = read_around.restarted(profile_);
  for (std::uint32_t s = 0; s <= kSlots; ++s) cells_[s].slot = decode(s);
  decoded_.fill(1);
}

Machine::Slot Machine::decode_elsewhere(std::uint32_t slot, Order o) const {
  const Nanoseconds fetch = (slot % 2 == 0) ? profile_.fetch : 0;
  const OrderInfo* info = order_info(o.code);
  if (info == nullptr || (info->operand == Operand::Character && !charset::valid(o.address)))
    return {fetch, o.address, kIllegal, static_cast<std::uint8_t>(TimeClass::Halt), 0, static_cast<std::uint16_t>(slot)};
  return {order_time(profile_, info->op, o.address) + fetch, o.address, o.code, static_cast<std::uint8_t>(info->time_class),
          0, static_cast<std::uint16_t>(slot)};
}

Machine::Folded Machine::share_of(std::uint32_t slot, const Slot& decoded, std::uint64_t executions, Nanoseconds extra,
                                  Nanoseconds fetch) {
  const bool left = slot % 2 == 0;
  const auto n = static_cast<Nanoseconds>(executions);
  Folded f{slot, decoded.time_class, executions, n * (static_cast<Nanoseconds>(decoded.cost) - (left ? fetch : 0)),
           left ? n * fetch : 0, left ? executions : 0};
  // A jump's only extra time is the fetch of a right-half target.
  if (decoded.time_class == static_cast<std::uint8_t>(TimeClass::Transfer)) {
    f.fetch_time += extra;
    f.fetches += fetch > 0 ? static_cast<std::uint64_t>(extra / fetch) : 0;
  } else {
    f.class_time += extra;
  }
  return f;
}

void Machine::fold(std::uint32_t slot) {
  if (cells_[slot].executions == 0 && extra_time_[slot] == 0) return;
  add_share(folded_, share_of(slot, cells_[slot].slot, cells_[slot].executions, extra_time_[slot], profile_.fetch));
  cells_[slot].executions = 0;
  extra_time_[slot] = 0;
}

void Machine::write(std::uint32_t address, Word w) {
  invalidate(address, kSlots);  // not executing: no order is buffered
  memory[address] = wrap(w);
}

void Machine::stop_at(std::uint32_t slot) {
  if (slot > kSlots) throw std::out_of_range(fmt::format("stop_at: slot {} past the last ({})", slot, kSlots));
  if (stop_at_.test(slot)) return;
  stop_at_.set(slot);
  stop_slots_.push_back(slot);
}

void Machine::clear_stop(std::uint32_t slot) {
  if (slot > kSlots || !stop_at_.test(slot)) return;
  stop_at_.set(slot, false);
  std::erase(stop_slots_, slot);
}

void Machine::clear_stops() {
  stop_at_.reset();
  stop_slots_.clear();
}

bool Machine::apply_read_around(std::uint32_t address, Stop& stop) {
  return read_around_done(read_around.access(address, clock, pending_errors_), stop);
}

bool Machine::read_around_done(const std::optional<SpotFailure>& failure, Stop& stop) {
  for (const BitError& e : pending_errors_) {
    invalidate(e.address, control);
    memory[e.address] = from_bits(bits(memory[e.address]) ^ (std::uint64_t{1} << (kWordBits - 1 - e.bit)));
    // A lost bit changes the word as a store would: hooks that watch for new code see it.
    if (instruments.on_access) instruments.on_access(e.address, true);
  }
  pending_errors_.clear();
  if (!failure) return false;
  const std::string what = fmt::format("spot {:04o} disturbed {} times since its regeneration (limit {}), by an access to {:04o}",
                                       failure->spot, failure->disturbances, failure->limit, failure->culprit);
  switch (read_around.policy()) {
    case ReadAroundPolicy::Stop:
      stop = {StopReason::ReadAroundFault, control, what};
      return true;
    case ReadAroundPolicy::Warn:
      if (warnings.size() < 100) warnings.push_back(fmt::format("read-around: {}", what));
      return false;
    default: return false;
  }
}

bool Machine::operand_access(std::uint32_t address, bool write, Stop& stop) {
  if (instruments.on_access) instruments.on_access(address, write);
  bool stopping = false;
  if ((write ? instruments.watch_writes : instruments.watch_reads).test(address)) {
    stop = {StopReason::Watchpoint, control, fmt::format("{} of {:04o}", write ? "write" : "read", address)};
    stopping = true;
  }
  if (read_around.policy() != ReadAroundPolicy::Off && apply_read_around(address, stop)) stopping = true;
  return stopping;
}

void Machine::add_share(Breakdown& b, const Folded& f) {
  b.class_orders[f.time_class] += f.executions;
  b.class_time[f.time_class] += f.class_time;
  b.fetch_time += f.fetch_time;
  b.fetches += f.fetches;
  b.slot_orders[f.slot] += f.executions;
  b.slot_time[f.slot] += f.class_time + f.fetch_time;
}

Breakdown Machine::breakdown() const {
  Breakdown b = folded_;
  b.usage = usage;
  b.usage.one_bits_counted = count_multiplier_bits || profile_.multiply_per_one_bit != 0;
  for (std::uint32_t s = 0; s <= kSlots; ++s)
    if (cells_[s].executions != 0 || extra_time_[s] != 0)
      add_share(b, share_of(s, cells_[s].slot, cells_[s].executions, extra_time_[s], profile_.fetch));
  return b;
}

bool Machine::operator==(const Machine& o) const {
  if (a != o.a || r != o.r || control != o.control || overflow != o.overflow || overflows != o.overflows ||
      clock != o.clock || orders != o.orders || !(usage == o.usage) || memory != o.memory || !(drum == o.drum) || !(tape == o.tape) ||
      !(printer == o.printer) || !(read_around == o.read_around))
    return false;
  const Breakdown x = breakdown(), y = o.breakdown();
  return x.class_time == y.class_time && x.class_orders == y.class_orders && x.fetch_time == y.fetch_time &&
         x.slot_time == y.slot_time && x.slot_orders == y.slot_orders;
}

Order Machine::order_to_run(std::uint32_t slot) const {
  if (slot % 2 == 1 && slot < kSlots && cells_[slot].slot.op == kBuffered) return {buffered_code_[slot], cells_[slot].slot.address};
  return order_at(memory[slot / 2 % kMemoryWords], slot % 2 == 1);
}

Word Machine::word_to_run(std::uint32_t slot) const {
  if (slot >= kSlots) return 0;
  const Word w = memory[slot / 2];
  return slot % 2 == 1 ? make_word(order_at(w, false), order_to_run(slot)) : w;
}

}  // namespace maniac
