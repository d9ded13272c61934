// Williams-tube read-around: every access to a spot disturbs the charge of the
// spots around it, and only regeneration restores them. The model counts, for
// each spot of the 32 x 32 raster (address a at row a / 32, column a % 32), the
// accesses to its eight neighbours since the regenerator last visited it. The
// regenerator visits one spot every `regeneration_spot`, in address order.
// A spot disturbed more than its limit before its next visit has failed.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "emulator/orders.hpp"
#include "emulator/profile.hpp"

namespace maniac {

enum class ReadAroundPolicy : std::uint8_t {
  Off,     // no accounting (the fast loop)
  Count,   // count and report
  Warn,    // count, report and warn once per failing spot
  Stop,    // stop the machine at the first failure
  Inject,  // a failing spot loses a bit; and random bit errors at `error_rate` per access
};
std::optional<ReadAroundPolicy> parse_read_around_policy(std::string_view name);
std::string_view read_around_policy_name(ReadAroundPolicy p);

struct SpotFailure {
  std::uint32_t spot;     // the address whose charge failed
  std::uint32_t culprit;  // the address whose access pushed it over
  std::uint32_t disturbances;
  std::uint32_t limit;
};

// A bit error the machine must apply to its memory.
struct BitError {
  std::uint32_t address;
  unsigned bit;  // machine numbering: 0 is the sign
};

class ReadAround {
 public:
  static constexpr unsigned kSide = 32;

  ReadAround() = default;
  ReadAround(const Profile& profile, ReadAroundPolicy policy, double error_rate = 0, std::uint64_t seed = 1);

  ReadAroundPolicy policy() const { return policy_; }
  double error_rate() const { return error_rate_; }
  std::uint64_t seed() const { return seed_; }
  // The same policy, rate and seed, with every count cleared: a fresh start.
  ReadAround restarted(const Profile& profile) const { return ReadAround(profile, policy_, error_rate_, seed_); }

  // Accounts for one access to `address` at time `clock`. Returns a failure
  // if one of its neighbours went over its limit by it. Bit errors to apply
  // (Inject) are appended to `errors`. Clocks may go back (a new start).
  std::optional<SpotFailure> access(std::uint32_t address, Nanoseconds clock, std::vector<BitError>& errors) {
    clock_at(clock);
    if (access_quick(address, clock)) return std::nullopt;
    return access_slow(address, clock, errors);
  }

  // The cheap path, for the order loop (whose clock never goes back within a
  // run; clock_at() is told the clock before and after each run): false, with nothing
  // counted, when the access needs access(). The counts are 16-bit lanes of
  // a padded raster, so the eight neighbours are three unaligned 64-bit adds
  // (the row above, the two beside, the row below). It holds while no spot of
  // the three rows has been passed by the regenerator since the rows were
  // last brought up to date (thr_, per row of the address: the rows' folds
  // of a finished round are done then, a row at a time), and while the
  // budget lasts: accesses too few for any spot to reach its limit (each
  // access adds at most one to a spot) or a lane to overflow, and fewer than
  // the accesses to the next random bit error.
  [[gnu::always_inline]] bool access_quick(std::uint32_t address, Nanoseconds clock) {
    if (clock >= thr_[address / kSide]) [[unlikely]] return false;
    if (--budget_ < 0) [[unlikely]] {  // (a subtraction and its sign: the budget was 0)
      budget_ = 0;
      return false;
    }
    add_neighbours(address);
    return true;
  }
  // access() once access_quick() has said no, at a clock not gone back: the
  // rows brought up to date and the access counted cheaply (advance), or,
  // when the budget is spent, counted exactly (access_exact: a spot may fail).
  // advance() touches nothing but this model, so the order loop calls it
  // without putting its registers back in the machine.
  std::optional<SpotFailure> access_slow(std::uint32_t address, Nanoseconds clock, std::vector<BitError>& errors) {
    if (advance(address, clock)) return std::nullopt;
    return access_exact(address, errors);
  }
  bool advance(std::uint32_t address, Nanoseconds clock);
  std::optional<SpotFailure> access_exact(std::uint32_t address, std::vector<BitError>& errors);
  // The clock is at least `clock` from now on: one gone back is a new start.
  void clock_at(Nanoseconds clock) {
    if (clock < now_) [[unlikely]] {
      settle();
      budget_ = granted_ = 0;
      rebase_due_ = true;
    }
    now_ = clock;
  }

