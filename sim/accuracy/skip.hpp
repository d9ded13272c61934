// `maniac bench skip`: what each optional feature costs, on against off,
// measured in one run as ratios against a baseline timed alongside it
// (interleaved rounds, the smallest time of each kept). Sim features through
// the stepping plan, the emulator's through the public Machine API only.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "emulator/cli.hpp"

namespace maniac::accuracy {

struct Variant {
  std::string feature, state;      // e.g. "gravity", "on" / "off"
  std::function<void()> prepare;   // untimed setup of one trial
  std::function<void()> trial;     // the timed work
};

struct Ratio {
  std::string group, feature, state;
  double seconds = 0;  // the smallest trial
  double ratio = 0;    // against the group's baseline
};

// Times `baseline` and every variant in `rounds` interleaved rounds. The
// first returned row is the baseline against a second copy of itself: the
// noise level of the ratios.
std::vector<Ratio> measure_ratios(const std::string& group, const Variant& baseline, const std::vector<Variant>& variants, int rounds);

std::vector<Ratio> sim_feature_ratios(int rounds, int cycles);
std::vector<Ratio> emulator_feature_ratios(int rounds, int cycles);

void register_skip_command(CLI::App& bench);

}  // namespace maniac::accuracy
