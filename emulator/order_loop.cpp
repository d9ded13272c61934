// The order loop: one body of code for every order, compiled twice. The fast
// instantiation checks nothing but one countdown per order; the instrumented
// one (breakpoints, watchpoints, hooks, read-around) runs the same bodies
// with a budget of one order, so it stops to look after every order.
//
// Dispatch: each slot's handler is looked up once, when the run starts or the
// slot changes, and kept beside the pre-decoded slot; an order ends by jumping
// straight to the next slot's handler (GCC's computed goto, &&label). Build
// with -DMANIAC_SWITCH_DISPATCH=1 for the same bodies under a switch, the
// comparison recorded in docs/performance.md.
//
// The budget: an order limit and a time limit become one count of orders,
// with a safe bound on what an ordinary order can charge (its time, a fetch,
// the multiply's per-one-bit time). Orders that may charge more (drum, tape,
// printer, a long shift) end by checking the limits exactly; so does every
// order once the count runs out, which is how a limit stops on the exact order.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <limits>

#include "emulator/charset.hpp"
#include "emulator/machine.hpp"
#include "emulator/text_lines.hpp"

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
  hMulByBits, hStale, hBuffered, hIllegal, hBadAddress, hRanOff,
  kHandlerCount
};
static_assert(hPrintChar == kOpCount - 1, "the orders' handlers are numbered as their codes");

// The most an ordinary order (any but drum, tape, printer, halt and a shift
// longer than this) adds to the clock: its time, the fetch of its pair, and
// either a jump's fetch of a right-half target or the multiply's 39 one bits.
Nanoseconds ordinary_order_bound(const Profile& p) {
  const Nanoseconds longest = std::max({p.add_type, p.multiply + kFractionBits * p.multiply_per_one_bit, p.divide,
                                        p.transfer + p.fetch, p.store, p.address_store});
  return std::max<Nanoseconds>(longest + p.fetch, 1);
}

}  // namespace

