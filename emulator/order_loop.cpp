// The order loop: one body of code for every order, compiled three times.
//
// - Fenced (the fast loop): nothing but the order's work, its time, its
//   execution count and the jump to the next; the limits are looked at only
//   when the clock has passed a fence, tested at taken jumps and after orders
//   of unbounded time (and every shift). Between two such tests control only moves forward, so
//   at most 2,048 orders run; every order that runs takes at least the
//   profile's shortest order time, so the orders done are bounded by the
//   time spent. The fence is set from both so that no limit can be reached
//   before the clock passes it; there the orders done are counted exactly
//   (the cells' executions) and the fence set again, until the limits are
//   too near.
// - Counted: a countdown per order, for those last orders before a limit
//   (and for a profile with an order of no time, where no fence holds).
// - Instrumented (breakpoints, watchpoints, hooks, the history, read-around):
//   the same bodies with a budget of one order, so it stops to look after
//   every order.
//
// Dispatch: each slot's handler is looked up once, when the run starts or the
// slot changes, and kept in the slot's cell; the loop's control register is a
// pointer to the cell, and an order ends by jumping straight to the next
// cell's handler (GCC's computed goto, &&label). Build with
// -DMANIAC_SWITCH_DISPATCH=1 for the same bodies under a switch, the
// comparison recorded in docs/performance.md.
//
// The counted budget: an order limit and a time limit become one count of
// orders, with a safe bound on what an ordinary order can charge (its time, a
// fetch, the multiply's per-one-bit time). Orders that may charge more (drum,
// tape, printer, a long shift) end by checking the limits exactly; so does
// every order once the count runs out, which is how a limit stops on the
// exact order.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstddef>
#include <limits>

#include "emulator/charset.hpp"
#include "emulator/machine.hpp"
#include "emulator/monitor_history.hpp"
#include "emulator/files/text_lines.hpp"
#include "emulator/slot_decoding.hpp"

#ifndef MANIAC_SWITCH_DISPATCH
#define MANIAC_SWITCH_DISPATCH 0
#endif

