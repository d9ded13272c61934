// Double precision against the 40-bit model, cycle by cycle: how far apart
// the two runs of one scene are (the divergence is reported, not hidden).
#pragma once

#include <functional>
#include <vector>

#include "sim/scene.hpp"

namespace CLI {
class App;
}

namespace maniac::sim {

struct PrecisionGap {
  int cycle = 0;
  double max_position = 0.0;  // max over points of |x_double - x_40bit| (and y)
  double max_velocity = 0.0;
  int neighbour_differences = 0;  // points whose chosen eight differ
};

// Runs the scene in both precisions for `cycles` cycles. Throws InputError if
// the scene cannot run in the 40-bit model.
std::vector<PrecisionGap> compare_precisions(const Scene& scene, int cycles,
                                             const std::function<void(const PrecisionGap&)>& each = {});

void register_compare_command(CLI::App& app);

}  // namespace maniac::sim