Stop Machine::run(const RunLimits& limits) {
  resume_past_breakpoint_ = true;
  if (needs_instrumented_loop()) return execute<true>(limits);
  // The fast loop checks only its budgets, so it runs in chunks and an
  // interrupt (Ctrl-C) is seen between them: a few milliseconds of host time.
  constexpr std::uint64_t kChunk = std::uint64_t{1} << 22;
  const std::uint64_t end_orders = limits.max_orders ? orders + limits.max_orders : 0;
  const Nanoseconds end_time = limits.max_time ? clock + limits.max_time : 0;
  for (;;) {
    std::uint64_t chunk = kChunk;
    if (end_orders) chunk = std::min(chunk, end_orders - orders);
    const Stop stop = execute<false>({chunk, end_time ? end_time - clock : 0});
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
  return execute<true>({n, 0});
}

// DISPATCH(handle): run the handler; NEXT(): the order is done, on to the next.
#if MANIAC_SWITCH_DISPATCH
#define ORDER(h) case h:
#define DISPATCH(h) do { selected = static_cast<std::uint8_t>(h); goto dispatch; } while (0)
#else
#define ORDER(h) h##_at:
#define DISPATCH(h) goto *reinterpret_cast<const void*>(h)
#endif
#define NEXT() do { if (--left == 0) goto settle; DISPATCH(handles_[pc]); } while (0)
// After an order whose time has no fixed bound: look at the limits now.
#define NEXT_CHECKED() do { --left; goto settle; } while (0)

// Labels as values and computed goto are GNU C++ (GCC and Clang).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"

// Register discipline: A, R, the clock, control and the budget live in
// locals (host registers) only while no call is made; an order that calls out
// (a decode, a divide's 128-bit library call, the printer) first puts them
// back in the members and takes them up again after, so the compiler need not
// keep them in memory for the whole loop.
template <bool kInstrumented>
Stop Machine::execute(const RunLimits& limits) {
#if MANIAC_SWITCH_DISPATCH
  const auto handle = [](std::uint8_t h) { return std::uintptr_t{h}; };
  std::uint8_t selected = 0;
#else
  static const void* const kLabels[kHandlerCount] = {
      &&hHalt_at, &&hLoad_at, &&hLoadNeg_at, &&hLoadAbs_at, &&hLoadNegAbs_at, &&hAdd_at, &&hSub_at, &&hAddAbs_at,
      &&hSubAbs_at, &&hLoadR_at, &&hRToA_at, &&hMul_at, &&hDiv_at, &&hJumpLeft_at, &&hJumpRight_at,
      &&hJumpPlusLeft_at, &&hJumpPlusRight_at, &&hStore_at, &&hStoreAddrLeft_at, &&hStoreAddrRight_at,
      &&hShiftLeft_at, &&hShiftRight_at, &&hDrumRead_at, &&hDrumWrite_at, &&hTapeRead_at, &&hPrintWord_at,
      &&hPrintChar_at, &&hMulByBits_at, &&hStale_at, &&hBuffered_at, &&hIllegal_at, &&hBadAddress_at, &&hRanOff_at};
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
  if (profile_.multiply_per_one_bit != 0) handle_of_op_[static_cast<int>(Op::Mul)] = handle(hMulByBits);
  handle_of_op_[kStale] = handle(hStale);
  handle_of_op_[kBuffered] = handle(hBuffered);
  handle_of_op_[kIllegal] = handle(hIllegal);
  handle_of_op_[kBadAddress] = handle(hBadAddress);
  handle_of_op_[kRanOff] = handle(hRanOff);
  for (std::uint32_t s = 0; s <= kSlots; ++s) handles_[s] = handle_of_op_[slots_[s].op];

  Word A = a, R = r;
  std::size_t pc = control;
  Nanoseconds t = clock;
  // `left` counts the budget down; orders done = budget_end_ - left.
  std::uint64_t left = 0;
  budget_end_ = orders;
  StopReason reason = StopReason::None;
  std::uint32_t stop_slot = 0;
  Stop late;  // a watchpoint or read-around stop, taken once the order is done
  // A run that resumes at a right order goes on with the word already fetched,
  // exactly as if it had never stopped; a left order always fetches.
  bool fetch_pending = false;
  bool drum_reading = false;
  bool drum_stop = false;  // an address stop of a drum transfer, not of its address field
  // Whether operand accesses are looked at: a hook, a watchpoint or read-around
  // (what is attached when the run starts holds for the run).
  const bool watching = kInstrumented && (instruments.on_access || instruments.watch_reads.any() ||
                                          instruments.watch_writes.any() || read_around.policy() != ReadAroundPolicy::Off);

  // The loop's steps, as macros: a lambda capturing these locals by reference
  // would keep them in memory.
#define SYNC() (a = A, r = R, control = static_cast<std::uint32_t>(pc), clock = t, orders = budget_end_ - left)
#define SAVE() do { SYNC(); asm volatile("" ::: "memory"); } while (0)  // before a call
#define RESTORE() do { asm volatile("" ::: "memory"); A = a; R = r; pc = control; t = clock; left = budget_end_ - orders; } while (0)
  // The instrumented loop keeps the members current for the hooks.
#define ACCESS(address, write) do { if constexpr (kInstrumented) { if (watching) { SYNC(); if (operand_access((address), (write), late)) late.slot = static_cast<std::uint32_t>(pc); } } } while (0)
#define NOTE_OVERFLOW() (overflow = true, ++overflows, stop_on_overflow)
  // Charge the order's time before it runs: drum and device waits start after it.
#define CHARGE() do { t += slots_[pc].cost; ++executions_[pc]; } while (0)
#define CHARGE_EXTRA(extra) do { const Nanoseconds e_ = (extra); t += e_; extra_time_[pc] += e_; } while (0)
#define JUMP(target) do { if constexpr (kInstrumented) { if (instruments.record_jumps) jump_sources[jump_count++ % jump_sources.size()] = static_cast<std::uint32_t>(pc); fetch_pending = true; } pc = (target); } while (0)
  // A store into word x, made before the word changes: its orders are decoded again when next executed
  // (nothing to do for a word stored into before and not executed since: data).
#define STORED(x) do { \
    const std::uint32_t w_ = (x); \
    if (decoded_[w_]) { \
      invalidate(w_, static_cast<std::uint32_t>(pc)); \
      if constexpr (!kInstrumented) { \
        handles_[2 * w_] = handle_of_op_[kStale]; \
        handles_[2 * w_ + 1] = handle_of_op_[slots_[2 * w_ + 1].op]; \
      } \
    } \
  } while (0)
  // An address-modify order put `address` in one address field of word x: the
  // other order is as it was. The changed one, when its time does not depend
  // on its address and the new address is good (Decoding::patch), is the same
  // decode with the new address, made here; otherwise (a shift, a stop, a
  // right order already fetched with its left one) it is decoded again when
  // it next runs.
#define ADDRESS_STORED(x, half, address) do { \
    const std::uint32_t word_ = (x); \
    const std::uint32_t address_ = (address); \
    Slot& slot_ = slots_[2 * word_ + (half)]; \
    if ((half) == 1 && pc == 2 * word_) { \
      STORED(word_); \
    } else if (patchable(slot_.op, address_)) { \
      slot_.address = static_cast<std::uint16_t>(address_); \
    } else if (slot_.op != kStale) { \
      slot_.op = kStale; \
      if constexpr (!kInstrumented) handles_[2 * word_ + (half)] = handle_of_op_[kStale]; \
    } \
  } while (0)
  // A slot decoded again; what it charged under its old decode is kept apart
  // first if its time or class changes.
