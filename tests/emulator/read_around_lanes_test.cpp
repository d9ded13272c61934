// The cases the lane model (16-bit counts in a padded raster, rows folded as
// the regenerator passes them, a budget of accesses with no limit test) makes
// risky, each replayed against the reference (read_around_reference.hpp),
// every record compared after every access: an access in the row under
// regeneration, a round boundary between the two accesses of one order, the
// budget used up with a spot one below its limit, weak spots with limit 15,
// counts past 16 bits under long rounds, and a saved state resumed
// mid-round.
#include <gtest/gtest.h>

#include "emulator/state.hpp"
#include "tests/emulator/machine_fixture.hpp"
#include "tests/emulator/read_around_equivalence.hpp"

namespace maniac::test {
namespace {

Profile with(Nanoseconds period, std::uint32_t limit, std::vector<std::uint32_t> weak = {}, std::uint32_t weak_limit = 15) {
  Profile p = ias();
  p.regeneration_spot = period;
  p.read_around_limit = limit;
  p.weak_spots = std::move(weak);
  p.weak_spot_limit = weak_limit;
  return p;
}

std::string replay(const std::vector<Access>& accesses, const Profile& p, ReadAroundPolicy policy = ReadAroundPolicy::Count) {
  return replay_both(accesses, p, policy, 0, 1, 1);
}

// Row 10 is passed from 320 to 351 periods into a round: accesses to it and
// to the rows beside it, in every column, at every spot time of its pass (the
// beam before, on and past their columns), over three rounds.
TEST(ReadAroundLanes, AccessesInTheRowUnderRegeneration) {
  const Nanoseconds period = 100;
  const Profile p = with(period, 1024);
  std::vector<Access> accesses;
  for (Nanoseconds round = 0; round < 3; ++round)
    for (Nanoseconds spot = 316; spot < 356; ++spot)
      for (unsigned row : {9u, 10u, 11u})
        for (unsigned column = 0; column < 32; column += 3) {
          const Nanoseconds clock = round * period * kMemoryWords + spot * period + (column % 2 == 0 ? 0 : period / 2);
          accesses.push_back({row * 32 + column, clock});
        }
  EXPECT_EQ(replay(accesses, p), "");
  // The same with one access an order's time apart, where the beam's spot is the culprit's own column.
  accesses.clear();
  for (Nanoseconds k = 0; k < 3 * 1024; ++k) accesses.push_back({static_cast<std::uint32_t>(k % 1024), k * period + period / 3});
  EXPECT_EQ(replay(accesses, p), "");
}

// An order's fetch just before a round's end and its operand just after: the
// two touch the same spots in two rounds.
TEST(ReadAroundLanes, ARoundBoundaryBetweenTheAccessesOfOneOrder) {
  const Nanoseconds period = 20'000, raster = period * kMemoryWords;
  const Profile p = with(period, 3);
  std::vector<Access> accesses;
  for (Nanoseconds round = 1; round < 6; ++round)
    for (const std::uint32_t address : {0u, 1u, 33u, 1023u, 0525u}) {
      accesses.push_back({address, round * raster - 1});
      accesses.push_back({address + (address < 1023 ? 1 : -1), round * raster});
      accesses.push_back({address, round * raster + period * static_cast<Nanoseconds>(address) - 1});
      accesses.push_back({address, round * raster + period * static_cast<Nanoseconds>(address)});
    }
  EXPECT_EQ(replay(accesses, p), "");
}

// Hammering one address: its neighbours reach the limit and the budget runs
// out with them one below it; the next access fails them, and the failure is
// the first neighbour's, by that access, with the count one over.
TEST(ReadAroundLanes, TheBudgetUsedUpWithASpotOneBelowItsLimit) {
  for (const std::uint32_t limit : {1u, 2u, 7u, 200u}) {
    const Profile p = with(20'000, limit);
    ReadAround fast(p, ReadAroundPolicy::Stop);
    std::vector<BitError> errors;
    for (std::uint32_t k = 0; k < limit; ++k) ASSERT_FALSE(fast.access(0525, 1000 + k, errors)) << limit << " " << k;
    EXPECT_EQ(fast.disturbed(0524), limit);
    const auto failure = fast.access(0525, 1000 + limit, errors);
    ASSERT_TRUE(failure) << limit;
    EXPECT_EQ(failure->spot, 0464u);
    EXPECT_EQ(failure->culprit, 0525u);
    EXPECT_EQ(failure->disturbances, limit + 1);
    EXPECT_EQ(fast.failures(), 8u);
    std::vector<Access> accesses(limit + 5, Access{0525, 1000});
    EXPECT_EQ(replay(accesses, p, ReadAroundPolicy::Inject), "");
  }
}

// The cheap accesses are counted when the budget is given out again; the
// report, like every count, says the accesses made up to now.
TEST(ReadAroundLanes, TheReportCountsEveryAccessMadeSoFar) {
  ReadAround fast(with(20'000, 1024), ReadAroundPolicy::Count);
  std::vector<BitError> errors;
  for (int k = 0; k < 37; ++k) fast.access(0525, 100 * k, errors);
  EXPECT_EQ(fast.accesses(), 37u);
  EXPECT_NE(fast.report(0).find(": 37 accesses,"), std::string::npos) << fast.report(0);
}

// Weak spots at limit 15 beside spots at 1,024: the weak one fails first, by
// the 16th disturbance, as often as the rounds let it.
TEST(ReadAroundLanes, WeakSpotsWithLimit15) {
  const Profile p = with(20, 1024, {0466, 0001, 1023}, 15);
  std::vector<Access> accesses;
  for (Nanoseconds k = 0; k < 200'000; ++k) accesses.push_back({k % 7 == 0 ? 0002u : k % 3 == 0 ? 1022u : 0525u, 4 * k});
  for (const auto policy : {ReadAroundPolicy::Count, ReadAroundPolicy::Stop, ReadAroundPolicy::Inject})
    EXPECT_EQ(replay_both(accesses, p, policy, 0, 1, 97), "") << read_around_policy_name(policy);
  ReadAround fast(p, ReadAroundPolicy::Stop);
  std::vector<BitError> errors;
  std::optional<SpotFailure> first;
  for (int k = 0; k < 16 && !first; ++k) first = fast.access(0525, k, errors);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->spot, 0466u);
  EXPECT_EQ(first->limit, 15u);
}

// Rounds of 1,024 s: one address read 140,000 times in one round takes its
// neighbours' counts past 16 bits (lanes move to the spill at half their
// range); limits past 16 bits still fail at the access that passes them.
TEST(ReadAroundLanes, CountsPast16BitsUnderLongRounds) {
  const Profile p = with(1'000'000'000, 100'000);
  std::vector<Access> accesses;
  for (Nanoseconds k = 0; k < 140'000; ++k) accesses.push_back({k % 5 == 0 ? 0526u : 0525u, 1000 * k});
  EXPECT_EQ(replay_both(accesses, p, ReadAroundPolicy::Warn, 0, 1, 1009), "");
  ReadAround fast(p, ReadAroundPolicy::Count);
  std::vector<BitError> errors;
  std::uint64_t failed_at = 0;
  for (std::uint64_t k = 0; k < 140'000; ++k)
    if (fast.access(0525, static_cast<Nanoseconds>(k), errors) && failed_at == 0) failed_at = k + 1;
  EXPECT_EQ(failed_at, 100'001u);
  EXPECT_EQ(fast.disturbed(0524), 140'000u);
  EXPECT_EQ(fast.worst(0524), 140'000u);
}

// A row's last fold is kept whole (its counted spots, counts, flags and
// round), and a spot keeps its record there until the row folds again
// without it: the spots of rows 4 to 6 counted change from round to round
// (every subset of a column pattern, one round each, with rounds skipped),
// some with the limit crossed (failed flags in a fold), and the clock goes
// back twice (a new start takes the folds' records back as counts).
TEST(ReadAroundLanes, ARowsCountedSpotsChangeFromRoundToRound) {
  const Nanoseconds period = 50;
  const Profile p = with(period, 6);
  const Nanoseconds raster = period * kMemoryWords;
  std::vector<Access> accesses;
  std::uint64_t random = 12345;
  const auto next = [&random] { return random = random * 6364136223846793005ull + 1442695040888963407ull, random >> 33; };
  for (const Nanoseconds restart : {Nanoseconds{0}, 7 * raster + 3, 2 * raster + 11}) {
    Nanoseconds clock = restart;
    for (unsigned round = 0; round < 40; ++round) {
      const std::uint32_t pattern = static_cast<std::uint32_t>(next());
      const unsigned hits = 1 + static_cast<unsigned>(next() % 9);
      for (unsigned k = 0; k < 96; ++k) {
        const unsigned column = static_cast<unsigned>(next() % 32);
        if (!((pattern >> column) & 1)) continue;
        for (unsigned h = 0; h < hits; ++h) {
          clock += 1 + static_cast<Nanoseconds>(next() % 200);
          accesses.push_back({(4 + static_cast<std::uint32_t>(next() % 3)) * 32 + column, clock});
        }
      }
      clock += raster * static_cast<Nanoseconds>(1 + next() % 3) / 2;
    }
  }
  for (const auto policy : {ReadAroundPolicy::Count, ReadAroundPolicy::Stop, ReadAroundPolicy::Inject})
    EXPECT_EQ(replay_both(accesses, p, policy, policy == ReadAroundPolicy::Inject ? 1e-3 : 0, 7, 1), "") << read_around_policy_name(policy);
}

// A loop that reads a word four times a pass under the IAS profile (a saved
// state names its profile: a shipped one), run over some 40 rounds of the
// regenerator: saved after every 37th number of orders (mid-round, in the row
// under regeneration, with the budget part used), restored and run on, it
// ends in the state of the run never stopped, counts, records and random
// state too.
TEST(ReadAroundLanes, SavedStateResumedMidRound) {
  const Profile& p = ias();
  const std::map<unsigned, Word> program = {{0, W(O(Op::Load, 0525), O(Op::Add, 0526))},
                                            {1, W(O(Op::Add, 0525), O(Op::Add, 0445))},
                                            {2, W(O(Op::Add, 0525), O(Op::JumpLeft, 0))},
                                            {0525, 1}};
  for (const auto policy : {ReadAroundPolicy::Count, ReadAroundPolicy::Inject}) {
    const auto start = [&] {
      auto m = load(program, 0, p);
      m->read_around = ReadAround(p, policy, policy == ReadAroundPolicy::Inject ? 3e-5 : 0);  // (a saved state keeps no seed)
      return m;
    };
    auto whole = start();
    constexpr std::uint64_t kOrders = 20'000;
    ASSERT_EQ(whole->run({kOrders, 0}).reason, StopReason::OrderLimit);
    ASSERT_GT(whole->clock, 40 * p.regeneration_spot * static_cast<Nanoseconds>(kMemoryWords));
    if (policy == ReadAroundPolicy::Inject) {
      ASSERT_GT(whole->read_around.injected(), 0u);
    }
    for (std::uint64_t split = 1; split < kOrders; split += 37) {
      auto first = start();
      ASSERT_EQ(first->run({split, 0}).reason, StopReason::OrderLimit);
      Machine second = parse_state("split.state", format_state(*first));
      ASSERT_TRUE(second.read_around == first->read_around) << split;
      ASSERT_EQ(second.run({kOrders - split, 0}).reason, StopReason::OrderLimit);
      ASSERT_TRUE(second.read_around == whole->read_around) << read_around_policy_name(policy) << ", split after " << split;
      ASSERT_EQ(format_state(second), format_state(*whole)) << split;
    }
  }
}

}  // namespace
}  // namespace maniac::test