  struct SpotReport {
    std::uint32_t address;
    std::uint32_t worst;  // the most disturbances seen between two regenerations
    std::uint32_t limit;
  };
  std::vector<SpotReport> worst_spots(std::size_t count) const;
  std::uint64_t failures() const { return failures_; }
  std::uint64_t accesses() const { return accesses_ + static_cast<std::uint64_t>(granted_ - budget_); }
  std::uint64_t until_error() const { return until_error_ == 0 ? 0 : until_error_ - static_cast<std::uint64_t>(granted_ - budget_); }
  std::uint64_t injected() const { return injected_; }
  std::string report(std::size_t count) const;
  // A spot's own record: the most disturbances between two of its
  // regenerations, and its last disturbed round (-1: none), the disturbances
  // in it and whether it failed in it.
  std::uint32_t worst(std::uint32_t spot) const {
    return std::max({worst_[spot], std::uint32_t{worst_lanes_[lane_of(spot)]}, count(spot)});
  }
  std::int64_t round(std::uint32_t spot) const { return count(spot) != 0 ? lane_round(spot) : record_round(spot); }
  std::uint32_t disturbed(std::uint32_t spot) const { return count(spot) != 0 ? count(spot) : record_disturbed(spot); }
  bool failed(std::uint32_t spot) const { return count(spot) != 0 ? failed_lanes_[lane_of(spot)] != 0 : record_failed(spot); }

  // The same counts, records, limits and random state (what the cheap path
  // keeps besides them is derived).
  bool operator==(const ReadAround& o) const;

 private:
  friend struct StateCodec;
  // The padded raster: row q of spots is lane row q + 1, column c lane c + 1;
  // the border lanes take the edge addresses' missing neighbours and are
  // cleared when the budget is counted.
  static constexpr unsigned kStride = 40;
  static constexpr unsigned kLanes = (kSide + 2) * kStride;
  static constexpr std::uint32_t kLaneRoom = 0x7fff;  // a lane counted again below this cannot carry into the next
  static constexpr unsigned lane_of(std::uint32_t address) { return address + address / kSide * (kStride - kSide) + kStride + 1; }

  [[gnu::always_inline]] void add_neighbours(std::uint32_t address) {
    // lane_of(address) less kStride + 1: the row above's first lane of the three (one index, three displacements)
    std::uint16_t* const above = lanes_.data() + (address + address / kSide * (kStride - kSide));
    add64(above, 0x0000000100010001ull);
    add64(above + kStride, 0x0000000100000001ull);
    add64(above + 2 * kStride, 0x0000000100010001ull);
  }
  [[gnu::always_inline]] static void add64(std::uint16_t* p, std::uint64_t v) {
    std::uint64_t w;
    std::memcpy(&w, p, sizeof w);
    w += v;
    std::memcpy(p, &w, sizeof w);
  }
  std::uint32_t count(std::uint32_t s) const { return lanes_[lane_of(s)] + spill_[s]; }
  std::int64_t lane_round(std::uint32_t s) const { return lane_round_[s / kSide] + ((early_[s / kSide] >> (s % kSide)) & 1); }
  // A spot's record of its last round folded: its row's last fold's, if it
  // was counted in it (folded_), else its own.
  bool in_fold(std::uint32_t s) const { return ((folded_[s / kSide] >> (s % kSide)) & 1) != 0; }
  std::int64_t record_round(std::uint32_t s) const { return in_fold(s) ? fold_round_[s / kSide] : round_[s]; }
  std::uint32_t record_disturbed(std::uint32_t s) const { return in_fold(s) ? fold_counts_[s] : disturbed_[s]; }
  bool record_failed(std::uint32_t s) const { return in_fold(s) ? ((fold_failed_[s / kSide] >> (s % kSide)) & 1) != 0 : failed_[s] != 0; }
  void settle() {  // the cheap accesses since the budget was given, counted
    const auto used = static_cast<std::uint64_t>(granted_ - budget_);
    accesses_ += used;
    if (until_error_ != 0) until_error_ -= used;
    granted_ = budget_;
  }
  Nanoseconds bring_up_to_date(unsigned row, unsigned column, Nanoseconds clock);
  void pass_over(unsigned row, Nanoseconds clock);
  void fold(std::uint32_t spot, std::int64_t round);
  void fold_row(unsigned row, std::int64_t round, std::uint32_t keep);
  void reseed(unsigned row);
  void rebase(Nanoseconds clock);
  void count_budget();
  void mark(Nanoseconds clock) {
    if (marks_ != 0 && clock - mark_clock_[(marks_ - 1) % kMarks] < mark_gap_) return;
    mark_clock_[marks_ % kMarks] = clock;
    mark_accesses_[marks_ % kMarks] = accesses_;
    ++marks_;
  }
  void random_error(std::uint32_t address, std::vector<BitError>& errors);
  std::uint64_t next_random();
  std::uint64_t draw_gap();