namespace maniac {

namespace {

// What runs a slot: the 27 orders (numbered as their operation codes), a
// multiply that charges its per-one-bit time, and the decoder's pseudo-orders.
enum Handler : std::uint8_t {
  hHalt, hLoad, hLoadNeg, hLoadAbs, hLoadNegAbs, hAdd, hSub, hAddAbs, hSubAbs, hLoadR, hRToA, hMul, hDiv,
  hJumpLeft, hJumpRight, hJumpPlusLeft, hJumpPlusRight, hStore, hStoreAddrLeft, hStoreAddrRight,
  hShiftLeft, hShiftRight, hDrumRead, hDrumWrite, hTapeRead, hPrintWord, hPrintChar,
  hMulByBits, hMulTruncate, hStoreAddrLeftPC, hShiftLeftIntoR, hStale, hBuffered, hIllegal, hBadAddress, hRanOff, hStopAt,
  kHandlerCount
};
static_assert(hPrintChar == kOpCount - 1, "the orders' handlers are numbered as their codes");

// The multiplier's digits a sign-and-magnitude multiplier would step through:
// the 39 low bits of |R| (R = -1 gives none).
constexpr std::uint64_t one_bits_of(Word r) {
  return static_cast<std::uint64_t>(r < 0 ? -r : r) & ((std::uint64_t{1} << kFractionBits) - 1);
}

// The most an ordinary order (any but drum, tape, printer, halt and a shift
// longer than this) adds to the clock: its time, the fetch of its pair, and
// either a jump's fetch of a right-half target or the multiply's 39 one bits.
Nanoseconds ordinary_order_bound(const Profile& p) {
  const Nanoseconds longest = std::max({p.add_type, p.multiply + kFractionBits * p.multiply_per_one_bit, p.divide,
                                        p.transfer + p.fetch, p.store, p.address_store});
  return std::max<Nanoseconds>(longest + p.fetch, 1);
}

// The least an order that may run on adds to the clock: the shortest order
// time (a right-hand order pays no fetch; a halt stops, so it is not one).
// Zero means no fence can bound the orders by the time.
Nanoseconds shortest_order(const Profile& p) {
  Nanoseconds least = std::numeric_limits<Nanoseconds>::max();
  for (const auto& o : kOrders)
    if (o.time_class != TimeClass::Halt) least = std::min(least, order_time(p, o.op, 0));
  return least;
}

// Orders between two looks at the fence, at most: control only moves forward
// between them (a taken jump looks), through the 2,048 slots.
constexpr std::uint64_t kStraightRun = kSlots;
constexpr Nanoseconds kNever = std::numeric_limits<Nanoseconds>::max();

Nanoseconds saturated_sum(Nanoseconds t, std::uint64_t n, Nanoseconds each) {
  Nanoseconds span = 0;
  if (n > static_cast<std::uint64_t>(kNever) || __builtin_mul_overflow(static_cast<Nanoseconds>(n), each, &span) ||
      __builtin_add_overflow(t, span, &span))
    return kNever;
  return span;
}

// The clock time below which the order limit cannot be reached before the
// next look at the fence, with `done` orders done at clock t: each order
// takes at least `shortest`, so below it fewer than the orders left less a
// straight run are done. At or below t: too near.
Nanoseconds order_fence(std::uint64_t done, std::uint64_t order_limit, Nanoseconds t, Nanoseconds shortest) {
  if (order_limit == std::numeric_limits<std::uint64_t>::max()) return kNever;
  if (order_limit - done <= kStraightRun + 1) return t;
  return saturated_sum(t, order_limit - done - kStraightRun - 1, shortest);
}

// The same for the time limit: less what a straight run of ordinary orders can charge.
Nanoseconds time_fence(Nanoseconds time_limit, Nanoseconds bound) {
  if (time_limit == kNever) return kNever;
  return time_limit - std::min<Nanoseconds>(time_limit, static_cast<Nanoseconds>(kStraightRun + 1) * bound);
}

// How far the fenced loop runs at most before it looks for an interrupt
// (Ctrl-C): 2^22 of its longest ordinary orders, some milliseconds of host time.
constexpr std::uint64_t kInterruptSpan = std::uint64_t{1} << 22;

}  // namespace

std::uint64_t Machine::executed() const {
  std::uint64_t n = 0;
  for (const Cell& c : cells_) n += c.executions;
  return n;
}

// Out of line (noinline in machine.hpp): a store into a word that holds orders is rare, and the loop
// stays small without it. Here, not in slot_decoding.hpp: only the loop calls it.
bool Machine::stored_in_place(std::uint32_t x, Word w, const Cell* executing) {
  constexpr std::uint64_t kOperations = (std::uint64_t{0xff} << (kOrderBits + kAddressBits)) | (std::uint64_t{0xff} << kAddressBits);
  Cell* const left = &cells_[2 * std::size_t{x}];
  Cell* const right = left + 1;
  const std::uint64_t b = bits(w);
  if (((bits(memory[x]) ^ b) & kOperations) != 0 || (left->executions | right->executions) == 0 ||
      static_cast<std::size_t>(executing - left) < 2)
    return false;
  const auto left_address = static_cast<std::uint32_t>(b >> kOrderBits) & kAddressMask;
  const auto right_address = static_cast<std::uint32_t>(b) & kAddressMask;
  if (left_address < left->slot.readdress_below && right_address < right->slot.readdress_below) {  // the usual case
    left->slot.address = static_cast<std::uint16_t>(left_address);
    right->slot.address = static_cast<std::uint16_t>(right_address);
    return true;
  }
  if (left->slot.op != kStale && !readdress(2 * x, left_address)) return false;
  if (right->slot.op != kStale && !readdress(2 * x + 1, right_address)) return false;
  decoded_[x] = left->slot.op != kStale || right->slot.op != kStale;
  return true;
}

Stop Machine::run(const RunLimits& limits) {
  resume_past_breakpoint_ = true;
  resume_cell_ = &cells_[control];
  const bool reading_around = read_around.policy() != ReadAroundPolicy::Off;
  if (reading_around) read_around.clock_at(clock);  // the loop's cheap path takes the clock as never going back
  if (needs_instrumented_loop() || (reading_around && shortest_order(profile_) == 0)) return execute<Loop::Instrumented>(limits);
  const std::uint64_t end_orders = limits.max_orders ? orders + limits.max_orders : 0;
  const Nanoseconds end_time = limits.max_time ? clock + limits.max_time : 0;
  // The fenced loop runs until it stops or a limit comes too near for its
  // fence; the counted loop runs the last orders to the limit (with
  // read-around, the instrumented loop does: some thousands of orders).
  if (shortest_order(profile_) > 0) {
    Stop stop = reading_around ? execute<Loop::FencedReadAround>(limits) : execute<Loop::Fenced>(limits);
    if (reading_around) read_around.clock_at(clock);
    if (stop.reason != StopReason::None) return stop;
  }
  if (reading_around) {
    resume_past_breakpoint_ = resume_cell_ == &cells_[control];  // a stop cell not yet run past stops the tail
    return execute<Loop::Instrumented>({end_orders ? end_orders - orders : 0, end_time ? end_time - clock : 0});
  }
  // The counted loop checks only its budget, so it runs in chunks and an
  // interrupt is seen between them: a few milliseconds of host time.
  constexpr std::uint64_t kChunk = std::uint64_t{1} << 22;
  for (;;) {
    std::uint64_t chunk = kChunk;
    if (end_orders) chunk = std::min(chunk, end_orders - orders);
    const Stop stop = execute<Loop::Counted>({chunk, end_time ? end_time - clock : 0});
    if (stop.reason != StopReason::OrderLimit || (end_orders && orders >= end_orders)) return stop;
    if (end_time && clock >= end_time) return {StopReason::TimeLimit, control, {}};
    if (interrupt) {
      interrupt = false;
      return {StopReason::Interrupted, control, {}};
    }
  }
}

Stop Machine::step(std::uint64_t n) {
  resume_past_breakpoint_ = true;
  resume_cell_ = &cells_[control];
  return execute<Loop::Instrumented>({n, 0});
}

// DISPATCH(handle): run the handler; NEXT(): the order is done, on to the
// next cell; NEXT_TAKEN(): a jump was taken (the fenced loop looks at its
// fence); NEXT_CHECKED(): after an order whose time has no fixed bound.
#if MANIAC_SWITCH_DISPATCH
#define ORDER(h) case h:
#define DISPATCH(h) do { selected = static_cast<std::uint8_t>(h); goto dispatch; } while (0)
#else
#define ORDER(h) h##_at:
#define DISPATCH(h) goto *reinterpret_cast<const void*>(h)
#endif
// (The empty asm makes the compiler take the new cell as it is, so the
// dispatch is one jump through it, not a copy of the old pointer and a jump
// through that at an offset: an instruction an order, measured.)
// The read-around fenced loop accounts for the fetch of the next order's word
// (a left order's, or any a jump went to) before it runs, as the instrumented
// loop does before each order: not for a stop cell, which does it when the run
// resumes there; and stops once an order whose access failed is done (LATE).
#define NEXT() do { \
    if constexpr (!kFenced) { if (--left == 0) goto settle; } \
    if constexpr (kReadAround) { LATE(); FETCH_LEFT(); } \
    asm("" : "+r"(cell)); \
    DISPATCH(cell->handle); \
  } while (0)
#define NEXT_TAKEN() do { \
    if constexpr (kReadAround) { \
      LATE(); \
      if (t >= fence_.clock) { fetch_due = true; goto leave; } \
      FETCH(); \
      asm("" : "+r"(cell)); \
      DISPATCH(cell->handle); \
    } \
    if constexpr (kFenced) { if (t >= fence_.clock) goto leave; } \
    NEXT(); \
  } while (0)
