// Replays one sequence of accesses through the fast read-around model and the
// reference (read_around_reference.hpp) side by side and reports the first
// difference: a failure, a bit error, or any count or spot record.
#pragma once

#include <fmt/format.h>

#include <string>
#include <vector>

#include "emulator/read_around.hpp"
#include "tests/emulator/read_around_reference.hpp"

namespace maniac::test {

struct Access {
  std::uint32_t address;
  Nanoseconds clock;
};

inline std::string differences(const ReadAround& fast, const ReferenceReadAround& ref) {
  if (fast.accesses() != ref.accesses()) return fmt::format("accesses {} against {}", fast.accesses(), ref.accesses());
  if (fast.failures() != ref.failures()) return fmt::format("failures {} against {}", fast.failures(), ref.failures());
  if (fast.injected() != ref.injected()) return fmt::format("injected {} against {}", fast.injected(), ref.injected());
  for (std::uint32_t s = 0; s < kMemoryWords; ++s)
    if (fast.worst(s) != ref.worst(s) || fast.disturbed(s) != ref.disturbed(s) || fast.round(s) != ref.round(s) ||
        fast.failed(s) != ref.failed(s))
      return fmt::format("spot {:04o}: worst {} disturbed {} round {} failed {} against {} {} {} {}", s, fast.worst(s),
                         fast.disturbed(s), fast.round(s), fast.failed(s), ref.worst(s), ref.disturbed(s), ref.round(s),
                         ref.failed(s));
  return {};
}

// Empty when the two agree on every access and every record (looked at every `every` accesses and at the end).
inline std::string replay_both(const std::vector<Access>& accesses, const Profile& profile, ReadAroundPolicy policy, double rate,
                               std::uint64_t seed, std::size_t every = 4096) {
  ReadAround fast(profile, policy, rate, seed);
  ReferenceReadAround ref(profile, policy, rate, seed);
  std::vector<BitError> fe, re;
  for (std::size_t i = 0; i < accesses.size(); ++i) {
    const Access& a = accesses[i];
    const auto f = fast.access(a.address, a.clock, fe);
    const auto r = ref.access(a.address, a.clock, re);
    const auto where = [&] { return fmt::format("access {} ({:04o} at {} ns): ", i, a.address, a.clock); };
    if (f.has_value() != r.has_value()) return where() + fmt::format("failure {} against {}", f.has_value(), r.has_value());
    if (f && (f->spot != r->spot || f->culprit != r->culprit || f->disturbances != r->disturbances || f->limit != r->limit))
      return where() + fmt::format("failure of spot {:04o} ({}) against {:04o} ({})", f->spot, f->disturbances, r->spot, r->disturbances);
    if (fe.size() != re.size()) return where() + fmt::format("{} bit errors against {}", fe.size(), re.size());
    for (std::size_t k = 0; k < fe.size(); ++k)
      if (fe[k].address != re[k].address || fe[k].bit != re[k].bit) return where() + "a different bit error";
    fe.clear();
    re.clear();
    if (i % every == 0 || i + 1 == accesses.size()) {
      const std::string d = differences(fast, ref);
      if (!d.empty()) return where() + d;
    }
  }
  return {};
}

}  // namespace maniac::test