#define REDECODE(s) do { \
    const std::uint32_t s_ = static_cast<std::uint32_t>(s); \
    const Slot fresh_ = decode(s_); \
    if (fresh_.cost != slots_[s_].cost || fresh_.time_class != slots_[s_].time_class) { \
      SAVE(); \
      fold(s_); \
      RESTORE(); \
    } \
    slots_[s_] = fresh_; \
    decoded_[s_ / 2] = 1; \
  } while (0)
#define STOP_HERE(why) (reason = (why), stop_slot = static_cast<std::uint32_t>(pc))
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
    ++pc;
    --left;
    goto stopped;
  }
  ORDER(hLoad) {
    CHARGE();
    const std::uint32_t x = slots_[pc].address;
    ACCESS(x, false);
    A = memory[x];
    ++pc;
    NEXT();
  }
  // The orders whose result may leave the word: A takes it, the overflow is noted.
#define WRAPPED_TO_A(h, result) \
  ORDER(h) { \
    CHARGE(); \
    const std::uint32_t x = slots_[pc].address; \
    ACCESS(x, false); \
    const Wrapped v = (result); \
    A = v.value; \
    if (v.overflow && NOTE_OVERFLOW()) goto overflowed; \
    ++pc; \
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
    const std::uint32_t x = slots_[pc].address; \
    ACCESS(x, false); \
    const std::int64_t s_ = (sum); \
    if (!fits(s_)) [[unlikely]] { \
      A = wrap(s_); \
      if (NOTE_OVERFLOW()) goto overflowed; \
    } else { \
      A = s_; \
    } \
    ++pc; \
    NEXT(); \
  }
  SUM_TO_A(hAdd, A + memory[x])
  SUM_TO_A(hSub, A - memory[x])
  SUM_TO_A(hAddAbs, A + (memory[x] < 0 ? -memory[x] : memory[x]))  // |-1| = 1 is exact in the 64-bit sum
  SUM_TO_A(hSubAbs, A - (memory[x] < 0 ? -memory[x] : memory[x]))
#undef SUM_TO_A
  ORDER(hLoadNegAbs) {
    CHARGE();
    const std::uint32_t x = slots_[pc].address;
    ACCESS(x, false);
    A = memory[x] < 0 ? memory[x] : -memory[x];  // -|x| always fits
    ++pc;
    NEXT();
  }
  ORDER(hLoadR) {
    CHARGE();
    const std::uint32_t x = slots_[pc].address;
    ACCESS(x, false);
    R = memory[x];
    ++pc;
    NEXT();
  }
  ORDER(hRToA) {
    CHARGE();
    A = R;
    ++pc;
    NEXT();
  }
  ORDER(hMulByBits) {  // the same multiply, with its time per one bit of |R|
    CHARGE();
    ACCESS(slots_[pc].address, false);
    const std::uint64_t magnitude = static_cast<std::uint64_t>(R < 0 ? -R : R) & ((std::uint64_t{1} << kFractionBits) - 1);
    CHARGE_EXTRA(std::popcount(magnitude) * profile_.multiply_per_one_bit);
    goto multiply;
  }
  ORDER(hMul) {
    CHARGE();
    ACCESS(slots_[pc].address, false);
    goto multiply;
  }