#define NEXT_CHECKED() do { \
    if constexpr (kFenced) { \
      if constexpr (kReadAround) { \
        LATE(); \
        if (t >= fence_.clock) { fetch_due = cell->slot.number % 2 == 0; goto leave; } \
        FETCH_LEFT(); \
      } \
      if (t >= fence_.clock) goto leave; \
      DISPATCH(cell->handle); \
    } else { --left; goto settle; } \
  } while (0)

// Labels as values and computed goto are GNU C++ (GCC and Clang).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"

// Register discipline: A, R, the clock, the control register (a cell
// pointer) and the budget live in locals (host registers) only while no call
// is made; an order that calls out (a decode that folds, the printer) first
// puts them back in the members and takes them up again after, so the
// compiler need not keep them in memory for the whole loop.
template <Machine::Loop kLoop>
Stop Machine::execute(const RunLimits& limits) {
  constexpr bool kInstrumented = kLoop == Loop::Instrumented;
  constexpr bool kReadAround = kLoop == Loop::FencedReadAround;  // the fenced loop with read-around accounting
  constexpr bool kFenced = kLoop == Loop::Fenced || kReadAround;
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Winvalid-offsetof"  // Machine is not standard-layout; GCC and Clang give the offset all the same
  [[maybe_unused]] constexpr std::size_t kCellsOffset = offsetof(Machine, cells_);  // for CELL_AT
  static_assert(offsetof(Machine, memory) < 128, "memory within a one-byte displacement of this (machine.hpp says why)");
#pragma GCC diagnostic pop
#if MANIAC_SWITCH_DISPATCH
  const auto handle = [](std::uint8_t h) { return std::uintptr_t{h}; };
  std::uint8_t selected = 0;
#else
  static const void* const kLabels[kHandlerCount] = {
      &&hHalt_at, &&hLoad_at, &&hLoadNeg_at, &&hLoadAbs_at, &&hLoadNegAbs_at, &&hAdd_at, &&hSub_at, &&hAddAbs_at,
      &&hSubAbs_at, &&hLoadR_at, &&hRToA_at, &&hMul_at, &&hDiv_at, &&hJumpLeft_at, &&hJumpRight_at,
      &&hJumpPlusLeft_at, &&hJumpPlusRight_at, &&hStore_at, &&hStoreAddrLeft_at, &&hStoreAddrRight_at,
      &&hShiftLeft_at, &&hShiftRight_at, &&hDrumRead_at, &&hDrumWrite_at, &&hTapeRead_at, &&hPrintWord_at,
      &&hPrintChar_at, &&hMulByBits_at, &&hMulTruncate_at, &&hStoreAddrLeftPC_at, &&hShiftLeftIntoR_at, &&hStale_at, &&hBuffered_at,
      &&hIllegal_at, &&hBadAddress_at, &&hRanOff_at, &&hStopAt_at};
  const auto handle = [](std::uint8_t h) { return reinterpret_cast<std::uintptr_t>(kLabels[h]); };
#endif
  const std::uint64_t order_limit =
      limits.max_orders ? orders + limits.max_orders : std::numeric_limits<std::uint64_t>::max();
  const Nanoseconds time_limit = limits.max_time ? clock + limits.max_time : std::numeric_limits<Nanoseconds>::max();
  const Nanoseconds bound = ordinary_order_bound(profile_);
  const Nanoseconds fetch = profile_.fetch;

  // What runs each operation (the multiply's variant by the profile), and each
  // slot. Members, not locals, so the loop reaches them from `this` and keeps
  // its registers for the machine's.
  handle_of_op_.fill(handle(hIllegal));
  for (int op = 0; op < kOpCount; ++op) handle_of_op_[op] = handle(static_cast<std::uint8_t>(op));
  if (profile_.semantics.multiply == arith::Rounding::Truncate) handle_of_op_[static_cast<int>(Op::Mul)] = handle(hMulTruncate);
  if (profile_.multiply_per_one_bit != 0 || count_multiplier_bits) handle_of_op_[static_cast<int>(Op::Mul)] = handle(hMulByBits);
  // The profile's [semantics]: Planning and Coding's order 18, and its shift codes.
  if (profile_.semantics.address_store == AddressSource::PlanningAndCoding)
    handle_of_op_[static_cast<int>(Op::StoreAddrLeft)] = handle(hStoreAddrLeftPC);
  if (profile_.semantics.shifts == ShiftCodes::RightIs20) {
    handle_of_op_[static_cast<int>(Op::ShiftLeft)] = handle(hShiftRight);
    handle_of_op_[static_cast<int>(Op::ShiftRight)] = handle(hShiftLeftIntoR);
  }
  handle_of_op_[kStale] = handle(hStale);
  handle_of_op_[kBuffered] = handle(hBuffered);
  handle_of_op_[kIllegal] = handle(hIllegal);
  handle_of_op_[kBadAddress] = handle(hBadAddress);
  handle_of_op_[kRanOff] = handle(hRanOff);
  for (Cell& c : cells_) c.handle = handle_of_op_[c.slot.op];
  // A stop cell keeps its stop handler over every decode (SET_HANDLE); the
  // handler runs the slot's own when the run resumes there.
  stop_handle_ = handle(hStopAt);
  for (const std::uint32_t s : stop_slots_) cells_[s].handle = stop_handle_;
  if constexpr (kLoop == Loop::FencedReadAround) {
    for (std::uint32_t s = 0; s < kSlots; ++s) fetch_word_[s] = static_cast<std::uint16_t>(s / 2 | (s % 2 == 0 ? 0 : kRightFetch));
    fetch_word_[kSlots] = kNoFetch;
    for (const std::uint32_t s : stop_slots_) fetch_word_[s] = kNoFetch;
  }

  // A, the clock and the control register in named host registers: left to
  // itself, GCC keeps A and the clock in stack slots in this large function
  // (measured: docs/performance.md). Callee-saved, so calls keep them.
#if defined(__x86_64__)
#define HOST_REGISTER(declaration, name) register declaration asm(name)
#else
#define HOST_REGISTER(declaration, name) declaration
#endif
  HOST_REGISTER(Word A, "r14") = a;
  Word R = r;
  HOST_REGISTER(Cell* cell, "r12") = &cells_[control];  // the control register
  HOST_REGISTER(Nanoseconds t, "r13") = clock;
#undef HOST_REGISTER
  // Counted and instrumented: `left` counts the budget down; orders done =
  // budget_end_ - left. Fenced: see Fence (members, like the tables: the
  // loop's registers are for the machine's).
  std::uint64_t left = 0;
  budget_end_ = orders;
  if constexpr (kFenced) fence_ = {0, 0, 0, orders, executed(), 0, shortest_order(profile_)};
  StopReason reason = StopReason::None;
  std::uint32_t stop_slot = 0;
  Stop late;  // a watchpoint or read-around stop, taken once the order is done
  // A run that resumes at a right order goes on with the word already fetched,
  // exactly as if it had never stopped; a left order always fetches.
  bool fetch_pending = kInstrumented && fetch_carried_;  // a fetch the read-around fenced loop left to this one
  fetch_carried_ = false;
  bool fetch_due = false;  // read-around fenced loop: the next cell's fetch, not yet accounted when it left to look at its fence
  bool drum_reading = false;
  bool drum_stop = false;  // an address stop of a drum transfer, not of its address field
  // Whether operand accesses are looked at: a hook, a watchpoint or read-around
  // (what is attached when the run starts holds for the run).
  const bool watching = kInstrumented && (instruments.on_access || instruments.watch_reads.any() ||
                                          instruments.watch_writes.any() || read_around.policy() != ReadAroundPolicy::Off);
  const bool reading_around = kInstrumented && read_around.policy() != ReadAroundPolicy::Off;
  // The hook's words as one unsigned test: pc / 2 - first <= last - first.
  const std::uint32_t hook_first = instruments.hook_first_word;
  const std::uint32_t hook_span = instruments.hook_last_word - hook_first;
  monitor::History* const history = kInstrumented ? instruments.history : nullptr;

  // The loop's steps, as macros: a lambda capturing these locals by reference
  // would keep them in memory.
#define PC() std::uint32_t{cell->slot.number}  // the slot
#define DONE() (kFenced ? fence_.orders_before + (executed() + fence_.refolded - fence_.executed_before) : budget_end_ - left)
#define SYNC() do { \
    a = A; \
    r = R; \
    control = PC(); \
    clock = t; \
    if constexpr (!kFenced) orders = budget_end_ - left; \
  } while (0)
