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

namespace monitor {
class History;
}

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

// A flag for each slot and the stop past the last: what the debugger uses of
// std::bitset, a byte a flag so the instrumented loop tests one in one
// instruction (a hook may set them while the loop runs).
class SlotFlags {
 public:
  bool test(std::uint32_t s) const { return flags_[s] != 0; }
  void set(std::uint32_t s, bool on = true) {
    set_ += static_cast<int>(on) - static_cast<int>(flags_[s]);
    flags_[s] = on;
  }
  void reset() {
    flags_.fill(0);
    set_ = 0;
  }
  bool any() const { return set_ != 0; }

 private:
  std::array<std::uint8_t, kSlots + 1> flags_{};
  int set_ = 0;  // how many are set
};

// What a debugger attaches. Any of it switches the run to the instrumented loop.
struct Instruments {
  SlotFlags breakpoints;
  std::bitset<kMemoryWords> watch_reads, watch_writes;
  // Called before each order in words hook_first_word..hook_last_word (first
  // <= last; kMemoryWords: control past the last word), with the slot about
  // to execute.
  std::function<void(std::uint32_t slot)> before_order;
  std::uint32_t hook_first_word = 0, hook_last_word = kMemoryWords;
  // The last orders run, with A, R and the clock before each: recorded by the
  // loop itself before each order, a hook's call saved.
  monitor::History* history = nullptr;
  // Called on every operand access (fetches are not operand accesses).
  std::function<void(std::uint32_t address, bool write)> on_access;
  bool record_jumps = false;  // keep the last 64 jump sources
  bool active() const {
    return breakpoints.any() || watch_reads.any() || watch_writes.any() || before_order || on_access || record_jumps ||
           history != nullptr;
  }
};

// The time an order costs before anything data-dependent: the one formula.
Nanoseconds order_time(const Profile& p, Op op, std::uint32_t address);

// What the class times do not split by themselves: the data-dependent
// amounts the profile's per-unit constants were charged for, counted as the
// orders run (emulator/sensitivity.hpp reads them).
// (A shift's places are not counted: the shift class's time gives them.)
struct Usage {
  std::uint64_t one_bits = 0;       // 1 bits among the 39 low bits of |R|, over the multiplies counted
  std::uint64_t printer_chars = 0;  // characters printed other than new lines (a PRW prints 14)
  std::uint64_t printer_lines = 0;  // new lines
  std::uint64_t drum_words = 0;     // words moved to or from the drum
  Nanoseconds drum_wait = 0;        // waiting for a transfer's first word (depends on the clock)
  // Whether every multiply counted its one bits (a profile with a time per
  // bit, or Machine::count_multiplier_bits): set in breakdown().
  bool one_bits_counted = false;
  bool operator==(const Usage&) const = default;
};
Usage operator-(const Usage& a, const Usage& b);

// Time and orders by class and by slot, for the breakdown.
struct Breakdown {
  Usage usage;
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

  Stop run(const RunLimits& limits);  // fast loop (with read-around if on) unless instruments need the other
  // Whether run() takes the instrumented loop: only when something is
  // attached (read-around has a fenced loop of its own; a profile with an
  // order of no time, which no fence bounds, takes the instrumented loop for it).
  bool needs_instrumented_loop() const { return instruments.active(); }
  Stop step(std::uint64_t orders = 1);

  // Stop cells: a run stops before executing the slot exactly as at a
  // breakpoint (StopReason::Breakpoint, the slot, nothing charged or counted;
  // a run started there runs it), but in the fast loop: the slot's cell
  // takes a stop handler, so no run is instrumented for it. For a program's
  // own pauses (a cycle's end); the monitor's breakpoints stay instruments.
  void stop_at(std::uint32_t slot);
  void clear_stop(std::uint32_t slot);
  void clear_stops();
  bool stops_at(std::uint32_t slot) const { return stop_at_.test(slot); }

