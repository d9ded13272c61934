// The 40-bit model's candidates: each point's `candidates` best-ranked sites
// (every point and wall image but the point itself), exactly the lists of
// the brute-force search over every site, found from a grid of cells over the
// sites' words so that set-up costs O(N) on a gas of even density instead
// of O(N^2) (issue #20, D9: 4 x 10^4 points took over a minute).
//
// Why the grid finds the same lists: the rank's first key is |dx| + |dy|,
// exact in the words, rounded to the ranking quantum (monotone). A site
// outside a searched square of cells has |dx| + |dy| at least the distance
// from the point to the square's nearest side, so once the count-th best's
// rounded |dx| + |dy| is below that distance's, no site outside can rank
// ahead of it, whatever the tie rule. A scene in which some difference of
// words could leave the word is searched by brute force, as before, so that
// its overflow is reported at the same point with the same words.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "sim/fixed40.hpp"
#include "sim/grid_ring.hpp"

namespace maniac::sim {

namespace {

// The best `count` keys offered so far, in rank order.
class Best40 {
 public:
  Best40(std::size_t count, TieRule rule) : count_(count), rule_(rule) { keys_.reserve(count + 1); }
  void clear() { keys_.clear(); }
  void offer(const Key40& k) {
    if (full() && !precedes40(k, keys_.back(), rule_)) return;
    const auto at = std::upper_bound(keys_.begin(), keys_.end(), k, [this](const Key40& a, const Key40& b) { return precedes40(a, b, rule_); });
    keys_.insert(at, k);
    if (keys_.size() > count_) keys_.pop_back();
  }
  bool full() const { return keys_.size() == count_; }
  const Key40& worst() const { return keys_.back(); }
  const std::vector<Key40>& keys() const { return keys_; }

 private:
  std::size_t count_;
  TieRule rule_;
  std::vector<Key40> keys_;
};

// Square cells of `cell` word units from (x0, y0) over every site.
struct Grid40 {
  std::int64_t x0 = 0, y0 = 0, cell = 1;
  int nx = 1, ny = 1;
  std::vector<std::int32_t> start;  // cell c holds sites[start[c] .. start[c + 1])
  std::vector<std::int32_t> sites;
};

Grid40 make_grid(const std::vector<Word>& sx, const std::vector<Word>& sy, int per_cell) {
  Grid40 g;
  const auto [xlo, xhi] = std::minmax_element(sx.begin(), sx.end());
  const auto [ylo, yhi] = std::minmax_element(sy.begin(), sy.end());
  g.x0 = *xlo;
  g.y0 = *ylo;
  const std::int64_t wx = *xhi - *xlo + 1, wy = *yhi - *ylo + 1;  // at most 2^40 each
  const double total = static_cast<double>(sx.size());
  g.cell = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::sqrt(static_cast<double>(wx) * static_cast<double>(wy) / total * per_cell)));
  // No more cells than a few per site, however the sites are spread.
  const auto cells = [&](std::int64_t c) { return static_cast<double>((wx - 1) / c + 1) * static_cast<double>((wy - 1) / c + 1); };
  while (cells(g.cell) > 4.0 * total + 64.0) g.cell *= 2;
  g.nx = static_cast<int>((wx - 1) / g.cell + 1);
  g.ny = static_cast<int>((wy - 1) / g.cell + 1);
  g.start.assign(static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny) + 1, 0);
  std::vector<std::int32_t> home(sx.size());
  for (std::size_t s = 0; s < sx.size(); ++s) {
    home[s] = static_cast<std::int32_t>((sy[s] - g.y0) / g.cell * g.nx + (sx[s] - g.x0) / g.cell);
    ++g.start[static_cast<std::size_t>(home[s]) + 1];
  }
  for (std::size_t c = 1; c < g.start.size(); ++c) g.start[c] += g.start[c - 1];
  g.sites.resize(sx.size());
  std::vector<std::int32_t> fill(g.start.begin(), g.start.end() - 1);
  for (std::size_t s = 0; s < sx.size(); ++s) g.sites[static_cast<std::size_t>(fill[static_cast<std::size_t>(home[s])]++)] = static_cast<std::int32_t>(s);
  return g;
}

}  // namespace

SiteLists Fixed40Model::candidates_by_brute_force() {
  const int n = static_cast<int>(x_.size());
  const int count = scene_.candidates;
  SiteLists out;
  out.width = count;
  out.sites.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(count), -1);
  const auto total = static_cast<std::int32_t>(n * geometry_.image_count);
  std::vector<Key40> keys;
  const TieRule rule = scene_.ties;
  for (int i = 0; i < n; ++i) {
    point_ = i;
    keys.clear();
    for (std::int32_t site = 0; site < total; ++site)
      if (site != i * geometry_.image_count) keys.push_back(key(i, site));
    search_work_ += total;
    const auto take = std::min<std::size_t>(keys.size(), static_cast<std::size_t>(count));
    std::partial_sort(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(take), keys.end(),
                      [rule](const Key40& a, const Key40& b) { return precedes40(a, b, rule); });
    for (std::size_t k = 0; k < take; ++k) out.of(i)[k] = keys[k].site;
  }
  point_ = -1;
  return out;
}

