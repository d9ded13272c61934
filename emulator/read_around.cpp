#include "emulator/read_around.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace maniac {

std::optional<ReadAroundPolicy> parse_read_around_policy(std::string_view name) {
  if (name == "off") return ReadAroundPolicy::Off;
  if (name == "count") return ReadAroundPolicy::Count;
  if (name == "warn") return ReadAroundPolicy::Warn;
  if (name == "stop") return ReadAroundPolicy::Stop;
  if (name == "inject") return ReadAroundPolicy::Inject;
  return std::nullopt;
}

std::string_view read_around_policy_name(ReadAroundPolicy p) {
  switch (p) {
    case ReadAroundPolicy::Off: return "off";
    case ReadAroundPolicy::Count: return "count";
    case ReadAroundPolicy::Warn: return "warn";
    case ReadAroundPolicy::Stop: return "stop";
    case ReadAroundPolicy::Inject: return "inject";
  }
  return "?";
}

ReadAround::ReadAround(const Profile& profile, ReadAroundPolicy policy, double error_rate, std::uint64_t seed)
    : policy_(policy),
      spot_period_(profile.regeneration_spot),
      limit_(profile.read_around_limit),
      error_rate_(policy == ReadAroundPolicy::Inject ? error_rate : 0),
      seed_(seed),
      rng_(seed == 0 ? 0x9e3779b97f4a7c15ull : seed) {
  spot_limit_.fill(profile.read_around_limit);
  for (std::uint32_t a : profile.weak_spots) spot_limit_[a] = profile.weak_spot_limit;
  round_.fill(-1);
  until_error_ = draw_gap();
}

// splitmix64: small, fast, and its whole state is one word we can save.
std::uint64_t ReadAround::next_random() {
  std::uint64_t z = (rng_ += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Errors at rate p per access come at geometric gaps; drawing the gap once
// saves a random number per access.
std::uint64_t ReadAround::draw_gap() {
  if (!(error_rate_ > 0)) return 0;
  if (error_rate_ >= 1) return 1;
  const double u = (static_cast<double>(next_random() >> 11) + 0.5) / 9007199254740992.0;
  const double gap = std::floor(std::log(u) / std::log1p(-error_rate_)) + 1;
  return gap > 1e18 ? std::uint64_t{1000000000000000000} : static_cast<std::uint64_t>(gap);
}

std::optional<SpotFailure> ReadAround::access(std::uint32_t address, Nanoseconds clock, std::vector<BitError>& errors) {
  ++accesses_;
  std::optional<SpotFailure> failure;
  // Spot s is regenerated at s * period + n * raster; its last visit n is the
  // raster's round if the beam has passed s in it, else the round before (-1
  // before the first). One division per access instead of one per spot.
  const Nanoseconds raster = spot_period_ * kMemoryWords;
  const std::int64_t round = clock / raster;
  const Nanoseconds into_round = clock % raster;
  const int row = static_cast<int>(address / kSide), col = static_cast<int>(address % kSide);
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      const int r = row + dr, c = col + dc;
      if ((dr == 0 && dc == 0) || r < 0 || c < 0 || r >= static_cast<int>(kSide) || c >= static_cast<int>(kSide)) continue;
      const auto spot = static_cast<std::uint32_t>(r * static_cast<int>(kSide) + c);
      const std::int64_t visit = into_round >= static_cast<Nanoseconds>(spot) * spot_period_ ? round : round - 1;
      if (visit != round_[spot]) {
        round_[spot] = visit;
        disturbed_[spot] = 0;
        failed_this_round_[spot] = false;
      }
      const std::uint32_t d = ++disturbed_[spot];
      worst_[spot] = std::max(worst_[spot], d);
      if (d > spot_limit_[spot] && !failed_this_round_[spot]) {
        failed_this_round_[spot] = true;
        ++failures_;
        if (!failure) failure = SpotFailure{spot, address, d, spot_limit_[spot]};
        if (policy_ == ReadAroundPolicy::Inject) {
          errors.push_back({spot, static_cast<unsigned>(next_random() % kWordBits)});
          ++injected_;
        }
      }
    }
  }
  if (until_error_ != 0 && --until_error_ == 0) {
    errors.push_back({address, static_cast<unsigned>(next_random() % kWordBits)});
    ++injected_;
    until_error_ = draw_gap();
  }
  return failure;
}

std::vector<ReadAround::SpotReport> ReadAround::worst_spots(std::size_t count) const {
  std::vector<SpotReport> spots;
  for (std::uint32_t a = 0; a < kMemoryWords; ++a)
    if (worst_[a] > 0) spots.push_back({a, worst_[a], spot_limit_[a]});
  std::stable_sort(spots.begin(), spots.end(), [](const SpotReport& x, const SpotReport& y) {
    return static_cast<double>(x.worst) / x.limit > static_cast<double>(y.worst) / y.limit;
  });
  if (spots.size() > count) spots.resize(count);
  return spots;
}

std::string ReadAround::report(std::size_t count) const {
  std::string out = fmt::format("read-around ({}): {} accesses, {} spot failures, {} bit errors injected\n",
                                read_around_policy_name(policy_), accesses_, failures_, injected_);
  for (const auto& s : worst_spots(count))
    out += fmt::format("  spot {:04o} (row {:2}, column {:2}): worst {:6} disturbances between regenerations, limit {}\n",
                       s.address, s.address / kSide, s.address % kSide, s.worst, s.limit);
  return out;
}

}  // namespace maniac
