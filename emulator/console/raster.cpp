#include "emulator/console/raster.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

namespace maniac::monitor {

namespace {

constexpr unsigned kSide = ReadAround::kSide;
static_assert(kSide * kSide == kMemoryWords, "one spot a word");

// Shades from none to the limit; a failed spot is X.
constexpr std::string_view kShades = " .:-=+*#%@";

std::string frame(const std::array<char, kMemoryWords>& spots) {
  std::string out = "      ";
  for (unsigned c = 0; c < kSide; c += 8) out += fmt::format("{:<8o}", c);
  out += "\n";
  for (unsigned r = 0; r < kSide; ++r) {
    out += fmt::format("{:04o} |", r * kSide);
    for (unsigned c = 0; c < kSide; ++c) out += spots[r * kSide + c];
    out += "|\n";
  }
  return out;
}

}  // namespace

std::optional<RasterFace> raster_face(const Machine& m, std::optional<unsigned> bit) {
  RasterFace face;
  face.bit = bit;
  if (bit) {
    const unsigned shift = static_cast<unsigned>(kWordBits) - 1 - *bit;
    for (unsigned a = 0; a < kMemoryWords; ++a) {
      const bool on = ((bits(m.memory[a]) >> shift) & 1) != 0;
      face.spot[a] = on ? 1.0 : 0.0;
      face.lit += on;
    }
    return face;
  }
  const ReadAround& ra = m.read_around;
  if (ra.policy() == ReadAroundPolicy::Off) return std::nullopt;
  for (const ReadAround::SpotReport& s : ra.worst_spots(kMemoryWords)) {
    face.spot[s.address] = s.limit ? std::min(1.0, static_cast<double>(s.worst) / s.limit) : 1.0;
    face.lit += face.spot[s.address] > 0;
  }
  for (unsigned a = 0; a < kMemoryWords; ++a)
    if (ra.failed(a)) {
      face.spot[a] = kFailedSpot;
      ++face.failed;
    }
  face.accesses = ra.accesses();
  return face;
}

std::string draw_raster(const Machine& m, std::optional<unsigned> bit) {
  const std::optional<RasterFace> face = raster_face(m, bit);
  if (!face) return "read-around accounting is off (set readaround count); `show raster BIT` draws a tube's bits\n";
  std::array<char, kMemoryWords> spots{};
  if (bit) {
    for (unsigned a = 0; a < kMemoryWords; ++a) spots[a] = face->spot[a] > 0 ? '#' : '.';
    return fmt::format("tube {} (machine bit {} of every word{}): # a 1, . a 0; {} of {} spots lit\n", *bit, *bit,
                       *bit == 0 ? ", the sign" : "", face->lit, kMemoryWords) +
           frame(spots);
  }
  for (unsigned a = 0; a < kMemoryWords; ++a) {
    const double share = face->spot[a];
    if (share == kFailedSpot) {
      spots[a] = 'X';
      continue;
    }
    const auto shade = static_cast<std::size_t>(share * static_cast<double>(kShades.size() - 1) + 0.999999);
    spots[a] = kShades[std::min(shade, kShades.size() - 1)];
  }
  return fmt::format("read-around: each spot's worst disturbance between regenerations as a share of its limit,\n"
                     "'{}' none, then '{}' up to '@' at the limit; X failed ({} spots). {} accesses.\n",
                     kShades[0], kShades.substr(1, kShades.size() - 2), face->failed, face->accesses) +
         frame(spots);
}

}  // namespace maniac::monitor