#define SAVE() do { SYNC(); asm volatile("" ::: "memory"); } while (0)  // before a call
#define RESTORE() do { asm volatile("" ::: "memory"); A = a; R = r; cell = &cells_[control]; t = clock; left = budget_end_ - orders; } while (0)
  // The instrumented loop keeps the members current for the hooks.
#define ACCESS(address, write) do { \
    if constexpr (kInstrumented) { if (watching) { SYNC(); if (operand_access((address), (write), late)) late.slot = PC(); } } \
    if constexpr (kReadAround) READ_AROUND(address); \
  } while (0)
  // The read-around fenced loop's access: the model's cheap path inline; the
  // rest (a failure, bit errors) as the instrumented loop makes it.
#define READ_AROUND(address) do { \
    const std::uint32_t ra_ = (address); \
    if (!read_around.access_quick(ra_, t) && !read_around.advance(ra_, t)) [[unlikely]] { \
      SAVE(); \
      if (read_around_exact(ra_, late)) late.slot = PC(); \
      RESTORE(); \
    } \
  } while (0)
  // The fetch of the word of the order about to run (not past the last word, not a stop cell's before it runs).
#define FETCH() do { \
    const std::uint32_t w_ = fetch_word_[cell->slot.number]; \
    if (w_ != kNoFetch) READ_AROUND(w_ & ~std::uint32_t{kRightFetch}); \
  } while (0)
  // The same after an order that went on to the next slot: only a left order's word.
#define FETCH_LEFT() do { \
    const std::uint32_t w_ = fetch_word_[cell->slot.number]; \
    if (w_ < kMemoryWords) READ_AROUND(w_); \
  } while (0)
  // An order done after a read-around stop: the run stops (the instrumented loop's settle).
#define LATE() do { if (late.reason != StopReason::None) [[unlikely]] goto stopped; } while (0)
#define NOTE_OVERFLOW() (overflow = true, ++overflows, ++overflows_at[PC()], stop_on_overflow)
  // Charge the order's time before it runs: drum and device waits start after it.
#define CHARGE() do { t += cell->slot.cost; ++cell->executions; } while (0)
#define CHARGE_EXTRA(extra) do { const Nanoseconds e_ = (extra); t += e_; extra_time_[PC()] += e_; } while (0)
  // (The target cell from `this` each time, opaque to the compiler, which
  // would otherwise keep the cells' address in a stack slot: measured. On
  // x86-64 one lea from `this`, the slot's offset and the cells' offset: a
  // copy of `this` made opaque by an empty asm cost a move a taken jump.)
#if defined(__x86_64__)
#define CELL_AT(target) \
    asm("lea %c2(%1,%3), %0" : "=r"(cell) : "r"(this), "i"(kCellsOffset), "r"(std::size_t{(target)} * sizeof(Cell)))
#else
#define CELL_AT(target) do { Machine* self_ = this; asm("" : "+r"(self_)); cell = &self_->cells_[(target)]; } while (0)
#endif
#define JUMP(target) do { \
    if constexpr (kInstrumented) { if (instruments.record_jumps) jump_sources[jump_count++ % jump_sources.size()] = PC(); fetch_pending = true; } \
    CELL_AT(target); \
  } while (0)
  // A slot's handler, unless it is a stop cell (only on the paths where a slot is decoded again).
#define SET_HANDLE(s, h) do { const std::uint32_t hs_ = (s); cells_[hs_].handle = stop_at_.test(hs_) ? stop_handle_ : (h); } while (0)
  // A store into word x, made before the word changes: its orders are decoded again when next executed
  // (nothing to do for a word stored into before and not executed since: data).
