// The machine: registers, Williams memory, drum, tape reader and printer,
// and the order loop that runs them and counts every microsecond.
//
// Control is a slot index: 2 * word + half (0 left, 1 right), so falling
// through from a left order to the right one and on to the next word is +1.
// Every slot is decoded in advance (operation, address, time); a store into
// a word marks its two slots stale and they are decoded again when next
// executed, so self-modifying code stays exact at no cost to the plain path.
#pragma once

#include <array>
#include <bitset>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "emulator/devices.hpp"
#include "emulator/drum.hpp"
#include "emulator/image.hpp"
#include "emulator/orders.hpp"
#include "emulator/profile.hpp"
#include "emulator/read_around.hpp"
#include "emulator/word.hpp"

namespace maniac {

inline constexpr std::uint32_t kSlots = 2 * kMemoryWords;

enum class StopReason : std::uint8_t {
  None,
  Halt,
  IllegalOrder,
  DivideCheck,
  Overflow,
  AddressOutOfRange,
  DrumAddressOutOfRange,
  ReadAroundFault,
  TapeEnd,
  OrderLimit,
  TimeLimit,
  Breakpoint,
  Watchpoint,
  Interrupted,
};
std::string_view stop_name(StopReason r);
int exit_code(StopReason r);  // documented in docs/machine.md

struct Stop {
  StopReason reason = StopReason::None;
  std::uint32_t slot = 0;  // the order concerned (for limits: the next order)
  std::string detail;
};

struct RunLimits {
  std::uint64_t max_orders = 0;      // 0: no limit
  Nanoseconds max_time = 0;          // machine clock; 0: no limit
};

// What a debugger attaches. Any of it switches the run to the instrumented loop.
struct Instruments {
  std::bitset<kSlots + 1> breakpoints;
  std::bitset<kMemoryWords> watch_reads, watch_writes;
  // Called before each order, with the slot about to execute.
  std::function<void(std::uint32_t slot)> before_order;
  // Called on every operand access (fetches are not operand accesses).
  std::function<void(std::uint32_t address, bool write)> on_access;
  bool record_jumps = false;  // keep the last 64 jump sources
  bool active() const {
    return breakpoints.any() || watch_reads.any() || watch_writes.any() || before_order || on_access || record_jumps;
  }
};

// The time an order costs before anything data-dependent: the one formula.
Nanoseconds order_time(const Profile& p, Op op, std::uint32_t address);

// Time and orders by class and by slot, for the breakdown.
struct Breakdown {
  std::array<Nanoseconds, kTimeClassCount> class_time{};
  std::array<std::uint64_t, kTimeClassCount> class_orders{};
  Nanoseconds fetch_time = 0;  // order-pair fetches
  std::uint64_t fetches = 0;
  std::array<Nanoseconds, kSlots + 1> slot_time{};
  std::array<std::uint64_t, kSlots + 1> slot_orders{};
  Nanoseconds total() const;
};
// What was charged between two breakdowns of one run (b taken earlier).
Breakdown operator-(const Breakdown& a, const Breakdown& b);

class Machine {
 public:
  explicit Machine(Profile profile);

  // Memory and control from an image; registers, clock and counters cleared.
  void load(const Image& image);
  void reset();  // registers, clock, counters and devices; memory kept

  Stop run(const RunLimits& limits);  // fast loop unless instruments or read-around need the other
  // Whether run() takes the instrumented loop: only when something is attached.
  bool needs_instrumented_loop() const {
    return instruments.active() || read_around.policy() != ReadAroundPolicy::Off;
  }
  Stop step(std::uint64_t orders = 1);