  ReadAroundPolicy policy_ = ReadAroundPolicy::Off;
  Nanoseconds spot_period_ = 1;
  Nanoseconds raster_ = kMemoryWords;
  std::uint32_t limit_ = 1024;
  // The cheap path's state.
  std::array<Nanoseconds, kSide> thr_{};  // per row of the address: the cheap path holds before this clock
  std::int64_t budget_ = 0;               // cheap accesses left (0: the next access counts it again)
  std::int64_t granted_ = 0;              // the budget when given (settle() counts what was used)
  // The accesses made by a time, taken now and then (count_budget, access_slow): every count
  // still growing began at its spot's last regeneration, less than a raster ago, so
  // none is more than the accesses since a time a raster back.
  static constexpr unsigned kMarks = 16;
  static constexpr std::uint64_t kLeastBudget = 64;  // below it the budget is counted spot by spot
  std::array<Nanoseconds, kMarks> mark_clock_{};
  std::array<std::uint64_t, kMarks> mark_accesses_{};
  unsigned marks_ = 0;          // marks taken since the last new start (the newest at (marks_ - 1) % kMarks)
  Nanoseconds mark_gap_ = 1;    // an eighth of a raster: the marks span two rasters
  std::uint32_t least_limit_ = 0;  // the least spot limit, at most kLaneRoom
  alignas(64) std::array<std::uint16_t, kLanes> lanes_{};  // disturbances since the spot's round began
  // Per row: the round of its spots' lanes, but for those the regenerator has
  // passed in the row's next round and whose counts were folded early (the
  // row's `early_` columns: round lane_round_ + 1).
  std::array<std::int64_t, kSide> lane_round_{};
  std::array<std::uint32_t, kSide> early_{};
  std::array<Nanoseconds, kSide> start_{};  // the clock of the regenerator's first spot of the row in round lane_round_ + 1
  std::array<bool, kSide> later_{};  // a record of a round after its spot's lane (a clock gone back): reseed() on
  std::array<std::uint32_t, kMemoryWords> spill_{};      // a count's part moved out of its lane (near overflow, or resumed)
  std::uint32_t spills_ = 0;                              // spots with a spill
  alignas(16) std::array<std::uint16_t, kLanes> failed_lanes_{};  // 0xffff: failed in the lane's round
  alignas(16) std::array<std::uint16_t, kLanes> lane_limit_{};    // the limit, at most kLaneRoom (the border's: kLaneRoom)
  Nanoseconds now_ = std::numeric_limits<Nanoseconds>::min();  // the clock of the last access (or clock_at)
  bool rebase_due_ = true;                                      // the records not yet taken into lanes (new or loaded)
  // Each spot's record of its last round folded (what a spot with no count in
  // its lane reports), and the worst of all its folded rounds.
  std::array<std::uint32_t, kMemoryWords> spot_limit_{};
  std::array<std::int64_t, kMemoryWords> round_{};
  std::array<std::uint32_t, kMemoryWords> disturbed_{};
  std::array<std::uint32_t, kMemoryWords> worst_{};
  std::array<std::uint8_t, kMemoryWords> failed_{};
  // The last fold of each row, kept as it was folded (a fold is a few vector
  // operations, not a store per spot): the spots counted in it (folded_),
  // their counts, their failed flags and its round. A spot of a row's last
  // fold has its record there, not in the arrays above; a spot's worst is the
  // larger of worst_ and worst_lanes_ (the folds' worst, 16 bits: a fold
  // without spills has counts of 16 bits).
  alignas(16) std::array<std::uint16_t, kMemoryWords> fold_counts_{};
  std::array<std::uint32_t, kSide> folded_{};
  std::array<std::uint32_t, kSide> fold_failed_{};
  std::array<std::int64_t, kSide> fold_round_{};
  alignas(16) std::array<std::uint16_t, kLanes> worst_lanes_{};
  std::uint64_t failures_ = 0;
  std::uint64_t accesses_ = 0;
  std::uint64_t injected_ = 0;
  double error_rate_ = 0;
  std::uint64_t seed_ = 1;
  std::uint64_t rng_ = 1;
  std::uint64_t until_error_ = 0;  // 0: no random errors
};

}  // namespace maniac