#define STORED(x) do { \
    const std::uint32_t w_ = (x); \
    if (decoded_[w_]) { \
      invalidate(w_, PC()); \
      SET_HANDLE(2 * w_, handle_of_op_[kStale]); \
      SET_HANDLE(2 * w_ + 1, handle_of_op_[cells_[2 * w_ + 1].slot.op]); \
    } \
  } while (0)
  // An address-modify order put `address` in one address field of word x: the
  // other order is as it was. The changed one takes its new address (and a
  // shift its new time) here, as a decode would (readdress); otherwise (a
  // decode that may change: a jump or operand out of memory, a stop; a right
  // order already fetched with its left one) it is decoded again when it next
  // runs.
#define ADDRESS_STORED(x, half, address) do { \
    const std::uint32_t word_ = (x); \
    const std::uint32_t address_ = (address); \
    Cell* const changed_ = &cells_[2 * std::size_t{word_} + (half)]; \
    if ((half) == 1 && PC() == 2 * word_) { \
      STORED(word_); \
    } else if (address_ < changed_->slot.readdress_below) { /* the usual case, inline: readdress's first test */ \
      changed_->slot.address = static_cast<std::uint16_t>(address_); \
    } else if (!readdress_timed(2 * word_ + (half), address_) && changed_->slot.op != kStale) { \
      make_stale(changed_->slot); \
      SET_HANDLE(2 * word_ + (half), handle_of_op_[kStale]); \
    } \
  } while (0)
  // A slot decoded again; what it charged under its old decode is kept apart
  // first if its class changes (or a jump's time), or kept as its extra time
  // if only its time does (retime).
#define REDECODE(s) do { \
    const std::uint32_t s_ = static_cast<std::uint32_t>(s); \
    const Slot fresh_ = decode(s_); \
    Cell& c_ = cells_[s_]; \
    const bool same_class_ = fresh_.time_class == c_.slot.time_class; \
    if (same_class_ && fresh_.cost != c_.slot.cost && fresh_.time_class != static_cast<std::uint8_t>(TimeClass::Transfer)) { \
      retime(s_, fresh_.cost); \
    } else if (!same_class_ || fresh_.cost != c_.slot.cost) { \
      if constexpr (kFenced) fence_.refolded += c_.executions; \
      SAVE(); \
      fold(s_); \
      RESTORE(); \
    } \
    c_.slot = fresh_; \
    decoded_[s_ / 2] = 1; \
  } while (0)
#define STOP_HERE(why) (reason = (why), stop_slot = PC())
  // The fenced loop's next fence; too near a limit, it leaves for the counted loop (no stop).
#define REFENCE() do { \
    fence_.clock = std::min({fence_.order_clock, fence_.time_clock, saturated_sum(t, kInterruptSpan, bound)}); \
    if (fence_.clock <= t) { \
      if constexpr (kReadAround) fetch_carried_ = fetch_due; \
      goto stopped; \
    } \
    if constexpr (kReadAround) { \
      if (fetch_due) FETCH(); \
      fetch_due = false; \
    } \
    DISPATCH(cell->handle); \
  } while (0)
  goto begin;

  // Every order ends at NEXT (its time is within the bound), NEXT_CHECKED, or
  // `stopped` (after --left when the order counts).
