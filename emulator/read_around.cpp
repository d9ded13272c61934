#include "emulator/read_around.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
      raster_(profile.regeneration_spot * kMemoryWords),
      limit_(profile.read_around_limit),
      error_rate_(policy == ReadAroundPolicy::Inject ? error_rate : 0),
      seed_(seed),
      rng_(seed == 0 ? 0x9e3779b97f4a7c15ull : seed) {
  spot_limit_.fill(profile.read_around_limit);
  for (std::uint32_t a : profile.weak_spots) spot_limit_[a] = profile.weak_spot_limit;
  round_.fill(-1);
  lane_limit_.fill(kLaneRoom);
  for (std::uint32_t s = 0; s < kMemoryWords; ++s) lane_limit_[lane_of(s)] = static_cast<std::uint16_t>(std::min(spot_limit_[s], kLaneRoom));
  thr_.fill(std::numeric_limits<Nanoseconds>::min());
  mark_gap_ = std::max<Nanoseconds>(1, raster_ / 8);
  least_limit_ = std::min(*std::min_element(spot_limit_.begin(), spot_limit_.end()), kLaneRoom);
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

namespace {
std::int64_t floor_div(std::int64_t x, std::int64_t y) { return x / y - (x % y < 0); }
}  // namespace

// Spot s is regenerated at s * period + n * raster: an access at `clock`
// finds it in round floor((clock - s * period) / raster) (-1 before its first
// visit). Row q's spots are passed together, from q * 32 * period into a round
// to 31 periods later.

// A spot's lane and spill closed as its record: the round it counted, the
// count, whether it failed in it; and its worst so far.
[[gnu::always_inline]] inline void ReadAround::fold(std::uint32_t s, std::int64_t round) {
  std::uint16_t& lane = lanes_[lane_of(s)];
  const std::uint32_t n = lane + spill_[s];
  if (n == 0) return;
  folded_[s / kSide] &= ~(std::uint32_t{1} << (s % kSide));  // its record is this one now, not its row's last fold's
  worst_[s] = std::max(worst_[s], n);
  disturbed_[s] = n;
  round_[s] = round;
  failed_[s] = failed_lanes_[lane_of(s)] != 0;
  lane = 0;
  spills_ -= spill_[s] != 0;
  spill_[s] = 0;
  failed_lanes_[lane_of(s)] = 0;
}

// The row's spots closed in `round`, but for the `keep` columns: only those
// with a count, found 32 lanes at a time. Without spills the fold is kept as
// the row's last (its counts as they are, the worst by lanes): the spots of
// the previous fold not counted in this one take their records out of it
// first (few: a row's counted spots change little from round to round).
void ReadAround::fold_row(unsigned row, std::int64_t round, std::uint32_t keep) {
  const std::uint32_t first = row * kSide;
  std::uint16_t* const lanes = &lanes_[lane_of(first)];
  std::uint32_t counted = 0;
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128();
  const auto load = [](const std::uint16_t* p) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)); };
  const auto store = [](std::uint16_t* p, __m128i v) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), v); };
  // A count packed to a byte stays non-zero (signed saturation), so one byte compare a lane.
  const __m128i low = _mm_packs_epi16(load(lanes), load(lanes + 8)), high = _mm_packs_epi16(load(lanes + 16), load(lanes + 24));
  counted = ~(static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(low, zero))) |
              static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(high, zero))) << 16);
  if (spills_ == 0) [[likely]] {
    const std::uint32_t folding = counted & ~keep;
    if (folding == 0) return;
    const std::uint32_t leaving = folded_[row] & ~folding;
    if (leaving != 0) {  // their records out of the row's last fold, into their own
      const std::int64_t last = fold_round_[row];
      const std::uint32_t last_failed = fold_failed_[row];
      for (std::uint32_t m = leaving; m != 0; m &= m - 1) {
        const auto c = static_cast<unsigned>(std::countr_zero(m));
        disturbed_[first + c] = fold_counts_[first + c];
        round_[first + c] = last;
        failed_[first + c] = static_cast<std::uint8_t>((last_failed >> c) & 1);
      }
    }
    std::uint16_t* const failed = &failed_lanes_[lane_of(first)];
    std::uint16_t* const worst = &worst_lanes_[lane_of(first)];
    std::uint32_t failed_bits = 0;
    if (keep == 0) {  // the whole row: no mask (a spot with no count has none to fold, and no failure in its round)
      for (unsigned k = 0; k < kSide; k += 8) {
        const __m128i n = load(lanes + k), f = load(failed + k), w = load(worst + k);
        store(&fold_counts_[first + k], n);
        store(lanes + k, zero);
        store(failed + k, zero);
        store(worst + k, _mm_adds_epu16(w, _mm_subs_epu16(n, w)));  // the larger, unsigned
        failed_bits |= (static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_packs_epi16(f, zero))) & 0xff) << k;
      }
      folded_[row] = folding;
      fold_failed_[row] = failed_bits;
      fold_round_[row] = round;
      return;
    }
    const __m128i bits = _mm_setr_epi16(1, 2, 4, 8, 16, 32, 64, 128);
    for (unsigned k = 0; k < kSide; k += 8) {
      const __m128i m = _mm_cmpeq_epi16(_mm_and_si128(_mm_set1_epi16(static_cast<short>((folding >> k) & 0xff)), bits), bits);
      const __m128i n = load(lanes + k), f = load(failed + k), w = load(worst + k);
      store(&fold_counts_[first + k], n);  // read only for the folded spots
      store(lanes + k, _mm_andnot_si128(m, n));
      store(failed + k, _mm_andnot_si128(m, f));
      store(worst + k, _mm_adds_epu16(w, _mm_subs_epu16(_mm_and_si128(n, m), w)));  // the larger, unsigned
      failed_bits |= (static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_packs_epi16(_mm_and_si128(f, m), zero))) & 0xff) << k;
    }
    folded_[row] = folding;
    fold_failed_[row] = failed_bits;
    fold_round_[row] = round;
    return;
  }