void Fixed40Model::choose_candidates() {
  const int n = static_cast<int>(x_.size());
  const int count = scene_.candidates;
  const int images = geometry_.image_count;
  const auto total = static_cast<std::size_t>(n) * static_cast<std::size_t>(images);

  // Every site's words, and whether any image or difference could leave the
  // word (then the brute-force search, which reports it as it always did).
  std::vector<Word> sx(total), sy(total);
  bool fits = true;
  for (std::size_t site = 0; site < total; ++site) {
    const auto m = static_cast<std::size_t>(geometry_.image_of(static_cast<std::int32_t>(site)));
    const auto p = static_cast<std::size_t>(geometry_.point_of(static_cast<std::int32_t>(site)));
    const Image& im = geometry_.images[m];
    const Wrapped x = im.mirror_x ? arith::sub(image_offset_x_[m], x_[p]) : Wrapped{x_[p], false};
    const Wrapped y = im.mirror_y ? arith::sub(image_offset_y_[m], y_[p]) : Wrapped{y_[p], false};
    fits = fits && !x.overflow && !y.overflow;
    sx[site] = x.value;
    sy[site] = y.value;
  }
  if (n > 0 && fits) {
    const auto [sxlo, sxhi] = std::minmax_element(sx.begin(), sx.end());
    const auto [sylo, syhi] = std::minmax_element(sy.begin(), sy.end());
    const auto [xlo, xhi] = std::minmax_element(x_.begin(), x_.end());
    const auto [ylo, yhi] = std::minmax_element(y_.begin(), y_.end());
    // dx = site - point, and |dx|: inside -2^39 < dx <= 2^39 - 1.
    fits = *sxhi - *xlo <= kWordMax && *sxlo - *xhi > kWordMin && *syhi - *ylo <= kWordMax && *sylo - *yhi > kWordMin;
  }
  if (!fits || n == 0) {
    candidates_ = candidates_by_brute_force();
    return;
  }

  candidates_.width = count;
  candidates_.sites.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(count), -1);
  // About six sites a cell for eight neighbours, proportionally more for more.
  const Grid40 grid = make_grid(sx, sy, 6 * std::max(1, count / 8));
  const unsigned places = length_places_;
  const Word half = places > 0 ? Word{1} << (places - 1) : 0;
  // The rounded |dx| + |dy| of a raw sum, as key() rounds it; a sum that
  // leaves the word ranks as the largest key, which is at least this.
  const auto rounded = [&](std::int64_t l1) { return std::min<std::int64_t>((l1 + half) >> places, kWordMax); };
  constexpr std::int64_t kFar = std::numeric_limits<std::int64_t>::max() / 4;
  Best40 best(static_cast<std::size_t>(count), scene_.ties);
  long long looked = 0;
  for (int i = 0; i < n; ++i) {
    point_ = i;
    best.clear();
    const std::int64_t xi = x_[static_cast<std::size_t>(i)], yi = y_[static_cast<std::size_t>(i)];
    const int cx = static_cast<int>((xi - grid.x0) / grid.cell), cy = static_cast<int>((yi - grid.y0) / grid.cell);
    const std::int32_t self = i * images;
    for (int ring = 0;; ++ring) {
      for_each_cell_of_ring(cx, cy, ring, grid.nx, grid.ny, [&](int gx, int gy) {
        const auto c = static_cast<std::size_t>(gy) * static_cast<std::size_t>(grid.nx) + static_cast<std::size_t>(gx);
        looked += grid.start[c + 1] - grid.start[c];
        for (std::int32_t e = grid.start[c]; e < grid.start[c + 1]; ++e) {
          const std::int32_t site = grid.sites[static_cast<std::size_t>(e)];
          if (site == self) continue;
          const auto s = static_cast<std::size_t>(site);
          if (best.full() && rounded(std::abs(sx[s] - xi) + std::abs(sy[s] - yi)) > best.worst().l1) continue;
          best.offer(key(i, site));
        }
      });
      // The least |dx| + |dy| of a site outside the square (a side at the
      // grid's border has nothing beyond it).
      const std::int64_t left = cx - ring <= 0 ? kFar : xi - (grid.x0 + (cx - ring) * grid.cell) + 1;
      const std::int64_t right = cx + ring >= grid.nx - 1 ? kFar : grid.x0 + (cx + ring + 1) * grid.cell - xi;
      const std::int64_t below = cy - ring <= 0 ? kFar : yi - (grid.y0 + (cy - ring) * grid.cell) + 1;
      const std::int64_t above = cy + ring >= grid.ny - 1 ? kFar : grid.y0 + (cy + ring + 1) * grid.cell - yi;
      const std::int64_t nearest_outside = std::min(std::min(left, right), std::min(below, above));
      if (nearest_outside == kFar) break;  // every site looked at
      if (best.full() && best.worst().l1 < rounded(nearest_outside)) break;
    }
    const auto& keys = best.keys();
    for (std::size_t k = 0; k < keys.size(); ++k) candidates_.of(i)[k] = keys[k].site;
  }
  point_ = -1;
  search_work_ += looked;
}

}  // namespace maniac::sim