  // --- state (public so the monitor, state files and tests can read it) ---
  Word a = 0;                 // accumulator
  Word r = 0;                 // arithmetic register (multiplier-quotient)
  std::uint32_t control = 0;  // slot of the next order
  bool overflow = false;      // set by any order that left the word; cleared by the user
  std::uint64_t overflows = 0;
  bool stop_on_overflow = false;
  Nanoseconds clock = 0;
  std::uint64_t orders = 0;   // orders executed
  std::array<Word, kMemoryWords> memory{};
  Drum drum;
  Tape tape;
  Printer printer;
  ReadAround read_around;
  Instruments instruments;
  std::vector<std::string> warnings;
  std::array<std::uint32_t, 64> jump_sources{};  // ring of slots that jumped
  std::uint32_t jump_count = 0;
  volatile bool interrupt = false;  // set from a signal handler: stop between orders

  const Profile& profile() const { return profile_; }
  void set_profile(Profile p);  // re-times every slot
  Breakdown breakdown() const;
  void write(std::uint32_t address, Word w);  // as a store does: code re-read

  bool operator==(const Machine& other) const;  // architectural state, clock and ledger

 private:
  friend struct StateCodec;

  struct Slot {
    std::uint32_t cost;     // nanoseconds, fetch included for a left order
    std::uint16_t address;
    std::uint8_t op;        // an Op, or one of the k* pseudo-operations below
    std::uint8_t time_class;
  };
  static constexpr std::uint8_t kStale = 255;        // decode again before executing
  static constexpr std::uint8_t kBuffered = 254;     // the right order of the word being executed was overwritten by its left order
  static constexpr std::uint8_t kIllegal = 253;
  static constexpr std::uint8_t kBadAddress = 252;
  static constexpr std::uint8_t kRanOff = 251;       // control past word 1023

  template <bool kInstrumented>
  Stop execute(const RunLimits& limits);
  // Decoding a slot: inline, since every store into code is paid for by a
  // decode when the order next runs. Codes outside the order code and printer
  // characters take decode_elsewhere.
  Slot decode(std::uint32_t slot) const {
    constexpr auto kHaltClass = static_cast<std::uint8_t>(TimeClass::Halt);
    if (slot >= kSlots) return {0, 0, kRanOff, kHaltClass};
    const auto fetch = static_cast<std::uint32_t>(slot % 2 == 0 ? profile_.fetch : 0);
    const Order o = order_at(memory[slot / 2], slot % 2 == 1);
    const Decoding& d = decoding_[o.code];
    if (d.check == kMemoryOperand && o.address >= kMemoryWords) return {fetch, o.address, kBadAddress, kHaltClass};
    if (d.check == kElsewhere) return decode_elsewhere(slot, o);
    return {d.time + d.per_address * o.address + fetch, o.address, o.code, d.time_class};
  }
  Slot decode_elsewhere(std::uint32_t slot, Order o) const;
  // What decoding needs of each operation code under the profile (set_profile
  // fills it): order_time(op, address) = time + per_address * address.
  static constexpr std::uint8_t kPlain = 0, kMemoryOperand = 1, kElsewhere = 2;
  // What an address-modify order may do to the decode of an order it changes:
  // nothing but set the new address (its time does not depend on it), the
  // same if the new address is in memory, or leave it to be decoded again.
  static constexpr std::uint8_t kPatchNone = 0, kPatchAny = 1, kPatchGoodAddress = 2;
  struct Decoding {
    std::uint32_t time;
    std::uint32_t per_address;  // a shift's time per place
    std::uint8_t time_class;
    std::uint8_t check;
    std::uint8_t patch;
  };
  std::array<Decoding, 256> decoding_{};
  // A word was written. Its orders are decoded again when next executed. The
  // right order of the word being executed is already in the control register
  // (IAS-family machines fetched both orders at once), so when the left order
  // rewrites its own word, the old right order still runs this once.
  // `executing`: the slot running (kSlots: none). Called before the word
  // changes, so a buffered order's operation code (which a stop names) is still
  // there to keep. Inline: every store runs it.
  void invalidate(std::uint32_t address, std::uint32_t executing) {
    Slot& right = slots_[2 * address + 1];
    slots_[2 * address].op = kStale;
    if (executing != 2 * address) {
      right.op = kStale;
    } else if (right.op != kBuffered && right.op != kStale) {
      buffered_op_[2 * address + 1] = right.op;
      buffered_code_[2 * address + 1] = static_cast<std::uint8_t>(order_at(memory[address], true).code);
      right.op = kBuffered;
    }
    decoded_[address] = right.op == kBuffered;
  }
  // Word w about to be stored over slot s's word: true if s then needs no
  // decode, being stale already or holding w's operation with a time that does
  // not depend on the address (its new address is set here, as a decode would
  // set it); false: decode it again. Inline: every store into code runs it.
  bool same_operation(std::uint32_t s, Word w) {
    Slot& slot = slots_[s];
    if (slot.op == kStale) return true;
    const Order o = order_at(w, s % 2 == 1);
    if (o.code != slot.op || !patchable(slot.op, o.address)) return false;
    slot.address = o.address;
    return true;
  }
  // Whether a slot holding `op` takes a new address without a decode (Decoding::patch).
  bool patchable(std::uint8_t op, std::uint32_t address) const {
    const std::uint8_t patch = decoding_[op].patch;
    return patch == kPatchAny || (patch == kPatchGoodAddress && address < kMemoryWords);
  }
  void fold(std::uint32_t slot);  // move a slot's counts into the ledger before its cost changes
  bool operand_access(std::uint32_t address, bool write, Stop& stop);
  // The stop, explained from the state it left (drum_transfer: an address stop of a drum order).
  Stop stop_detail(StopReason reason, std::uint32_t slot, bool drum_transfer) const;
  unsigned code_run(std::uint32_t slot) const;
  bool apply_read_around(std::uint32_t address, Stop& stop);

