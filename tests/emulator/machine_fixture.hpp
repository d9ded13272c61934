// Helpers shared by the emulator tests, the case generator and the benchmark:
// building orders and programs, loading them, a seeded random source, and the
// machine's state in the reference model's terms. No GoogleTest in here.
#pragma once

#include <cstdint>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "emulator/machine.hpp"
#include "emulator/orders.hpp"
#include "emulator/profile.hpp"
#include "emulator/word.hpp"
#include "tests/emulator/reference_model.hpp"

namespace maniac::test {

inline constexpr Order O(Op op, unsigned address = 0) {
  return {static_cast<std::uint8_t>(op), static_cast<std::uint16_t>(address)};
}
inline constexpr Order raw(unsigned code, unsigned address) {
  return {static_cast<std::uint8_t>(code), static_cast<std::uint16_t>(address)};
}
inline constexpr Word W(Order left, Order right = O(Op::Halt)) { return make_word(left, right); }
inline constexpr std::uint32_t L(unsigned word) { return 2 * word; }      // slot of a left order
inline constexpr std::uint32_t Rt(unsigned word) { return 2 * word + 1; }  // slot of a right order
inline constexpr Nanoseconds us(std::int64_t microseconds) { return microseconds * 1000; }

// The shipped profiles (read once).
inline const Profile& ias() {
  static const Profile p = find_profile("ias");
  return p;
}
inline const Profile& maniac_profile() {
  static const Profile p = find_profile("maniac");
  return p;
}

// A profile whose every class time is different from every other, so an
// order charged under the wrong class shows; data-dependent multiply on.
inline Profile distinct_profile() {
  Profile p = ias();
  p.name = "distinct";
  p.fetch = 24'000;
  p.add_type = 62'000;
  p.multiply = 713'000;
  p.multiply_per_one_bit = 7'000;
  p.divide = 750'000;
  p.transfer = 25'000;
  p.store = 63'000;
  p.address_store = 61'000;
  p.shift = 23'000;
  p.shift_per_place = 6'000;
  p.halt = 1'000;
  p.drum_order = 64'000;
  p.tape_word = 40'000'000;
  p.printer_char = 100'000'000;
  p.printer_line = 200'000'000;
  p.drum_words = 2048;
  p.drum_words_per_track = 32;
  p.drum_revolution = 16'000'000;
  p.drum_word = 500'000;
  return p;
}

// splitmix64: the tests' one random source (seeded, reproducible).
inline std::uint64_t mix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
struct Rng {
  std::uint64_t state;
  explicit Rng(std::uint64_t seed) : state(seed) {}
  std::uint64_t next() { return mix64(state++ * 0x2545F4914F6CDD1Dull); }
  std::uint64_t below(std::uint64_t n) { return next() % n; }
  bool coin() { return next() & 1; }
  // A word from a mix of uniform patterns, edge values and numbers of every size.
  Word word() {
    switch (below(8)) {
      case 0: {
        static constexpr Word edges[] = {0, 1, -1, kWordMin, kWordMax, kWordMin + 1, Word{1} << 38, -(Word{1} << 38),
                                         (Word{1} << 38) - 1, -(Word{1} << 38) + 1, 2, -2};
        return edges[below(std::size(edges))];
      }
      case 1:
      case 2: {  // any size: a random pattern shifted down, either sign
        const Word m = static_cast<Word>(next() & ((std::uint64_t{1} << 39) - 1)) >> below(40);
        return coin() ? -m : m;
      }
      default: return from_bits(next());
    }
  }
};

// A program: words at addresses, and where control starts.
inline Image image_of(const std::map<unsigned, Word>& words, std::uint32_t start_slot = 0) {
  Image im;
  for (const auto& [address, w] : words) im.set(address, w);
  im.start_word = start_slot / 2;
  im.start_right = start_slot % 2 == 1;
  return im;
}
inline std::unique_ptr<Machine> machine(const Profile& p = ias()) { return std::make_unique<Machine>(p); }
// A right start_slot is taken as a run resumed there, its word already
// fetched (as after a stop), so one order's own time can be measured; an
// image that starts at a right order pays that fetch when loaded.
inline std::unique_ptr<Machine> load(const std::map<unsigned, Word>& words, std::uint32_t start_slot = 0,
                                     const Profile& p = ias()) {
  auto m = machine(p);
  m->load(image_of(words, start_slot - start_slot % 2));
  m->control = start_slot;
  return m;
}
inline Stop run_all(Machine& m, std::uint64_t max_orders = 50'000'000) { return m.run({max_orders, 0}); }

// Sums n words at `array` into `sum` by rewriting the right address of its own
// ADD each time round (no index registers). Runs 11 n + 1 orders.
//   0: LOAD sum    | ADD array+i     <- the right address walks
//   1: STOR sum    | LOAD ptr
//   2: ADD one     | STOR ptr
//   3: STAR 0      | LOAD count
//   4: SUB one     | STOR count
//   5: JGEL 0      | HALT
struct SumLoop {
  static constexpr unsigned kSum = 0100, kPtr = 0101, kOne = 0102, kCount = 0103, kArray = 0200;
  static std::map<unsigned, Word> program(const std::vector<Word>& values) {
    std::map<unsigned, Word> w{
        {0, W(O(Op::Load, kSum), O(Op::Add, kArray))},
        {1, W(O(Op::Store, kSum), O(Op::Load, kPtr))},
        {2, W(O(Op::Add, kOne), O(Op::Store, kPtr))},
        {3, W(O(Op::StoreAddrRight, 0), O(Op::Load, kCount))},
        {4, W(O(Op::Sub, kOne), O(Op::Store, kCount))},
        {5, W(O(Op::JumpPlusLeft, 0), O(Op::Halt))},
        {kSum, 0},
        {kPtr, kArray},
        {kOne, 1},
        {kCount, static_cast<Word>(values.size()) - 1},
    };
    for (std::size_t i = 0; i < values.size(); ++i) w[kArray + static_cast<unsigned>(i)] = values[i];
    return w;
  }
};

// A loop shaped like a particle program's inner loop, that never halts: for
// each of n particles, x += v; if |x| >= wall then v = -v; a multiply and a
// divide on x; then the pointers advance and every address field that names
// x[i] or v[i] is rewritten with STAL/STAR. After the last particle the
// pointers go back to the first. Order mix: loads, adds, subtracts, an
// absolute value, a conditional jump, a multiply, a divide, stores and
// address-modifying stores. Start at slot L(kNext).
struct ParticleLoop {
  static constexpr unsigned kX = 0400, kV = 0500;
  static constexpr unsigned kPx = 0700, kPv = 0701, kCount = 0702, kOne = 0703, kWall = 0704, kHalf = 0705,
                            kDivisor = 0706, kTmp = 0707, kPx0 = 0710, kPv0 = 0711, kN = 0712;
  static constexpr unsigned kA = 0, kB = 1, kC = 2, kD = 3, kE = 4, kE2 = 5, kF = 6, kF2 = 7, kNext = 010;
  static std::map<unsigned, Word> program(unsigned n, std::uint64_t seed) {
    std::map<unsigned, Word> w{
        {kA, W(O(Op::Load, kX), O(Op::Add, kV))},            // A = x + v
        {kB, W(O(Op::Store, kX), O(Op::LoadAbs, kX))},       // x = A; A = |x|
        {kC, W(O(Op::Sub, kWall), O(Op::JumpPlusLeft, kF))}, // |x| - wall >= 0: reflect
        {kD, W(O(Op::LoadR, kHalf), O(Op::Mul, kX))},        // A:R = x / 2
        {kE, W(O(Op::Div, kDivisor), O(Op::RToA))},          // R = (x/2) / 0.75
        {kE2, W(O(Op::Store, kTmp), O(Op::JumpLeft, kNext))},
        {kF, W(O(Op::LoadNeg, kV), O(Op::Store, kV))},       // v = -v
        {kF2, W(O(Op::JumpLeft, kD), O(Op::Halt))},
        {kNext + 0, W(O(Op::Load, kPx), O(Op::Add, kOne))},
        {kNext + 1, W(O(Op::Store, kPx), O(Op::StoreAddrLeft, kA))},
        {kNext + 2, W(O(Op::StoreAddrLeft, kB), O(Op::StoreAddrRight, kB))},
        {kNext + 3, W(O(Op::StoreAddrRight, kD), O(Op::Load, kPv))},
        {kNext + 4, W(O(Op::Add, kOne), O(Op::Store, kPv))},
        {kNext + 5, W(O(Op::StoreAddrRight, kA), O(Op::StoreAddrLeft, kF))},
        {kNext + 6, W(O(Op::StoreAddrRight, kF), O(Op::Load, kCount))},
        {kNext + 7, W(O(Op::Sub, kOne), O(Op::Store, kCount))},
        {kNext + 8, W(O(Op::JumpPlusLeft, kA), O(Op::Load, kPx0))},
        {kNext + 9, W(O(Op::Store, kPx), O(Op::Load, kPv0))},
        {kNext + 10, W(O(Op::Store, kPv), O(Op::Load, kN))},
        {kNext + 11, W(O(Op::Store, kCount), O(Op::JumpLeft, kNext))},
        {kPx, kX - 1}, {kPv, kV - 1}, {kCount, n}, {kOne, 1},
        {kWall, Word{3} << 36},     // 0.375
        {kHalf, Word{1} << 38},     // 0.5
        {kDivisor, Word{3} << 37},  // 0.75
        {kPx0, kX - 1}, {kPv0, kV - 1}, {kN, n},
    };
    Rng rng(seed);
    for (unsigned i = 0; i < n; ++i) {
      w[kX + i] = static_cast<Word>(rng.below(std::uint64_t{1} << 38)) - (Word{1} << 37);  // |x| < 0.25
      w[kV + i] = static_cast<Word>(rng.below(std::uint64_t{1} << 30)) - (Word{1} << 29);  // |v| < 2^-10
    }
    return w;
  }
};

// The machine's architectural state in the reference model's terms.
inline ref::State ref_state_of(const Machine& m) {
  ref::State s;
  for (unsigned i = 0; i < kMemoryWords; ++i) s.mem[i] = bits(m.memory[i]);
  s.a = bits(m.a);
  s.r = bits(m.r);
  s.control = m.control;
  s.overflow = m.overflow;
  s.stop_on_overflow = m.stop_on_overflow;
  s.clock = m.clock;
  s.orders = m.orders;
  for (Word w : m.drum.words) s.drum.push_back(bits(w));
  for (Word w : m.tape.words) s.tape.push_back(bits(w));
  s.tape_position = m.tape.position;
  s.printed = m.printer.output;
  return s;
}

// The machine's stop as the reference names it (limits are "none": still running).
inline ref::Stop ref_stop_of(StopReason r) {
  switch (r) {
    case StopReason::Halt: return ref::Stop::Halt;
    case StopReason::IllegalOrder: return ref::Stop::Illegal;
    case StopReason::DivideCheck: return ref::Stop::DivideCheck;
    case StopReason::Overflow: return ref::Stop::Overflow;
    case StopReason::AddressOutOfRange: return ref::Stop::Address;
    case StopReason::DrumAddressOutOfRange: return ref::Stop::DrumAddress;
    case StopReason::TapeEnd: return ref::Stop::TapeEnd;
    default: return ref::Stop::None;
  }
}

// FNV-1a over 40-bit patterns, 5 bytes each, least significant first.
template <typename Range>
std::uint64_t hash_words(const Range& words) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (auto w : words) {
    const std::uint64_t b = static_cast<std::uint64_t>(w) & kWordMask;
    for (int i = 0; i < 5; ++i) {
      h ^= (b >> (8 * i)) & 0xFF;
      h *= 0x100000001b3ull;
    }
  }
  return h;
}

}  // namespace maniac::test