multiply: {
    const arith::Product v = arith::mul(memory[slots_[pc].address], R);
    A = v.high;
    R = v.low;
    if (v.overflow && NOTE_OVERFLOW()) goto overflowed;
    ++pc;
    NEXT();
  }
  ORDER(hDiv) {
    CHARGE();
    ACCESS(slots_[pc].address, false);
    SAVE();
    const arith::Quotient v = arith::div(a, memory[slots_[control].address]);  // a library call for the 128-bit divide
    RESTORE();
    if (v.check) {
      STOP_HERE(StopReason::DivideCheck);
      --left;
      goto stopped;
    }
    R = v.quotient;
    A = v.remainder;
    ++pc;
    NEXT();
  }
  ORDER(hJumpLeft) {
    CHARGE();
    JUMP(2 * std::size_t{slots_[pc].address});
    NEXT();
  }
  ORDER(hJumpRight) {
    CHARGE();
    CHARGE_EXTRA(fetch);  // the target's word must be fetched
    JUMP(2 * std::size_t{slots_[pc].address} + 1);
    NEXT();
  }
  ORDER(hJumpPlusLeft) {
    CHARGE();
    if (A >= 0)
      JUMP(2 * std::size_t{slots_[pc].address});
    else
      ++pc;
    NEXT();
  }
  ORDER(hJumpPlusRight) {
    CHARGE();
    if (A >= 0) {
      CHARGE_EXTRA(fetch);
      JUMP(2 * std::size_t{slots_[pc].address} + 1);
    } else {
      ++pc;
    }
    NEXT();
  }
  ORDER(hStore) {
    CHARGE();
    const std::uint32_t x = slots_[pc].address;
    ACCESS(x, true);
    // The program rewrites whole orders with new addresses (no index
    // registers): where a decoded slot keeps its operation, the new address
    // is all a decode would change. Only for a word that has run as code: a
    // data word's slots (decoded at the load, never run) go stale at its
    // first store, and later stores into it are one test.
    if (decoded_[x]) {
      if (pc / 2 != x && (executions_[2 * x] | executions_[2 * x + 1]) != 0 && same_operation(2 * x, A) &&
          same_operation(2 * x + 1, A))
        decoded_[x] = slots_[2 * x].op != kStale || slots_[2 * x + 1].op != kStale;
      else
        STORED(x);
    }
    memory[x] = A;
    ++pc;
    NEXT();
  }
  // Ap->S(x), Ap'->S(x): one address field of M(x) from the low 12 bits of A
  // (with_address, done in place: both fields lie below the sign bit, so the
  // word's sign extension is untouched).
#define ADDRESS_STORE(h, half) \
  ORDER(h) { \
    CHARGE(); \
    const std::uint32_t x = slots_[pc].address; \
    ACCESS(x, true); \
    constexpr unsigned shift_ = (half) == 1 ? 0 : kOrderBits; \
    const auto address = static_cast<std::uint32_t>(A) & kAddressMask; \
    memory[x] = (memory[x] & ~(Word{kAddressMask} << shift_)) | (Word{address} << shift_); \
    ADDRESS_STORED(x, half, address); \
    ++pc; \
    NEXT(); \
  }
  ADDRESS_STORE(hStoreAddrLeft, 0)
  ADDRESS_STORE(hStoreAddrRight, 1)