  // --- state (public so the monitor, state files and tests can read it) ---
  Word a = 0;                 // accumulator
  Word r = 0;                 // arithmetic register (multiplier-quotient)
  std::uint32_t control = 0;  // slot of the next order
  bool overflow = false;      // set by any order that left the word; cleared by the user
  std::uint64_t overflows = 0;
  bool stop_on_overflow = false;
  Nanoseconds clock = 0;
  std::uint64_t orders = 0;   // orders executed
  Usage usage;                // what the per-unit constants were charged for
  // Count the multiplier's one bits under a profile that does not charge for
  // them (for the sensitivity of multiply_per_one_bit): a popcount a multiply.
  bool count_multiplier_bits = false;
  // Memory first of the arrays, within the object's first 128 bytes: the
  // loop reaches a word as this + 8 x + a one-byte displacement. Put after a
  // 16 KB array (overflows_at was, in 1cd4362), GCC allocated the fast loop's
  // registers otherwise and it ran 0.21 host instructions an order more
  // (callgrind; docs/performance.md).
  std::array<Word, kMemoryWords> memory{};
  // The overflows by the slot of the order whose result left the word, so a
  // program that relies on the adder's wrap can tell its wraps from a real
  // overflow. Counted since the load or reset (kept in a saved state).
  std::array<std::uint64_t, kSlots + 1> overflows_at{};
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
  // The order that runs when control reaches `slot`: the one in memory, but for
  // a right order whose left order has just rewritten their word, the old right
  // order, fetched with its pair before the store (the order buffer). What a
  // trace or the history shows, so it shows what runs.
  Order order_to_run(std::uint32_t slot) const;
  Word word_to_run(std::uint32_t slot) const;  // slot's word with that order in its half (past memory: 0)
  Order order_run(std::uint32_t slot) const;   // the order that ran at slot (a buffered right order as it was fetched)

  bool operator==(const Machine& other) const;  // architectural state, clock and ledger

 private:
  friend struct StateCodec;

  struct Slot {
    Nanoseconds cost;       // fetch included for a left order; 64 bits so the loop adds it to the clock from memory
    std::uint16_t address;
    std::uint8_t op;        // an Op, or one of the k* pseudo-operations below
    std::uint8_t time_class;
    std::uint16_t readdress_below = 0;  // readdress_below_ of the operation: kept here, where the loop reads the slot
    std::uint16_t number = 0;           // the slot's own: 2 * word + half (the loop's control register is its cell)
  };
  // What the order loop reads for a slot, together: a 32-byte cell, so the
  // loop's control register is a pointer to it and an ordinary order touches
  // one cache line (handle first: the dispatch is `jmp *(cell)`).
  struct alignas(32) Cell {
    std::uintptr_t handle;     // what runs the slot (a label's address, or a handler's number)
    Slot slot;
    std::uint64_t executions;  // since the slot's last decode: the ledger
  };
  static_assert(sizeof(Cell) == 32, "two cells to a cache line");
  static constexpr std::uint8_t kStale = 255;        // decode again before executing
  static constexpr std::uint8_t kBuffered = 254;     // the right order of the word being executed was overwritten by its left order
  static constexpr std::uint8_t kIllegal = 253;
  static constexpr std::uint8_t kBadAddress = 252;
  static constexpr std::uint8_t kRanOff = 251;       // control past word 1023

