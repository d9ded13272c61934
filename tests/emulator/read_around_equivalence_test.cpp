// The fast read-around model against the reference (the model as it was, a
// division and every test on each access), count for count and failure for
// failure, on many random sequences of accesses and clocks under every policy:
// hammered addresses, edges and corners, bursts at one clock (drum
// transfers), clocks that stay in a round, cross one, skip many, or go back.
#include <gtest/gtest.h>

#include <random>

#include "tests/emulator/machine_fixture.hpp"
#include "tests/emulator/read_around_equivalence.hpp"

namespace maniac::test {
namespace {

struct Trial {
  Profile profile;
  ReadAroundPolicy policy;
  double rate;
  std::uint64_t seed;
  std::vector<Access> accesses;
};

// `strong`: no weak spots and a limit of 100 or more, where the budget comes
// from the accesses since a mark a raster old rather than from the counts.
Trial random_trial(std::mt19937_64& g, bool strong = false) {
  Trial t;
  t.profile = ias();
  const auto pick = [&](std::uint64_t n) { return static_cast<std::uint64_t>(g() % n); };
  const Nanoseconds periods[] = {1, 2, 7, 20'000, 24'000, static_cast<Nanoseconds>(1 + pick(100'000))};
  t.profile.regeneration_spot = periods[pick(std::size(periods))];
  const std::uint32_t limits[] = {1, 2, 5, 15, 40, 200, 1024};
  const std::uint32_t strong_limits[] = {100, 130, 200, 1024};
  t.profile.read_around_limit = strong ? strong_limits[pick(std::size(strong_limits))] : limits[pick(std::size(limits))];
  t.profile.weak_spots.clear();
  for (std::uint64_t k = strong ? 0 : pick(4); k > 0; --k) t.profile.weak_spots.push_back(static_cast<std::uint32_t>(pick(kMemoryWords)));
  t.profile.weak_spot_limit = static_cast<std::uint32_t>(1 + pick(20));
  const ReadAroundPolicy policies[] = {ReadAroundPolicy::Count, ReadAroundPolicy::Warn, ReadAroundPolicy::Stop, ReadAroundPolicy::Inject};
  t.policy = policies[pick(4)];
  const double rates[] = {0, 1e-3, 0.05, 1};
  t.rate = t.policy == ReadAroundPolicy::Inject ? rates[pick(4)] : 0;
  t.seed = pick(1000);

  const Nanoseconds spot = t.profile.regeneration_spot, raster = spot * kMemoryWords;
  Nanoseconds clock = pick(2) ? 0 : static_cast<Nanoseconds>(pick(std::uint64_t{1} << 40));
  std::vector<std::uint32_t> hot;
  for (int k = 0; k < 6; ++k) hot.push_back(static_cast<std::uint32_t>(pick(kMemoryWords)));
  const std::uint32_t corners[] = {0, 31, 992, 1023, 32, 63, 1, 1022};
  const std::size_t n = 2000 + pick(12000);
  while (t.accesses.size() < n) {
    switch (pick(10)) {  // the clock
      case 0: break;                                                                             // the same time
      case 1: case 2: case 3: clock += static_cast<Nanoseconds>(pick(static_cast<std::uint64_t>(2 * spot + 1))); break;
      case 4: case 5: clock += static_cast<Nanoseconds>(pick(static_cast<std::uint64_t>(40 * spot))); break;
      case 6: clock += static_cast<Nanoseconds>(pick(static_cast<std::uint64_t>(raster))); break;
      case 7: clock += static_cast<Nanoseconds>(pick(static_cast<std::uint64_t>(5 * raster))); break;
      case 8: clock = std::max<Nanoseconds>(0, clock - static_cast<Nanoseconds>(pick(static_cast<std::uint64_t>(2 * raster)))); break;
      default: clock += raster * static_cast<Nanoseconds>(1 + pick(3)); break;  // whole rounds on
    }
    switch (pick(6)) {  // the address
      case 0: case 1: t.accesses.push_back({hot[pick(hot.size())], clock}); break;
      case 2: t.accesses.push_back({corners[pick(std::size(corners))], clock}); break;
      case 4:
        if (strong) {  // a hammered address, within a round or two: past a limit of 100 or more
          const std::uint32_t a = hot[pick(hot.size())];
          for (std::uint64_t k = 50 + pick(300); k > 0; --k) {
            t.accesses.push_back({a, clock});
            clock += static_cast<Nanoseconds>(pick(static_cast<std::uint64_t>(spot / 2 + 1)));
          }
        } else {
          t.accesses.push_back({static_cast<std::uint32_t>(pick(kMemoryWords)), clock});
        }
        break;
      case 3: {  // a burst at one clock, as a drum transfer makes it
        const auto first = static_cast<std::uint32_t>(pick(kMemoryWords));
        const auto count = static_cast<std::uint32_t>(std::min<std::uint64_t>(1 + pick(64), kMemoryWords - first));
        for (std::uint32_t k = 0; k < count; ++k) t.accesses.push_back({first + k, clock});
        break;
      }
      default: t.accesses.push_back({static_cast<std::uint32_t>(pick(kMemoryWords)), clock}); break;
    }
  }
  return t;
}

// `count` trials from `seed`, each replayed through both models (a test failure
// at the first difference); how many of them failed a spot and injected a bit error.
struct Reached {
  int failures = 0, errors = 0;
};
Reached replay_trials(std::uint64_t seed, int count, bool strong) {
  std::mt19937_64 g(seed);
  Reached reached;
  for (int trial = 0; trial < count; ++trial) {
    const Trial t = random_trial(g, strong);
    const std::string d = replay_both(t.accesses, t.profile, t.policy, t.rate, t.seed, 257);
    EXPECT_EQ(d, "") << "trial " << trial << ", policy " << read_around_policy_name(t.policy) << ", period "
                     << t.profile.regeneration_spot << ", limit " << t.profile.read_around_limit;
    if (!d.empty()) break;
    ReferenceReadAround ref(t.profile, t.policy, t.rate, t.seed);
    std::vector<BitError> e;
    for (const Access& a : t.accesses) ref.access(a.address, a.clock, e);
    reached.failures += ref.failures() > 0;
    reached.errors += ref.injected() > 0;
  }
  return reached;
}

TEST(ReadAroundEquivalence, RandomSequencesUnderEveryPolicyEqualTheReference) {
  const Reached reached = replay_trials(19, 400, false);
  // The trials reach what they are meant to test: failures and bit errors, not only counts.
  EXPECT_GT(reached.failures, 100);
  EXPECT_GT(reached.errors, 20);
}

TEST(ReadAroundEquivalence, StrongSpotsUnderEveryPolicyEqualTheReference) {
  EXPECT_GT(replay_trials(53, 200, true).failures, 20);  // spots that fail, not only counts under their limits
}

// The reference itself, against the counts worked out by hand: one address
// read 3 times in one round disturbs each of its 8 neighbours 3 times; a
// corner has 3 neighbours.
TEST(ReadAroundEquivalence, TheReferenceCountsNeighbours) {
  Profile p = ias();
  ReferenceReadAround ref(p, ReadAroundPolicy::Count);
  ReadAround fast(p, ReadAroundPolicy::Count);
  std::vector<BitError> e;
  for (int k = 0; k < 3; ++k) {
    ref.access(0525, 0, e);
    fast.access(0525, 0, e);
  }
  ref.access(0, 0, e);
  fast.access(0, 0, e);
  for (std::uint32_t s : {0464u, 0465u, 0466u, 0524u, 0526u, 0564u, 0565u, 0566u}) {
    EXPECT_EQ(ref.worst(s), 3u) << s;
    EXPECT_EQ(fast.worst(s), 3u) << s;
  }
  for (std::uint32_t s : {1u, 32u, 33u}) EXPECT_EQ(fast.worst(s), 1u) << s;
  EXPECT_EQ(fast.worst(0525), 0u);
  EXPECT_EQ(differences(fast, ref), "");
}

}  // namespace
}  // namespace maniac::test