#if MANIAC_SWITCH_DISPATCH
dispatch:
  switch (selected) {
#endif
  ORDER(hHalt) {
    CHARGE();
    STOP_HERE(StopReason::Halt);
    ++cell;
    --left;
    goto stopped;
  }
  ORDER(hLoad) {
    CHARGE();
    const std::uint32_t x = cell->slot.address;
    ACCESS(x, false);
    A = memory[x];
    ++cell;
    NEXT();
  }
  // The orders whose result may leave the word: A takes it, the overflow is noted.
  // (The result's two fields read one by one, the function inlined twice and
  // its work done once: a Wrapped held whole kept its flag in a stack slot,
  // four instructions more an order here and in the left shift; callgrind.)
#define WRAPPED_TO_A(h, result) \
  ORDER(h) { \
    CHARGE(); \
    const std::uint32_t x = cell->slot.address; \
    ACCESS(x, false); \
    const bool left_word_ = (result).overflow; \
    A = (result).value; \
    if (left_word_ && NOTE_OVERFLOW()) goto overflowed; \
    ++cell; \
    NEXT(); \
  }
  WRAPPED_TO_A(hLoadNeg, arith::neg(memory[x]))
  WRAPPED_TO_A(hLoadAbs, arith::abs(memory[x]))
#undef WRAPPED_TO_A
  // Sums: exact in 64 bits; wrapped (arith::add's result) only when they leave
  // the word, which is rare, so the common path is the add and one range test.
#define SUM_TO_A(h, sum) \
  ORDER(h) { \
    CHARGE(); \
    const std::uint32_t x = cell->slot.address; \
    ACCESS(x, false); \
    const std::int64_t s_ = (sum); \
    if (!fits(s_)) [[unlikely]] { \
      A = wrap(s_); \
      if (NOTE_OVERFLOW()) goto overflowed; \
    } else { \
      A = s_; \
    } \
    ++cell; \
    NEXT(); \
  }
  SUM_TO_A(hAdd, A + memory[x])
  SUM_TO_A(hSub, A - memory[x])
  SUM_TO_A(hAddAbs, A + (memory[x] < 0 ? -memory[x] : memory[x]))  // |-1| = 1 is exact in the 64-bit sum
  SUM_TO_A(hSubAbs, A - (memory[x] < 0 ? -memory[x] : memory[x]))
#undef SUM_TO_A
  ORDER(hLoadNegAbs) {
    CHARGE();
    const std::uint32_t x = cell->slot.address;
    ACCESS(x, false);
    A = memory[x] < 0 ? memory[x] : -memory[x];  // -|x| always fits
    ++cell;
    NEXT();
  }
  ORDER(hLoadR) {
    CHARGE();
    const std::uint32_t x = cell->slot.address;
    ACCESS(x, false);
    R = memory[x];
    ++cell;
    NEXT();
  }
  ORDER(hRToA) {
    CHARGE();
    A = R;
    ++cell;
    NEXT();
  }
  ORDER(hMulByBits) {  // the same multiply, with its time per one bit of |R|, which it counts
    CHARGE();
    ACCESS(cell->slot.address, false);
    const int ones = std::popcount(one_bits_of(R));
    usage.one_bits += static_cast<std::uint64_t>(ones);
    CHARGE_EXTRA(ones * profile_.multiply_per_one_bit);
    if (profile_.semantics.multiply == arith::Rounding::Truncate) goto multiply_truncated;
    goto multiply;
  }
  ORDER(hMulTruncate) {  // the profile's multiply = "truncate"
    CHARGE();
    ACCESS(cell->slot.address, false);
    goto multiply_truncated;
  }
multiply_truncated: {
    const arith::Product v = arith::mul(memory[cell->slot.address], R, arith::Rounding::Truncate);
    A = v.high;
    R = v.low;
    if (v.overflow && NOTE_OVERFLOW()) goto overflowed;
    ++cell;
    NEXT();
  }
  ORDER(hMul) {  // rounded (Planning and Coding), the rounding a constant of the handler
    CHARGE();
    ACCESS(cell->slot.address, false);
    goto multiply;
  }
multiply: {
    const arith::Product v = arith::mul(memory[cell->slot.address], R, arith::Rounding::Round);
    A = v.high;
    R = v.low;
    if (v.overflow && NOTE_OVERFLOW()) goto overflowed;
    ++cell;
    NEXT();
  }
  ORDER(hDiv) {
    CHARGE();
    ACCESS(cell->slot.address, false);
    const arith::Quotient v = arith::div(A, memory[cell->slot.address]);
    if (v.check) {
      STOP_HERE(StopReason::DivideCheck);
      --left;
      goto stopped;
    }
    R = v.quotient;
    A = v.remainder;
    ++cell;
    NEXT();
  }
  ORDER(hJumpLeft) {
    CHARGE();
    JUMP(2 * std::size_t{cell->slot.address});
    NEXT_TAKEN();
  }
  ORDER(hJumpRight) {
    CHARGE();
    CHARGE_EXTRA(fetch);  // the target's word must be fetched
    JUMP(2 * std::size_t{cell->slot.address} + 1);
    NEXT_TAKEN();
  }
  ORDER(hJumpPlusLeft) {
    CHARGE();
    if (A >= 0) {
      JUMP(2 * std::size_t{cell->slot.address});
      NEXT_TAKEN();
    }
    ++cell;
    NEXT();
  }
  ORDER(hJumpPlusRight) {
    CHARGE();
    if (A >= 0) {
      CHARGE_EXTRA(fetch);
      JUMP(2 * std::size_t{cell->slot.address} + 1);
      NEXT_TAKEN();
    }
    ++cell;
    NEXT();
  }
  ORDER(hStore) {
    CHARGE();
    const std::uint32_t x = cell->slot.address;
    ACCESS(x, true);
    // The program rewrites whole orders with new addresses (no index
    // registers): where a decoded slot keeps its operation, the new address
    // is all a decode would change (stored_in_place).
    if (decoded_[x] && !stored_in_place(x, A, cell)) STORED(x);
    memory[x] = A;
    ++cell;
    NEXT();
  }
  // Ap->S(x), Ap'->S(x): one address field of M(x) from the low 12 bits of A
  // (with_address, done in place: both fields lie below the sign bit, so the
  // word's sign extension is untouched).
// Planning and Coding's order 18 takes A's bits 8-19 instead (from = kOrderBits).
#define ADDRESS_STORE(h, half, from) \
  ORDER(h) { \
    CHARGE(); \
    const std::uint32_t x = cell->slot.address; \
    ACCESS(x, true); \
    constexpr unsigned shift_ = (half) == 1 ? 0 : kOrderBits; \
    const auto address = static_cast<std::uint32_t>(A >> (from)) & kAddressMask; \
    memory[x] = (memory[x] & ~(Word{kAddressMask} << shift_)) | (Word{address} << shift_); \
    ADDRESS_STORED(x, half, address); \
    ++cell; \
    NEXT(); \
  }
  ADDRESS_STORE(hStoreAddrLeft, 0, 0)
  ADDRESS_STORE(hStoreAddrRight, 1, 0)
  ADDRESS_STORE(hStoreAddrLeftPC, 0, kOrderBits)
#undef ADDRESS_STORE
  // A shift longer than the bound checks the limits after itself; the fenced
  // loop looks at its fence after every shift (cheaper than telling them apart).
#define SHIFT_DONE(long_shift) do { if (kFenced || (long_shift)) NEXT_CHECKED(); NEXT(); } while (0)
  ORDER(hShiftLeft) {
    CHARGE();
    const bool long_shift = !kFenced && cell->slot.cost > bound;
    const unsigned n_ = cell->slot.address;
    const bool left_word_ = arith::shift_left(A, n_).overflow;  // (the fields one by one: see WRAPPED_TO_A)
    A = arith::shift_left(A, n_).value;
    if (left_word_ && NOTE_OVERFLOW()) goto overflowed;
    ++cell;
    SHIFT_DONE(long_shift);
  }
  ORDER(hShiftRight) {
    CHARGE();
    const bool long_shift = !kFenced && cell->slot.cost > bound;
    A = arith::shift_right(A, cell->slot.address);
    ++cell;
    SHIFT_DONE(long_shift);
  }
  ORDER(hShiftLeftIntoR) {  // Planning and Coding's 21: A's digits after the sign pass into R
    CHARGE();
    const bool long_shift = !kFenced && cell->slot.cost > bound;
    R = arith::shift_into(R, A, cell->slot.address);
    const Wrapped v = arith::shift_left(A, cell->slot.address);
    A = v.value;
    if (v.overflow && NOTE_OVERFLOW()) goto overflowed;
    ++cell;
    SHIFT_DONE(long_shift);
  }
#undef SHIFT_DONE
  ORDER(hDrumRead) {
    drum_reading = true;
    goto drum_transfer;
  }
  ORDER(hDrumWrite) {
    drum_reading = false;
    goto drum_transfer;
  }
drum_transfer: {
    CHARGE();
    const std::uint32_t x = cell->slot.address;
    const std::uint64_t control_word = bits(A);
    const auto count = static_cast<std::uint32_t>((control_word >> kOrderBits) & kAddressMask);
    const auto drum_address = static_cast<std::uint32_t>(control_word & kOrderMask);
    if (x + count > kMemoryWords) {
      STOP_HERE(StopReason::AddressOutOfRange);
      drum_stop = true;
      --left;
      goto stopped;
    }
    if (std::uint64_t{drum_address} + count > drum.words.size()) {
      STOP_HERE(StopReason::DrumAddressOutOfRange);
      --left;
      goto stopped;
    }
    if (count > 0) {
      const Nanoseconds wait = Drum::latency(profile_, drum_address, t);
      usage.drum_wait += wait;
      usage.drum_words += count;
      CHARGE_EXTRA(wait + static_cast<Nanoseconds>(count) * profile_.drum_word);
      for (std::uint32_t i = 0; i < count; ++i) {
        ACCESS(x + i, drum_reading);
        if (drum_reading) {
          STORED(x + i);
          memory[x + i] = drum.words[drum_address + i];
        } else {
          drum.words[drum_address + i] = memory[x + i];
        }
      }
    }
    ++cell;
    NEXT_CHECKED();
  }
  ORDER(hTapeRead) {
    if (tape.at_end()) {
      STOP_HERE(StopReason::TapeEnd);
      goto stopped;  // not executed: load more tape and continue
    }
    CHARGE();
    const std::uint32_t x = cell->slot.address;
    ACCESS(x, true);
    STORED(x);
    memory[x] = tape.words[tape.position++];
    ++cell;
    NEXT_CHECKED();
  }
  ORDER(hPrintWord) {
    CHARGE();
    ACCESS(cell->slot.address, false);
    SAVE();
    printer.output += octal_word(memory[cells_[control].slot.address]);
    usage.printer_chars += 14;
    RESTORE();
    ++cell;
    NEXT_CHECKED();
  }
  ORDER(hPrintChar) {
    CHARGE();
    SAVE();
    printer.output += charset::character(cells_[control].slot.address);
    ++(cells_[control].slot.address == charset::kNewLine ? usage.printer_lines : usage.printer_chars);
    RESTORE();
    ++cell;
    NEXT_CHECKED();
  }
  ORDER(hStale) {
    const std::uint32_t pc = PC();
    REDECODE(pc);
    // Entering a left order fetches its pair: the right order that will
    // run after it is the one in memory now, even if a store made it stale
    // earlier (a later store by this left order must not replace it).
    if (pc % 2 == 0 && (cells_[pc + 1].slot.op == kStale || cells_[pc + 1].slot.op == kBuffered)) REDECODE(pc + 1);
    SET_HANDLE(pc, handle_of_op_[cells_[pc].slot.op]);
    SET_HANDLE(pc + 1, handle_of_op_[cells_[pc + 1].slot.op]);
    DISPATCH(handle_of_op_[cells_[pc].slot.op]);
  }
  ORDER(hBuffered) {  // the right order fetched before its left order rewrote the word
    const std::uint8_t op = buffered_op_[PC()];
    make_stale(cell->slot);
    SET_HANDLE(PC(), handle_of_op_[kStale]);
    DISPATCH(handle_of_op_[op]);
  }
  ORDER(hBadAddress) {
    CHARGE();
    STOP_HERE(StopReason::AddressOutOfRange);
    --left;
    goto stopped;
  }
  ORDER(hRanOff) {
    STOP_HERE(StopReason::AddressOutOfRange);
    goto stopped;
  }
  // A stop cell (stop_at): the run stops before the slot as at a breakpoint,
  // nothing charged, nothing counted; the run that starts there runs its order.
  // The instrumented loop looks at stop cells with its breakpoints, before the
  // order's fetch is accounted; here it only runs the order.
  ORDER(hStopAt) {
    if (kInstrumented || cell == resume_cell_) {
      resume_cell_ = nullptr;
      if constexpr (kReadAround) {
        if (cell->slot.number % 2 == 0 && cell->slot.number < kSlots) READ_AROUND(std::uint32_t{cell->slot.number} / 2);
      }
      DISPATCH(handle_of_op_[cell->slot.op]);
    }
    STOP_HERE(StopReason::Breakpoint);
    goto stopped;
  }
  ORDER(hIllegal) {
    CHARGE();
    STOP_HERE(StopReason::IllegalOrder);
    --left;
    goto stopped;
  }
#if MANIAC_SWITCH_DISPATCH
    default: __builtin_unreachable();
  }
