// A historical program run on the emulator, set beside the native 40-bit model
// (which it must match word for word) and the double-precision reference
// (which it is measured against). Both programs (neighbour, Jacobian) report
// in this shape, so `maniac compare`, the traces and the report read one thing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emulator/machine.hpp"
#include "emulator/run_report.hpp"

namespace maniac::sim {

struct CycleComparison {
  int cycle = 0;
  // Emulator against the native 40-bit model: every state word (positions,
  // velocities, and whatever else the program keeps between cycles).
  std::size_t state_words = 0;
  std::size_t differing_words = 0;
  Word e1 = 0, e2 = 0;              // as the machine printed them
  double e1_emulated = 0, e2_emulated = 0;
  double e1_double = 0, e2_double = 0;
  double max_position_gap = 0;      // emulator against double, in lattice spacings
  Nanoseconds machine_time = 0;     // this cycle's
  std::uint64_t orders = 0;         // this cycle's
  std::uint64_t state_checksum = 0; // of the machine's memory and drum at the end of the cycle
};

struct ProgramComparison {
  std::string program;  // "neighbour" or "jacobian"
  std::string scene;
  std::string profile;
  std::vector<CycleComparison> cycles;
  Breakdown breakdown;                 // the whole run
  std::vector<SectionTime> sections;   // by the program's sec_NAME labels
  std::size_t williams_words = 0;      // words of the image used
  std::size_t drum_words = 0;          // drum words the program uses
  std::uint64_t read_around_failures = 0;
  std::string read_around_report;
  double reported_minutes_per_cycle = 0;  // LA-1557: 3 (neighbour), 2 (Jacobian)
};

// FNV-1a over the 40-bit patterns: a short fingerprint of a machine state.
std::uint64_t state_checksum(const std::vector<Word>& words);
// The same of words[0, n) continued from `h` (the checksum so far; the start:
// kChecksumStart): a state in two pieces, memory then drum, without copying them into one.
inline constexpr std::uint64_t kChecksumStart = 0xcbf29ce484222325ull;
std::uint64_t state_checksum(const Word* words, std::size_t n, std::uint64_t h);

}  // namespace maniac::sim
