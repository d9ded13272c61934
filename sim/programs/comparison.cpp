#include "sim/programs/comparison.hpp"

namespace maniac::sim {

std::uint64_t state_checksum(const Word* words, std::size_t n, std::uint64_t h) {
  for (std::size_t k = 0; k < n; ++k) {
    std::uint64_t b = bits(words[k]);
    for (int i = 0; i < 5; ++i, b >>= 8) {
      h ^= b & 0xff;
      h *= 0x100000001b3ull;
    }
  }
  return h;
}

std::uint64_t state_checksum(const std::vector<Word>& words) { return state_checksum(words.data(), words.size(), kChecksumStart); }

}  // namespace maniac::sim
