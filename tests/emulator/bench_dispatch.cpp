// Dispatch styles side by side on one small loop, with the order loop's own
// per-order work (time charged from the pre-decoded slot, the slot's
// execution count, one countdown): a switch, computed goto, and tail calls
// (one function per order, the machine's registers passed as arguments).
// The real loop (emulator/order_loop.cpp) is built as computed goto or, with
// -DMANIAC_SWITCH_DISPATCH=1, as a switch; tail calls would need its bodies
// split into functions, so they are measured here first. Figures:
// docs/performance.md, "Emulator speed".
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>

#include "emulator/word.hpp"

namespace {

using maniac::Word;
using Nanoseconds = std::int64_t;

enum Code : std::uint8_t { kLoad, kAdd, kSub, kStore, kJumpPlus, kJump, kCodes };
struct Slot {
  std::uint32_t cost;
  std::uint16_t address;
  std::uint8_t op;
  std::uint8_t pad;
};

// 0: LOAD 100 | SUB 101      count down by one
// 1: STOR 100 | JGE 0        until below zero
// 2: LOAD 102 | ADD 103      then count again from 1000
// 3: STOR 100 | JMP 0
struct Machine {
  std::array<Slot, 8> slots{{{44, 100, kLoad, 0}, {24, 101, kSub, 0}, {44, 100, kStore, 0}, {24, 0, kJumpPlus, 0},
                            {44, 102, kLoad, 0}, {24, 103, kAdd, 0}, {44, 100, kStore, 0}, {24, 0, kJump, 0}}};
  std::array<std::uint64_t, 8> executions{};
  std::array<Word, 128 + 100> memory{};
  Word a = 0;
  Nanoseconds clock = 0;
  Machine() {
    memory[100] = 1000;
    memory[101] = 1;
    memory[102] = 0;
    memory[103] = 1000;
  }
};

bool add_overflows(Word& acc, Word v) {
  const maniac::Wrapped w = maniac::arith::add(acc, v);
  acc = w.value;
  return w.overflow;
}

std::size_t run_switch(Machine& m, std::uint64_t left) {
  std::size_t pc = 0;
  Word A = m.a;
  Nanoseconds t = m.clock;
  for (;;) {
    const Slot s = m.slots[pc];
    t += s.cost;
    ++m.executions[pc];
    switch (s.op) {
      case kLoad: A = m.memory[s.address]; ++pc; break;
      case kAdd: if (add_overflows(A, m.memory[s.address])) return pc; ++pc; break;
      case kSub: if (add_overflows(A, -m.memory[s.address])) return pc; ++pc; break;
      case kStore: m.memory[s.address] = A; ++pc; break;
      case kJumpPlus: pc = A >= 0 ? 2 * s.address : pc + 1; break;
      case kJump: pc = 2 * s.address; break;
      default: __builtin_unreachable();
    }
    if (--left == 0) break;
  }
  m.a = A;
  m.clock = t;
  return pc;
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
std::size_t run_goto(Machine& m, std::uint64_t left) {
  static const void* const labels[kCodes] = {&&load, &&add, &&sub, &&store, &&jump_plus, &&jump};
  std::array<const void*, 8> handles;
  for (std::size_t i = 0; i < handles.size(); ++i) handles[i] = labels[m.slots[i].op];
  std::size_t pc = 0;
  Word A = m.a;
  Nanoseconds t = m.clock;
#define NEXT() do { if (--left == 0) goto done; goto *handles[pc]; } while (0)
#define CHARGE() do { t += m.slots[pc].cost; ++m.executions[pc]; } while (0)
  goto *handles[pc];
load: CHARGE(); A = m.memory[m.slots[pc].address]; ++pc; NEXT();
add: CHARGE(); if (add_overflows(A, m.memory[m.slots[pc].address])) goto done; ++pc; NEXT();
sub: CHARGE(); if (add_overflows(A, -m.memory[m.slots[pc].address])) goto done; ++pc; NEXT();
store: CHARGE(); m.memory[m.slots[pc].address] = A; ++pc; NEXT();
jump_plus: CHARGE(); pc = A >= 0 ? 2 * std::size_t{m.slots[pc].address} : pc + 1; NEXT();
jump: CHARGE(); pc = 2 * std::size_t{m.slots[pc].address}; NEXT();
#undef NEXT
#undef CHARGE
done:
  m.a = A;
  m.clock = t;
  return pc;
}
#pragma GCC diagnostic pop

// Tail calls: every handler ends by calling the next slot's handler with the
// same arguments; GCC and Clang at -O2 turn that into a jump.
struct Tail;
using Handler = std::size_t (*)(Tail&, std::size_t pc, Word A, Nanoseconds t, std::uint64_t left);
struct Tail {
  Machine& m;
  std::array<Handler, 8> handles;
};
#if defined(__clang__)
#define TAIL [[clang::musttail]] return
#else
#define TAIL return
#endif
std::size_t done(Tail& x, std::size_t pc, Word A, Nanoseconds t, std::uint64_t) {
  x.m.a = A;
  x.m.clock = t;
  return pc;
}
#define CHARGE() do { t += x.m.slots[pc].cost; ++x.m.executions[pc]; } while (0)
#define NEXT() do { if (--left == 0) TAIL done(x, pc, A, t, left); TAIL x.handles[pc](x, pc, A, t, left); } while (0)
std::size_t t_load(Tail& x, std::size_t pc, Word A, Nanoseconds t, std::uint64_t left) {
  CHARGE(); A = x.m.memory[x.m.slots[pc].address]; ++pc; NEXT();
}
std::size_t t_add(Tail& x, std::size_t pc, Word A, Nanoseconds t, std::uint64_t left) {
  CHARGE(); if (add_overflows(A, x.m.memory[x.m.slots[pc].address])) TAIL done(x, pc, A, t, left); ++pc; NEXT();
}
std::size_t t_sub(Tail& x, std::size_t pc, Word A, Nanoseconds t, std::uint64_t left) {
  CHARGE(); if (add_overflows(A, -x.m.memory[x.m.slots[pc].address])) TAIL done(x, pc, A, t, left); ++pc; NEXT();
}
std::size_t t_store(Tail& x, std::size_t pc, Word A, Nanoseconds t, std::uint64_t left) {
  CHARGE(); x.m.memory[x.m.slots[pc].address] = A; ++pc; NEXT();
}
std::size_t t_jump_plus(Tail& x, std::size_t pc, Word A, Nanoseconds t, std::uint64_t left) {
  CHARGE(); pc = A >= 0 ? 2 * std::size_t{x.m.slots[pc].address} : pc + 1; NEXT();
}
std::size_t t_jump(Tail& x, std::size_t pc, Word A, Nanoseconds t, std::uint64_t left) {
  CHARGE(); pc = 2 * std::size_t{x.m.slots[pc].address}; NEXT();
}
#undef CHARGE
#undef NEXT
#undef TAIL
std::size_t run_tail(Machine& m, std::uint64_t left) {
  static constexpr Handler kHandlers[kCodes] = {t_load, t_add, t_sub, t_store, t_jump_plus, t_jump};
  Tail x{m, {}};
  for (std::size_t i = 0; i < x.handles.size(); ++i) x.handles[i] = kHandlers[m.slots[i].op];
  return x.handles[0](x, 0, m.a, m.clock, left);
}

template <std::size_t (*kRun)(Machine&, std::uint64_t)>
void BM_Dispatch(benchmark::State& state) {
  Machine m;
  constexpr std::uint64_t kOrders = 1'000'000;
  for (auto _ : state) benchmark::DoNotOptimize(kRun(m, kOrders));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kOrders));
  if (m.executions[0] == 0) state.SkipWithError("nothing ran");
}
BENCHMARK(BM_Dispatch<run_switch>)->Name("BM_DispatchSwitch");
BENCHMARK(BM_Dispatch<run_goto>)->Name("BM_DispatchComputedGoto");
BENCHMARK(BM_Dispatch<run_tail>)->Name("BM_DispatchTailCalls");

}  // namespace

BENCHMARK_MAIN();
