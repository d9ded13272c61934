#include "sim/neighbours.hpp"

#include "sim/cell_list.hpp"

#include <algorithm>
#include <cmath>

namespace maniac::sim {

namespace {

// Keeps the `count` best keys seen so far, sorted; insertion is cheap because
// count is small (8 or 50) next to the number of sites offered.
class BestKeys {
 public:
  BestKeys(int count, TieRule rule) : count_(static_cast<std::size_t>(count)), rule_(rule) { keys_.reserve(count_ + 1); }
  void offer(const Key& k) {
    if (keys_.size() == count_ && !precedes(k, keys_.back(), rule_)) return;
    auto pos = std::upper_bound(keys_.begin(), keys_.end(), k,
                                [this](const Key& a, const Key& b) { return precedes(a, b, rule_); });
    keys_.insert(pos, k);
    if (keys_.size() > count_) keys_.pop_back();
  }
  const std::vector<Key>& keys() const { return keys_; }
  bool full() const { return keys_.size() == count_; }
  const Key& worst() const { return keys_.back(); }

 private:
  std::size_t count_;
  TieRule rule_;
  std::vector<Key> keys_;
};

}  // namespace

void nearest_by_brute_force(const Geometry& g, const State& s, int i, int count, std::int32_t* out) {
  BestKeys best(count, g.ties);
  const auto total = static_cast<std::int32_t>(s.size() * static_cast<std::size_t>(g.image_count));
  const std::int32_t self = i * g.image_count;
  for (std::int32_t site = 0; site < total; ++site) {
    if (site == self) continue;
    if (best.full() && quantise_primary(g, raw_primary(g, s, i, site)) > best.worst().primary) continue;
    best.offer(make_key(g, s, i, site));
  }
  const auto& keys = best.keys();
  for (std::size_t n = 0; n < keys.size(); ++n) out[n] = keys[n].site;
  for (std::size_t n = keys.size(); n < static_cast<std::size_t>(count); ++n) out[n] = -1;
}

SiteLists nearest_by_brute_force(const Geometry& g, const State& s, int count) {
  SiteLists lists;
  lists.width = count;
  lists.sites.resize(s.size() * static_cast<std::size_t>(count));
  for (int i = 0; i < static_cast<int>(s.size()); ++i) nearest_by_brute_force(g, s, i, count, lists.of(i));
  return lists;
}

void choose_from_candidates(const Geometry& g, const State& s, const SiteLists& candidates, int count, SiteLists& out,
                            const SiteLists* kept) {
  out.width = count;
  out.sites.resize(s.size() * static_cast<std::size_t>(count));
  const auto width = static_cast<std::size_t>(candidates.width);
  std::vector<Key> keys(width);
  std::vector<Key> images;
  std::vector<std::int32_t> offered(width);
  std::vector<double> primary(width), lowest(width);
  // Every site's position once (site_x and site_y divide the site by the
  // image count), not once for each point that has it among its candidates.
  const std::size_t sites = s.size() * static_cast<std::size_t>(g.image_count);
  std::vector<double> at_x(sites), at_y(sites);
  for (std::size_t k = 0; k < sites; ++k) at_x[k] = site_x(g, s, static_cast<std::int32_t>(k)), at_y[k] = site_y(g, s, static_cast<std::int32_t>(k));
  const auto rule = g.ties;
  const auto by_rank = [rule](const Key& a, const Key& b) { return precedes(a, b, rule); };
  for (int i = 0; i < static_cast<int>(s.size()); ++i) {
    images.clear();
    if (kept)
      for (int k = 0; k < kept->width; ++k)
        if (const std::int32_t site = kept->of(i)[k]; site >= 0 && g.image_of(site) != 0) images.push_back(make_key(g, s, i, site));
    const std::int32_t* c = candidates.of(i);
    const double xi = s.x[static_cast<std::size_t>(i)], yi = s.y[static_cast<std::size_t>(i)];
    std::size_t n = 0;
    for (int k = 0; k < candidates.width; ++k)
      if (c[k] >= 0 && (!kept || g.image_of(c[k]) == 0)) {
        const auto site = static_cast<std::size_t>(c[k]);
        double dx, dy;
        difference(g, xi, yi, at_x[site], at_y[site], dx, dy);
        offered[n] = c[k], primary[n] = primary_of(g, dx, dy), ++n;
      }
    const std::size_t take = std::min<std::size_t>(n, static_cast<std::size_t>(count) - images.size());
    // The primary key ranks first: only a candidate whose primary is at most
    // the take-th smallest can be chosen, so only those get the whole key.
    std::size_t m = 0;
    if (take > 0) {
      // The take smallest primaries, kept sorted (most candidates are not below the largest kept).
      std::size_t have = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const double p = primary[k];
        if (have == take && !(p < lowest[take - 1])) continue;
        std::size_t at = have < take ? have++ : take - 1;
        for (; at > 0 && p < lowest[at - 1]; --at) lowest[at] = lowest[at - 1];
        lowest[at] = p;
      }
      const double bound = lowest[take - 1];
      for (std::size_t k = 0; k < n; ++k)
        if (primary[k] <= bound) {
          const auto site = static_cast<std::size_t>(offered[k]);
          keys[m++] = key_at(g, xi, yi, at_x[site], at_y[site], offered[k]);
        }
    }
    std::partial_sort(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(take), keys.begin() + static_cast<std::ptrdiff_t>(m), by_rank);
    if (!images.empty()) {  // the kept images join the chosen points, in rank order
      std::copy(images.begin(), images.end(), keys.begin() + static_cast<std::ptrdiff_t>(take));
      std::sort(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(take + images.size()), by_rank);
    }
    const std::size_t chosen = take + images.size();
    std::int32_t* o = out.of(i);
    for (std::size_t k = 0; k < chosen; ++k) o[k] = keys[k].site;
    for (std::size_t k = chosen; k < static_cast<std::size_t>(count); ++k) o[k] = -1;
  }
}

int count_candidate_misses(const Geometry& g, const State& s, const SiteLists& candidates, const SiteLists& chosen) {
  // A point misses when its exact nearest are not all among its candidates
  // (equivalently: some other site ranks ahead of its count-th chosen). The
  // exact nearest come from the cell list, which equals the brute-force search.
  SiteLists exact;
  const double four_spacings = 4.0 * std::ldexp(g.length_quantum, 24);
  nearest_by_cell_list(g, s, chosen.width, exact, 1, four_spacings);
  int misses = 0;
  for (int i = 0; i < static_cast<int>(s.size()); ++i) {
    const std::int32_t* c = candidates.of(i);
    for (int k = 0; k < exact.width; ++k) {
      const std::int32_t site = exact.of(i)[k];
      if (site >= 0 && std::find(c, c + candidates.width, site) == c + candidates.width) {
        ++misses;
        break;
      }
    }
  }
  return misses;
}

}  // namespace maniac::sim