#endif

overflowed:
  STOP_HERE(StopReason::Overflow);
  ++cell;  // the order is done; continuing goes on after it
  --left;
  goto stopped;

settle: __attribute__((unused));  // an order is done and its budget spent, or its time unbounded: the exact checks
  if constexpr (kInstrumented) {
    if (late.reason != StopReason::None) goto stopped;
  }
  if (DONE() >= order_limit) {
    STOP_HERE(StopReason::OrderLimit);
    goto stopped;
  }
  if (t >= time_limit) {
    STOP_HERE(StopReason::TimeLimit);
    goto stopped;
  }
begin:
  if constexpr (kFenced) {
    if constexpr (kReadAround) fetch_due = PC() % 2 == 0;
    fence_.order_clock = order_fence(orders, order_limit, t, fence_.shortest);
    fence_.time_clock = time_fence(time_limit, bound);
    REFENCE();
  } else {
    const std::uint64_t n = budget_end_ - left;
    left = 1;
    if constexpr (!kInstrumented) {
      left = order_limit - n;
      if (time_limit != std::numeric_limits<Nanoseconds>::max())
        left = std::min(left, t >= time_limit ? 1 : static_cast<std::uint64_t>((time_limit - t - 1) / bound) + 1);
    }
    budget_end_ = n + left;
  }
  if constexpr (kInstrumented) {
    const std::uint32_t pc = PC();
    if (interrupt) {
      interrupt = false;
      STOP_HERE(StopReason::Interrupted);
      goto stopped;
    }
    if (!resume_past_breakpoint_ && (instruments.breakpoints.test(pc) || stop_at_.test(pc))) {
      STOP_HERE(StopReason::Breakpoint);
      goto stopped;
    }
    resume_past_breakpoint_ = false;
    if (history != nullptr) history->record(pc, word_to_run(pc), A, R, t);  // (the order buffer's right order; past the last word: 0)
    // The members made current for the hook and read-around; what a hook may
    // change in the registers is not taken back (the loop's own copies run on).
    if (pc / 2 - hook_first <= hook_span && instruments.before_order) {
      SYNC();
      instruments.before_order(pc);
    }
    if (reading_around && pc < kSlots && (pc % 2 == 0 || fetch_pending)) {
      SYNC();
      if (apply_read_around(pc / 2, late)) late.slot = pc;
    }
    fetch_pending = false;
  }
  DISPATCH(cell->handle);