#undef ADDRESS_STORE
  ORDER(hShiftLeft) {
    CHARGE();
    const bool long_shift = slots_[pc].cost > bound;
    const Wrapped v = arith::shift_left(A, slots_[pc].address);
    A = v.value;
    if (v.overflow && NOTE_OVERFLOW()) goto overflowed;
    ++pc;
    if (long_shift) NEXT_CHECKED();
    NEXT();
  }
  ORDER(hShiftRight) {
    CHARGE();
    const bool long_shift = slots_[pc].cost > bound;
    A = arith::shift_right(A, slots_[pc].address);
    ++pc;
    if (long_shift) NEXT_CHECKED();
    NEXT();
  }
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
    const std::uint32_t x = slots_[pc].address;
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
      CHARGE_EXTRA(Drum::latency(profile_, drum_address, t) + static_cast<Nanoseconds>(count) * profile_.drum_word);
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
    ++pc;
    NEXT_CHECKED();
  }
  ORDER(hTapeRead) {
    if (tape.at_end()) {
      STOP_HERE(StopReason::TapeEnd);
      goto stopped;  // not executed: load more tape and continue
    }
    CHARGE();
    const std::uint32_t x = slots_[pc].address;
    ACCESS(x, true);
    STORED(x);
    memory[x] = tape.words[tape.position++];
    ++pc;
    NEXT_CHECKED();
  }
  ORDER(hPrintWord) {
    CHARGE();
    ACCESS(slots_[pc].address, false);
    SAVE();
    printer.output += octal_word(memory[slots_[control].address]);
    RESTORE();
    ++pc;
    NEXT_CHECKED();
  }
  ORDER(hPrintChar) {
    CHARGE();
    SAVE();
    printer.output += charset::character(slots_[control].address);
    RESTORE();
    ++pc;
    NEXT_CHECKED();
  }
  ORDER(hStale) {
    REDECODE(pc);
    // Entering a left order fetches its pair: the right order that will
    // run after it is the one in memory now, even if a store made it stale
    // earlier (a later store by this left order must not replace it).
    if (pc % 2 == 0 && (slots_[pc + 1].op == kStale || slots_[pc + 1].op == kBuffered)) REDECODE(pc + 1);
    if constexpr (!kInstrumented) {
      handles_[pc] = handle_of_op_[slots_[pc].op];
      handles_[pc + 1] = handle_of_op_[slots_[pc + 1].op];
    }
    DISPATCH(handle_of_op_[slots_[pc].op]);
  }
  ORDER(hBuffered) {  // the right order fetched before its left order rewrote the word
    const std::uint8_t op = buffered_op_[pc];
    slots_[pc].op = kStale;
    if constexpr (!kInstrumented) handles_[pc] = handle_of_op_[kStale];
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
  ++pc;  // the order is done; continuing goes on after it
  --left;
  goto stopped;

settle:  // an order is done and its budget spent, or its time unbounded: the exact checks
  if constexpr (kInstrumented) {
    if (late.reason != StopReason::None) goto stopped;
  }
  if (budget_end_ - left >= order_limit) {
    STOP_HERE(StopReason::OrderLimit);
    goto stopped;
  }
  if (t >= time_limit) {
    STOP_HERE(StopReason::TimeLimit);
    goto stopped;
  }
begin: {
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
    if (interrupt) {
      interrupt = false;
      STOP_HERE(StopReason::Interrupted);
      goto stopped;
    }
    if (!resume_past_breakpoint_ && instruments.breakpoints[pc]) {
      STOP_HERE(StopReason::Breakpoint);
      goto stopped;
    }
    resume_past_breakpoint_ = false;
    SYNC();  // for the hook; what it may change in the registers is not taken back (the loop's own copies run on)
    if (instruments.before_order) instruments.before_order(static_cast<std::uint32_t>(pc));
    if (pc < kSlots && (pc % 2 == 0 || fetch_pending) && read_around.policy() != ReadAroundPolicy::Off) {
      if (apply_read_around(static_cast<std::uint32_t>(pc / 2), late)) late.slot = static_cast<std::uint32_t>(pc);
    }
    fetch_pending = false;
  }
  DISPATCH(handle_of_op_[slots_[pc].op]);

stopped:
  SYNC();
  if (reason == StopReason::None) return late;
  return stop_detail(reason, stop_slot, drum_stop);
}

#pragma GCC diagnostic pop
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
#undef ORDER
#undef DISPATCH
#undef NEXT
#undef NEXT_CHECKED

// The operation code of the order that ran at a slot: a right order run from
// the buffer (its slot left stale: its left order rewrote the word) is the old
// word's, kept when it was buffered; any other is in memory.
unsigned Machine::code_run(std::uint32_t slot) const {
  return slots_[slot].op == kStale ? buffered_code_[slot] : order_at(memory[slot / 2], slot % 2 == 1).code;
}

// Why the loop stopped, in words, from the machine as the stop left it.
Stop Machine::stop_detail(StopReason reason, std::uint32_t slot, bool drum_transfer) const {
  Stop stop{reason, slot, {}};
  const std::uint32_t x = slots_[slot].address;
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

template Stop Machine::execute<true>(const RunLimits&);
template Stop Machine::execute<false>(const RunLimits&);

}  // namespace maniac