#else
  for (unsigned c = 0; c < kSide; ++c) counted |= static_cast<std::uint32_t>(lanes[c] != 0) << c;
#endif
  for (unsigned c = 0; c < kSide; ++c) counted |= static_cast<std::uint32_t>(spill_[first + c] != 0) << c;
  for (std::uint32_t m = counted & ~keep; m != 0; m &= m - 1) fold(first + static_cast<unsigned>(std::countr_zero(m)), round);
}

// Row `row` as it must be for an access at `clock` in `column` or a column
// beside it. A round of the regenerator finished over the row since it was
// last brought up to date is folded (pass_over(), out of line: once a round);
// in a round in progress over the row, the spots the regenerator has passed
// of the three columns are folded one by one (the row's early columns).
// Returns the clock before which the row needs nothing more: its next
// round's start, or `clock` while one is in progress over it.
[[gnu::always_inline]] inline Nanoseconds ReadAround::bring_up_to_date(unsigned row, unsigned column, Nanoseconds clock) {
  if (clock < start_[row]) return start_[row];
  if (clock >= start_[row] + static_cast<Nanoseconds>(kSide - 1) * spot_period_) [[unlikely]] {
    pass_over(row, clock);
    if (clock < start_[row]) return start_[row];
  }
  // The columns the regenerator has passed: 0 to into / period (at most 30, in the pass).
  const auto to = static_cast<unsigned>((clock - start_[row]) / spot_period_);
  const std::uint32_t near = (std::uint32_t{7} << column >> 1) & ((std::uint32_t{2} << to) - 1);  // the column and those beside it
  std::uint32_t passed = near & ~early_[row];
  early_[row] |= passed;
  for (; passed != 0; passed &= passed - 1) fold(row * kSide + static_cast<unsigned>(std::countr_zero(passed)), lane_round_[row]);
  if (later_[row]) [[unlikely]] reseed(row);
  return clock;
}

void ReadAround::pass_over(unsigned row, Nanoseconds clock) {
  const Nanoseconds span = static_cast<Nanoseconds>(kSide - 1) * spot_period_;
  Nanoseconds start = start_[row];  // round lane_round_ + 1's pass over the row
  std::int64_t l = lane_round_[row];
  fold_row(row, l, early_[row]);
  early_[row] = 0;
  ++l;
  start += raster_;
  if (clock >= start + span) {  // more rounds went by
    fold_row(row, l, 0);
    const Nanoseconds first = static_cast<Nanoseconds>(row * kSide) * spot_period_;
    l = floor_div(clock - first - span, raster_);
    start = (l + 1) * raster_ + first;
  }
  lane_round_[row] = l;
  start_[row] = start;
  if (later_[row]) [[unlikely]] reseed(row);
}

// A spot with no count whose record is of the round its lane is now in
// takes the record back as its count (its next disturbance adds to it, as
// the model has it); records of later rounds (left by a clock gone back) are
// looked at again as the row's rounds go on.
void ReadAround::reseed(unsigned row) {
  bool later = false;
  for (unsigned c = 0; c < kSide; ++c) {
    const std::uint32_t s = row * kSide + c;
    const std::int64_t l = lane_round(s);
    if (count(s) == 0 && record_round(s) == l && record_disturbed(s) != 0) {
      spill_[s] = record_disturbed(s);
      ++spills_;
      failed_lanes_[lane_of(s)] = record_failed(s) ? 0xffff : 0;
      budget_ = granted_ = 0;  // counts grew: the budget counted again
    }
    later |= record_round(s) > l;
  }
  later_[row] = later;
}

