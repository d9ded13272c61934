// The face of a Williams tube, 32 x 32 spots, one a word address (row-major:
// row r holds words 32r..32r+31), as the monitor's `show raster`: the
// read-around record of each spot as a shade of its limit, or one tube's bits
// (tube b holds machine bit b of every word, 0 the sign). Drawn in the
// terminal (draw_raster) or as a PNG picture (raster_png.cpp).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "emulator/machine.hpp"

namespace maniac::monitor {

// What each spot shows: 0 dark to 1 (a tube's 1, or a disturbance at the
// read-around limit), kFailedSpot a spot whose read-around failed.
struct RasterFace {
  std::array<double, kMemoryWords> spot{};
  std::optional<unsigned> bit;  // the tube drawn, or none: the read-around record
  unsigned lit = 0;             // spots above 0
  unsigned failed = 0;
  std::uint64_t accesses = 0;
};
inline constexpr double kFailedSpot = -1.0;

// bit: a tube (0-39); none: the read-around record (nullopt when its
// accounting is off).
std::optional<RasterFace> raster_face(const Machine& m, std::optional<unsigned> bit);

std::string draw_raster(const Machine& m, std::optional<unsigned> bit);

// The same face as a PNG, with the rows' first words and a legend; the bytes
// of the file (the caller writes them atomically). Throws std::runtime_error
// when cairo cannot draw or encode it.
std::string raster_png(const RasterFace& face);
// Where the centre of a word's spot is in that picture, in pixels (for a reader of it: the tests).
struct PixelPoint {
  int x = 0, y = 0;
};
PixelPoint raster_png_spot(unsigned address);
struct PixelSize {
  int width = 0, height = 0;
};
PixelSize raster_png_size();

}  // namespace maniac::monitor