leave: __attribute__((unused));  // fenced: the clock passed the fence; the exact checks, and the next fence
  if constexpr (kFenced) {
    // The control register and the clock in their own registers here: every
    // order that may leave (a taken jump, a shift, a device) then jumps here as
    // it is. Without it GCC copied the clock to another register on each of
    // those paths, for this block alone (0.35 host instructions an order, callgrind).
    asm("" : "+r"(cell), "+r"(t));
    if (interrupt) {
      interrupt = false;
      STOP_HERE(StopReason::Interrupted);
      goto stopped;
    }
    if (t >= time_limit) {
      STOP_HERE(StopReason::TimeLimit);
      goto stopped;
    }
    if (t >= fence_.order_clock) {  // only here are the orders counted
      const std::uint64_t n = DONE();
      if (n >= order_limit) {
        STOP_HERE(StopReason::OrderLimit);
        goto stopped;
      }
      fence_.order_clock = order_fence(n, order_limit, t, fence_.shortest);
    }
    REFENCE();
  }

stopped:
  SYNC();
  if constexpr (kFenced) orders = DONE();
  if (reason == StopReason::None) return late;
  return stop_detail(reason, stop_slot, drum_stop);
}

#pragma GCC diagnostic pop
#undef PC
#undef DONE
#undef SYNC
#undef SAVE
#undef RESTORE
#undef ACCESS
#undef NOTE_OVERFLOW
#undef CHARGE
#undef CHARGE_EXTRA
#undef JUMP
#undef STORED
#undef ADDRESS_STORED
#undef REDECODE
#undef STOP_HERE
#undef REFENCE
#undef READ_AROUND
#undef FETCH
#undef LATE
#undef SET_HANDLE
#undef ORDER
#undef DISPATCH
#undef NEXT
#undef NEXT_TAKEN
#undef NEXT_CHECKED

// The operation code of the order that ran at a slot: a right order run from
// the buffer (its slot left stale: its left order rewrote the word) is the old
// word's, kept when it was buffered; any other is in memory.
unsigned Machine::code_run(std::uint32_t slot) const {
  return cells_[slot].slot.op == kStale ? buffered_code_[slot] : order_at(memory[slot / 2], slot % 2 == 1).code;
}
Order Machine::order_run(std::uint32_t slot) const {
  return {static_cast<std::uint8_t>(code_run(slot)), cells_[slot].slot.address};
}

// Why the loop stopped, in words, from the machine as the stop left it.
Stop Machine::stop_detail(StopReason reason, std::uint32_t slot, bool drum_transfer) const {
  Stop stop{reason, slot, {}};
  const std::uint32_t x = cells_[slot].slot.address;
  switch (reason) {
    case StopReason::DivideCheck:
      stop.detail = memory[x] == 0 ? std::string("division by zero")
                                   : fmt::format("quotient of {} / {} does not fit", octal_word(a), octal_word(memory[x]));
      break;
    case StopReason::Overflow: stop.detail = "the result left the word (-1 <= x < 1)"; break;
    case StopReason::TapeEnd: stop.detail = fmt::format("the tape's {} words are all read", tape.words.size()); break;
    case StopReason::DrumAddressOutOfRange: {
      const auto count = static_cast<std::uint32_t>((bits(a) >> kOrderBits) & kAddressMask);
      const auto drum_address = static_cast<std::uint32_t>(bits(a) & kOrderMask);
      stop.detail = fmt::format("drum words {:o}-{:o} beyond the drum's {} words", drum_address, drum_address + count - 1,
                                drum.words.size());
      break;
    }
    case StopReason::AddressOutOfRange: {
      if (slot >= kSlots) {
        stop.detail = "control ran past the last word of memory (1777)";
        break;
      }
      if (drum_transfer) {
        const auto count = static_cast<std::uint32_t>((bits(a) >> kOrderBits) & kAddressMask);
        stop.detail = fmt::format("drum transfer of {} words at {:04o} runs past the end of memory", count, x);
      } else {
        stop.detail = fmt::format("{} {:04o}: address beyond the {} words of memory",
                                  kOrders[code_run(slot)].mnemonic, x, kMemoryWords);
      }
      break;
    }
    case StopReason::IllegalOrder: {
      const unsigned code = code_run(slot);
      stop.detail = order_info(code) == nullptr ? fmt::format("operation code {:03o} is not in the order code", code)
                                                : fmt::format("character code {} is not on the printer", x);
      break;
    }
    default: break;
  }
  return stop;
}

template Stop Machine::execute<Machine::Loop::Fenced>(const RunLimits&);
template Stop Machine::execute<Machine::Loop::Counted>(const RunLimits&);
template Stop Machine::execute<Machine::Loop::Instrumented>(const RunLimits&);
template Stop Machine::execute<Machine::Loop::FencedReadAround>(const RunLimits&);

}  // namespace maniac