// Every count closed as a record, then the records of spots still in the
// same round at `clock` taken back as counts: the start after a new model,
// a loaded state, or a clock gone back (a spot's count starts again in any
// round that is not its last).
void ReadAround::rebase(Nanoseconds clock) {
  for (std::uint32_t s = 0; s < kMemoryWords; ++s) fold(s, lane_round(s));
  for (unsigned row = 0; row < kSide; ++row) {
    const Nanoseconds first = static_cast<Nanoseconds>(row * kSide) * spot_period_;
    const std::int64_t l = floor_div(clock - first - static_cast<Nanoseconds>(kSide - 1) * spot_period_, raster_);
    lane_round_[row] = l;
    start_[row] = (l + 1) * raster_ + first;
    early_[row] = 0;
    for (unsigned c = 0; c < kSide; ++c)
      if (floor_div(clock - first - static_cast<Nanoseconds>(c) * spot_period_, raster_) != l) early_[row] |= std::uint32_t{1} << c;
    reseed(row);
  }
  thr_.fill(std::numeric_limits<Nanoseconds>::min());
  budget_ = granted_ = 0;
  marks_ = 0;
  rebase_due_ = false;
}

bool ReadAround::advance(std::uint32_t address, Nanoseconds clock) {
  settle();
  if (rebase_due_) rebase(clock);
  now_ = clock;
  mark(clock);
  const unsigned row = address / kSide, column = address % kSide;
  Nanoseconds thr = bring_up_to_date(row, column, clock);
  if (row > 0) thr = std::min(thr, bring_up_to_date(row - 1, column, clock));
  if (row + 1 < kSide) thr = std::min(thr, bring_up_to_date(row + 1, column, clock));
  thr_[row] = thr;
  if (budget_ == 0) return false;
  --budget_;
  add_neighbours(address);
  return true;
}

// The budget: the accesses certain to make no spot fail (a spot below its
// limit takes its limit less its count before it can fail; one failed in its
// round cannot fail again in it, and a new round gives it its whole limit
// back), no lane carry (lanes at half their range moved to the spill, the
// border cleared), and fewer than those to the next random bit error.
void ReadAround::count_budget() {
  for (unsigned c = 0; c < kStride; ++c) lanes_[c] = lanes_[(kSide + 1) * kStride + c] = 0;
  for (unsigned q = 1; q <= kSide; ++q) {
    lanes_[q * kStride] = 0;
    for (unsigned c = kSide + 1; c < kStride; ++c) lanes_[q * kStride + c] = 0;
  }
  // Without a count resumed from a record (spills), none is more than the
  // accesses since the newest mark a raster old: the least limit less those is
  // a budget, without looking at a count (unless it is small: then the counts).
  mark(now_);
  if (spills_ == 0) {
    for (unsigned k = 1; k <= std::min(marks_, kMarks); ++k) {
      const unsigned i = (marks_ - k) % kMarks;
      if (now_ - mark_clock_[i] < raster_) continue;
      const std::uint64_t since = accesses_ - mark_accesses_[i];
      if (since + kLeastBudget >= least_limit_) break;
      std::uint64_t budget = least_limit_ - since;
      if (until_error_ != 0) budget = std::min(budget, until_error_ - 1);
      budget_ = granted_ = static_cast<std::int64_t>(budget);
      return;
    }
  }
  // Eight lanes at a time (SSE2's width; GCC's vector extensions, portable):
  // the least of the limit (at most kLaneRoom) less the count, or the limit
  // of a spot failed in its round; and the largest count, for the spill.
  using Lanes8 = std::uint16_t __attribute__((vector_size(16)));
  Lanes8 least{}, most{};
  least = least + std::uint16_t{kLaneRoom};
  for (unsigned i = 0; i < kLanes; i += 8) {
    Lanes8 n, limit, failed;
    std::memcpy(&n, &lanes_[i], sizeof n);
    std::memcpy(&limit, &lane_limit_[i], sizeof limit);
    std::memcpy(&failed, &failed_lanes_[i], sizeof failed);
    const Lanes8 counted = n & ~failed;
    const Lanes8 left = limit > counted ? limit - counted : Lanes8{};
    least = left < least ? left : least;
    most = n > most ? n : most;
  }
  std::uint32_t room = kLaneRoom, top = 0;
  for (unsigned k = 0; k < 8; ++k) {
    room = std::min<std::uint32_t>(room, least[k]);
    top = std::max<std::uint32_t>(top, most[k]);
  }
  if (top > kLaneRoom || spills_ != 0) {  // rare: a count past half a lane, or one resumed from a record
    for (std::uint32_t s = 0; s < kMemoryWords; ++s) {
      std::uint16_t& lane = lanes_[lane_of(s)];
      if (lane > kLaneRoom) {
        spills_ += spill_[s] == 0;
        spill_[s] += lane;
        lane = 0;
      }
      if (spill_[s] != 0 && failed_lanes_[lane_of(s)] == 0) {
        const std::int64_t left = static_cast<std::int64_t>(spot_limit_[s]) - count(s);
        room = static_cast<std::uint32_t>(std::clamp<std::int64_t>(left, 0, room));
      }
    }
  }
  std::uint64_t budget = room;
  if (until_error_ != 0) budget = std::min(budget, until_error_ - 1);
  budget_ = granted_ = static_cast<std::int64_t>(budget);
}