  Profile profile_;
  std::array<Slot, kSlots + 1> slots_{};
  // Whether a word may have a decoded slot: 0 means both are stale, so a store
  // into a data word is one test (set with every decode, cleared by invalidate).
  std::array<std::uint8_t, kMemoryWords> decoded_{};
  std::array<std::uint8_t, kSlots + 1> buffered_op_{};
  std::array<std::uint8_t, kSlots + 1> buffered_code_{};  // its operation code, for a stop's words
  // The ledger: executions of each slot since its last decode, and the
  // data-dependent time it has charged; `folded_` keeps what earlier decodes
  // of the slots charged.
  std::array<std::uint64_t, kSlots + 1> executions_{};
  std::array<Nanoseconds, kSlots + 1> extra_time_{};
  // What a slot has charged, split for the breakdown. Folded entries keep the
  // split as it was under the decode and the profile that charged it.
  struct Folded {
    std::uint32_t slot;
    std::uint8_t time_class;
    std::uint64_t executions;
    Nanoseconds class_time;  // the orders' own time, fetch excluded
    Nanoseconds fetch_time;
    std::uint64_t fetches;
  };
  static Folded share_of(std::uint32_t slot, const Slot& decoded, std::uint64_t executions, Nanoseconds extra,
                         Nanoseconds fetch);
  static void add_share(Breakdown& b, const Folded& f);
  // What earlier decodes charged, summed as the breakdown sums it: bounded (a
  // total per time class and per slot), however often the program rewrites
  // its orders.
  Breakdown folded_;
  std::vector<BitError> pending_errors_;
  // The order loop's dispatch: what runs each operation and each slot (a
  // label's address in the loop, or a handler's number under switch
  // dispatch). Filled as each run starts; kept up to date by the fast loop.
  std::array<std::uintptr_t, 256> handle_of_op_{};
  std::array<std::uintptr_t, kSlots + 1> handles_{};
  std::uint64_t budget_end_ = 0;  // the order count at which the loop's current budget runs out
  bool resume_past_breakpoint_ = false;
};

}  // namespace maniac