  // The three instantiations of the order loop (order_loop.cpp): fenced
  // (limits looked at only when the clock passes a fence), counted (a
  // countdown per order, for the last orders before a limit), instrumented.
  // Fenced with read-around accounting (FencedReadAround) is a fourth; its
  // last orders before a limit run in the instrumented loop.
  enum class Loop : std::uint8_t { Fenced, Counted, Instrumented, FencedReadAround };
  template <Loop kLoop>
  Stop execute(const RunLimits& limits);
  std::uint64_t executed() const;  // the executions in the ledger's cells, summed
  // Decoding a slot: inline, since every store into code is paid for by a
  // decode when the order next runs. Codes outside the order code and printer
  // characters take decode_elsewhere.
  Slot decode(std::uint32_t slot) const;  // emulator/slot_decoding.hpp
  Slot decode_elsewhere(std::uint32_t slot, Order o) const;
  // What decoding needs of each operation code under the profile (set_profile
  // fills it): order_time(op, address) = time + per_address * address.
  static constexpr std::uint8_t kPlain = 0, kMemoryOperand = 1, kElsewhere = 2;
  struct Decoding {
    std::uint32_t time;
    std::uint32_t per_address;  // a shift's time per place
    std::uint8_t time_class;
    std::uint8_t check;
  };
  std::array<Decoding, 256> decoding_{};
  // What a new address in a decoded slot holding each operation needs: below
  // this bound, nothing but the address (the order's time does not depend on
  // it; an operand or a jump target must be in memory: 1,024; otherwise
  // 4,096, any); at or past it, for a shift (time per place) a new time, for
  // anything else a decode. Pseudo-operations: 0.
  std::array<std::uint16_t, 256> readdress_below_{};
  // A word was written. Its orders are decoded again when next executed. The
  // right order of the word being executed is already in the control register
  // (IAS-family machines fetched both orders at once), so when the left order
  // rewrites its own word, the old right order still runs this once.
  // `executing`: the slot running (kSlots: none). Called before the word
  // changes, so a buffered order's operation code (which a stop names) is still
  // there to keep. Inline: every store runs it.
  void invalidate(std::uint32_t address, std::uint32_t executing);
  static void make_stale(Slot& slot);
  // Word w about to be stored over word x, which may hold decoded code,
  // while the order in cell `executing` runs: true if both slots take w's
  // orders in place, holding the same operations as now (the word's
  // operation fields do not change) and each given its new address as a
  // decode would give it (readdress), or stale already; false: they must be
  // decoded again (invalidate). Only for a word that has run as code and is
  // not the one executing: a data word's slots (decoded at the load, never
  // run) go stale at its first store, so later stores into it are one test.
  // Out of line: inlined, it costs the order loop its registers (measured).
  [[gnu::noinline]] bool stored_in_place(std::uint32_t x, Word w, const Cell* executing);
  // Slot s, decoded, takes a new address as a decode would set it: the
  // address alone, or for a shift the address and its new time. False: it
  // must be decoded again (the order's decode may change: a jump or operand
  // out of memory, a stop).
  bool readdress(std::uint32_t s, std::uint32_t address);
  // Past the slot's bound: a shift takes its new count and time; anything else must be decoded again.
  bool readdress_timed(std::uint32_t s, std::uint32_t address);
  // Slot s's time becomes `cost`, its class staying: what its executions
  // charged under the old time is kept as its extra time (the ledger's time
  // of a slot is executions * cost + extra), so nothing is folded. Not for a
  // jump, whose extra time is its fetches of right-hand targets.
  void retime(std::uint32_t s, Nanoseconds cost);
  void fold(std::uint32_t slot);  // move a slot's counts into the ledger before its class changes
  bool operand_access(std::uint32_t address, bool write, Stop& stop);
  // The stop, explained from the state it left (drum_transfer: an address stop of a drum order).
  Stop stop_detail(StopReason reason, std::uint32_t slot, bool drum_transfer) const;
  unsigned code_run(std::uint32_t slot) const;
  bool apply_read_around(std::uint32_t address, Stop& stop);
  // The fenced loop's access that its cheap path did not take (its clock never goes back in a run).
  bool read_around_exact(std::uint32_t address, Stop& stop);
  bool read_around_done(const std::optional<SpotFailure>& failure, Stop& stop);  // bit errors applied, the failure reported

  Profile profile_;
  std::array<Cell, kSlots + 1> cells_{};  // every slot, and the stop past the last
  // Whether a word may have a decoded slot: 0 means both are stale, so a store
  // into a data word is one test (set with every decode, cleared by invalidate).
  std::array<std::uint8_t, kMemoryWords> decoded_{};
  std::array<std::uint8_t, kSlots + 1> buffered_op_{};
  std::array<std::uint8_t, kSlots + 1> buffered_code_{};  // its operation code, for a stop's words
  // The ledger: each cell's executions since its slot's last decode, and the
  // data-dependent time each slot has charged; `folded_` keeps what earlier
  // decodes of the slots charged.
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
  // The order loop's dispatch: what runs each operation (a label's address
  // in the loop, or a handler's number under switch dispatch). Filled as each
  // run starts, with the cells' handles, which the loops keep up to date.
  std::array<std::uintptr_t, 256> handle_of_op_{};
  std::uint64_t budget_end_ = 0;  // the order count at which the loop's current budget runs out
  // The fenced loop's fence (order_loop.cpp): the clock past which it looks
  // at the limits (the least of the order limit's, the time limit's and the
  // interrupt's); the orders done are orders_before and the cells'
  // executions since its start (executed_before), with those a decode folded
  // away (refolded).
  struct Fence {
    Nanoseconds clock, order_clock, time_clock;
    std::uint64_t orders_before, executed_before, refolded;
    Nanoseconds shortest;  // the least time an order that runs on takes
  } fence_{};
  bool resume_past_breakpoint_ = false;
  // Stop cells (stop_at): the flags and the slots, and the stop handler (set as each run starts).
  SlotFlags stop_at_;
  std::vector<std::uint32_t> stop_slots_;
  // The read-around fenced loop's fetch of each slot's word, set when the run
  // starts: the word of a left order; of a right order with kRightFetch (its
  // word is fetched only when a jump goes to it); kNoFetch for a stop cell
  // (which fetches when the run resumes there) and past the last word.
  static constexpr std::uint16_t kRightFetch = 0x8000, kNoFetch = 0xffff;
  std::array<std::uint16_t, kSlots + 1> fetch_word_{};
  std::uintptr_t stop_handle_ = 0;
  const Cell* resume_cell_ = nullptr;  // the cell a run started at, until it has run: a stop cell there runs its order
  bool fetch_carried_ = false;  // the read-around fenced loop left the next order's fetch to the instrumented loop
};

}  // namespace maniac
