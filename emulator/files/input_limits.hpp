// The largest file of each format that read_file takes (emulator/files/atomic_file.hpp),
// so that a wrong or endless file is refused before any of it is read. Each
// is far above what its format holds in use, and far below what would
// exhaust a machine's memory (docs/reliability.md, "Inputs").
#pragma once

#include "emulator/files/atomic_file.hpp"

namespace maniac {

inline constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;
// 1,024 words and their symbols: a few hundred kilobytes in practice.
inline constexpr FileLimit kImageFile{"a memory image", 16 * kMiB};
// About 16 million words of 15 bytes a line.
inline constexpr FileLimit kTapeFile{"a tape", 256 * kMiB};
// At most 2^20 words (the drum address of the control word is 20 bits).
inline constexpr FileLimit kDrumFile{"a drum file", 64 * kMiB};
// Memory, drum, tape, printer text and the ledger of one machine.
inline constexpr FileLimit kStateFile{"a saved state", 512 * kMiB};
inline constexpr FileLimit kProfileFile{"a machine profile", 1 * kMiB};
inline constexpr FileLimit kSceneFile{"a scene", 16 * kMiB};
inline constexpr FileLimit kMonitorScript{"a monitor script", 16 * kMiB};
// A native run of up to 10^7 cycles and its fields.
inline constexpr FileLimit kCheckpointFile{"a native checkpoint", 4096 * kMiB};

}  // namespace maniac
