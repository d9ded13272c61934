// The face of a Williams tube, 32 x 32 spots, one a word address (row-major:
// row r holds words 32r..32r+31), drawn in the terminal as the monitor's
// `show raster`: the read-around record of each spot as a shade of its limit,
// or one tube's bits (tube b holds machine bit b of every word, 0 the sign).
#pragma once

#include <optional>
#include <string>

#include "emulator/machine.hpp"

namespace maniac::monitor {

// bit: a tube (0-39); none: the read-around record.
std::string draw_raster(const Machine& m, std::optional<unsigned> bit);

}  // namespace maniac::monitor