// The access with every test, as the model has always made it; then the budget again.
std::optional<SpotFailure> ReadAround::access_exact(std::uint32_t address, std::vector<BitError>& errors) {
  ++accesses_;
  std::optional<SpotFailure> failure;
  const int row = static_cast<int>(address / kSide), col = static_cast<int>(address % kSide);
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      const int r = row + dr, c = col + dc;
      if ((dr == 0 && dc == 0) || r < 0 || c < 0 || r >= static_cast<int>(kSide) || c >= static_cast<int>(kSide)) continue;
      const auto spot = static_cast<std::uint32_t>(r * static_cast<int>(kSide) + c);
      ++lanes_[lane_of(spot)];
      const std::uint32_t d = count(spot);
      if (d > spot_limit_[spot] && failed_lanes_[lane_of(spot)] == 0) {
        failed_lanes_[lane_of(spot)] = 0xffff;
        ++failures_;
        if (!failure) failure = SpotFailure{spot, address, d, spot_limit_[spot]};
        if (policy_ == ReadAroundPolicy::Inject) {
          errors.push_back({spot, static_cast<unsigned>(next_random() % kWordBits)});
          ++injected_;
        }
      }
    }
  if (until_error_ != 0 && --until_error_ == 0) random_error(address, errors);
  count_budget();
  return failure;
}

void ReadAround::random_error(std::uint32_t address, std::vector<BitError>& errors) {
  errors.push_back({address, static_cast<unsigned>(next_random() % kWordBits)});
  ++injected_;
  until_error_ = draw_gap();
}

bool ReadAround::operator==(const ReadAround& o) const {
  if (policy_ != o.policy_ || spot_period_ != o.spot_period_ || limit_ != o.limit_ || failures_ != o.failures_ ||
      accesses() != o.accesses() || injected_ != o.injected_ || error_rate_ != o.error_rate_ || seed_ != o.seed_ ||
      rng_ != o.rng_ || until_error() != o.until_error())
    return false;
  for (std::uint32_t s = 0; s < kMemoryWords; ++s)
    if (spot_limit_[s] != o.spot_limit_[s] || round(s) != o.round(s) || disturbed(s) != o.disturbed(s) ||
        worst(s) != o.worst(s) || failed(s) != o.failed(s))
      return false;
  return true;
}

std::vector<ReadAround::SpotReport> ReadAround::worst_spots(std::size_t count) const {
  std::vector<SpotReport> spots;
  for (std::uint32_t a = 0; a < kMemoryWords; ++a)
    if (worst(a) > 0) spots.push_back({a, worst(a), spot_limit_[a]});
  std::stable_sort(spots.begin(), spots.end(), [](const SpotReport& x, const SpotReport& y) {
    return static_cast<double>(x.worst) / x.limit > static_cast<double>(y.worst) / y.limit;
  });
  if (spots.size() > count) spots.resize(count);
  return spots;
}

std::string ReadAround::report(std::size_t count) const {
  std::string out = fmt::format("read-around ({}): {} accesses, {} spot failures, {} bit errors injected\n",
                                read_around_policy_name(policy_), accesses(), failures_, injected_);
  for (const auto& s : worst_spots(count))
    out += fmt::format("  spot {:04o} (row {:2}, column {:2}): worst {:6} disturbances between regenerations, limit {}\n",
                       s.address, s.address / kSide, s.address % kSide, s.worst, s.limit);
  return out;
}

}  // namespace maniac
