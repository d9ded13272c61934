#include "sim/cell_list.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "sim/grid_ring.hpp"
#include "sim/parallel.hpp"

namespace maniac::sim {

namespace {

struct Entry {
  double x, y;
  std::int32_t site;
  bool original;  // the point itself, not one of its images or periodic copies
};

// Sites offered near a point, the best `count` kept in rank order. The same
// site can be offered twice (a periodic ghost and its original): kept once.
class Best {
 public:
  Best(int count, TieRule rule) : count_(static_cast<std::size_t>(count)), rule_(rule) { keys_.reserve(count_ + 1); }
  void clear() { keys_.clear(); }
  // `twice`: the site may have been offered already (a periodic ghost and its
  // original; without periodic sides every entry is a different site).
  void offer(const Key& k, bool twice = true) {
    if (keys_.size() == count_ && !precedes(k, keys_.back(), rule_)) return;
    if (twice)
      for (const Key& have : keys_)
        if (have.site == k.site) return;
    auto pos = std::upper_bound(keys_.begin(), keys_.end(), k, [this](const Key& a, const Key& b) { return precedes(a, b, rule_); });
    keys_.insert(pos, k);
    if (keys_.size() > count_) keys_.pop_back();
  }
  bool full() const { return keys_.size() == count_; }
  const Key& last() const { return keys_.back(); }
  const std::vector<Key>& keys() const { return keys_; }

 private:
  std::size_t count_;
  TieRule rule_;
  std::vector<Key> keys_;
};

// The sites offered to a point without periodic sides, gathered by their
// primary key alone: every entry is then a different site and holds the
// site's exact position, so its primary is the one its whole key would have.
// At a ring's end only the sites within the count-th smallest primary are
// kept (no other can rank among the count: the primary ranks first), and
// only they are given whole keys, into `best`, when the search is done:
// Best keeps the same count as when every site was offered to it whole, and
// the ring search stops at the same ring (full() and worst() are Best's).
class Gathered {
 public:
  explicit Gathered(int count) : count_(static_cast<std::size_t>(count)) {}
  void clear() { sites_.clear(), full_ = false; }
  void offer(double primary, std::int32_t entry) {
    if (!full_ || primary <= worst_) sites_.push_back({primary, entry});
  }
  void end_ring() {
    if (sites_.size() < count_ || count_ == 0) return;
    const auto nth = sites_.begin() + static_cast<std::ptrdiff_t>(count_ - 1);
    std::nth_element(sites_.begin(), nth, sites_.end(), [](const Site& a, const Site& b) { return a.primary < b.primary; });
    worst_ = nth->primary;
    sites_.erase(std::partition(nth + 1, sites_.end(), [this](const Site& a) { return a.primary <= worst_; }), sites_.end());
    full_ = true;
  }
  bool full() const { return full_; }
  double worst() const { return worst_; }
  template <class KeyOf>
  void into(Best& best, KeyOf&& key_of) const {
    for (const Site& site : sites_) best.offer(key_of(site.entry), false);
  }

 private:
  struct Site {
    double primary;
    std::int32_t entry;
  };
  std::size_t count_;
  std::vector<Site> sites_;
  bool full_ = false;
  double worst_ = 0;
};

// Cells of side `cell` from (x0, y0). An entry past the grid is kept in its
// border cell, so a square of cells that touches a border holds everything
// beyond that border too.
struct Grid {
  double x0 = 0, y0 = 0, cell = 1;
  int nx = 1, ny = 1;
  std::vector<std::int32_t> start;  // cell c holds sorted[start[c] .. start[c + 1])
  std::vector<Entry> sorted;

  static int along(double v, double origin, double cell, int cells) {
    const double c = (v - origin) / cell;
    if (!(c >= 0)) return 0;  // before the grid, or a blown-up point's NaN
    return c >= cells - 1 ? cells - 1 : static_cast<int>(c);
  }
  int column(double x) const { return along(x, x0, cell, nx); }
  int row(double y) const { return along(y, y0, cell, ny); }
};

// The grid spans the entries, but ends a ghost margin past a mirror wall or a
// periodic side: only a blown-up point gets further, and stretching every cell
// to reach it would put the whole gas into a few cells (O(N^2) a cycle).
void clip_to_walls(const Geometry& g, double margin, double& x0, double& x1, double& y0, double& y1) {
  const double inf = std::numeric_limits<double>::infinity();
  double lo_x = -inf, hi_x = inf, lo_y = -inf, hi_y = inf;
  for (const Image& im : g.images) {
    if (im.wall_count() != 1) continue;
    if (im.mirror_x) {
      const double wall = 0.5 * im.offset_x;
      if (std::fabs(wall - g.left) <= std::fabs(wall - g.right)) lo_x = wall - margin;
      else hi_x = wall + margin;
    } else {
      const double wall = 0.5 * im.offset_y;
      if (std::fabs(wall - g.bottom) <= std::fabs(wall - g.top)) lo_y = wall - margin;
      else hi_y = wall + margin;
    }
  }
  if (g.periodic_x) lo_x = g.left - margin, hi_x = g.right + margin;
  if (g.periodic_y) lo_y = g.bottom - margin, hi_y = g.top + margin;
  if (std::max(x0, lo_x) <= std::min(x1, hi_x)) x0 = std::max(x0, lo_x), x1 = std::min(x1, hi_x);
  if (std::max(y0, lo_y) <= std::min(y1, hi_y)) y0 = std::max(y0, lo_y), y1 = std::min(y1, hi_y);
}

Grid make_grid(const Geometry& g, const std::vector<Entry>& entries, double margin) {
  Grid grid;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Entry& e : entries) {
    x0 = std::min(x0, e.x);
    x1 = std::max(x1, e.x);
    y0 = std::min(y0, e.y);
    y1 = std::max(y1, e.y);
  }
  clip_to_walls(g, margin, x0, x1, y0, y1);
  // About six entries per cell, so one ring around a point's cell usually
  // certifies its eight on a lattice; more neighbours take more rings, not
  // larger cells (cells grown with the count, as they were, put the 1953
  // scenes' 50 candidates in a grid of a few cells: every point looked at
  // most entries, twice the work).
  const double area = std::max((x1 - x0) * (y1 - y0), 1e-300);
  double cell = std::sqrt(area / static_cast<double>(entries.size()) * 6.0);
  if (!(cell > 0) || !std::isfinite(cell)) cell = 1.0;
  const auto cells_along = [&](double extent) {
    const double c = extent / cell;
    return c >= (1 << 14) ? (1 << 14) : std::max(1, static_cast<int>(c) + 1);
  };
  grid.x0 = std::isfinite(x0) ? x0 : 0.0;
  grid.y0 = std::isfinite(y0) ? y0 : 0.0;
  grid.cell = cell;
  grid.nx = cells_along(x1 - x0);
  grid.ny = cells_along(y1 - y0);
  grid.start.assign(static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny) + 1, 0);
  std::vector<std::int32_t> home(entries.size());
  for (std::size_t e = 0; e < entries.size(); ++e) {
    home[e] = grid.row(entries[e].y) * grid.nx + grid.column(entries[e].x);
    ++grid.start[static_cast<std::size_t>(home[e]) + 1];
  }
  for (std::size_t c = 1; c < grid.start.size(); ++c) grid.start[c] += grid.start[c - 1];
  grid.sorted.resize(entries.size());
  std::vector<std::int32_t> fill(grid.start.begin(), grid.start.end() - 1);
  for (std::size_t e = 0; e < entries.size(); ++e)
    grid.sorted[static_cast<std::size_t>(fill[static_cast<std::size_t>(home[e])]++)] = entries[e];
  return grid;
}

// The points, their wall images within the margin of their wall, and
// periodic copies within the margin of a periodic side.
std::vector<Entry> make_entries(const Geometry& g, const State& s, double margin) {
  const int n = static_cast<int>(s.size());
  std::vector<Entry> entries;
  entries.reserve(static_cast<std::size_t>(n) + static_cast<std::size_t>(n) / 8);
  for (int j = 0; j < n; ++j) {
    const double x = s.x[static_cast<std::size_t>(j)], y = s.y[static_cast<std::size_t>(j)];
    const std::int32_t base = j * g.image_count;
    entries.push_back({x, y, base, true});
    for (int m = 1; m < g.image_count; ++m) {
      const Image& im = g.images[static_cast<std::size_t>(m)];
      const bool near_x = !im.mirror_x || std::fabs(x - 0.5 * im.offset_x) < margin;
      const bool near_y = !im.mirror_y || std::fabs(y - 0.5 * im.offset_y) < margin;
      if (near_x && near_y) entries.push_back({site_x(g, s, base + m), site_y(g, s, base + m), base + m, false});
    }
    double shift_x = 0.0, shift_y = 0.0;
    if (g.periodic_x) shift_x = x - g.left < margin ? g.period_x : (g.right - x < margin ? -g.period_x : 0.0);
    if (g.periodic_y) shift_y = y - g.bottom < margin ? g.period_y : (g.top - y < margin ? -g.period_y : 0.0);
    if (shift_x != 0.0) entries.push_back({x + shift_x, y, base, false});
    if (shift_y != 0.0) entries.push_back({x, y + shift_y, base, false});
    if (shift_x != 0.0 && shift_y != 0.0) entries.push_back({x + shift_x, y + shift_y, base, false});
  }
  return entries;
}

// Point i's search past the ghost margin, for a point whose ring search found
// `count` sites but could not certify them because an image or periodic copy
// beyond the margin might rank ahead. Every site that can still rank ahead of
// the count-th lies within `reach` of i, and a site's image m lies within
// reach of i exactly when the point lies within reach of i's image m (walls
// are mirrors and periods translations; one cell of slack covers rounding),
// so squares of cells around i's images hold them all: O(1) work for a
// point in a gas, not the O(N) of the brute-force search. Returns the number
// of entries looked at.
long long search_past_margin(const Geometry& g, const State& s, const Grid& grid, int i, Best& best) {
  const double quantum = g.metric == Metric::Manhattan ? g.length_quantum : g.area_quantum;
  const double bound = (best.last().primary + 1.0) * quantum;
  const double reach = g.metric == Metric::Manhattan ? bound : std::sqrt(bound);
  const double xi = s.x[static_cast<std::size_t>(i)], yi = s.y[static_cast<std::size_t>(i)];
  const std::int32_t self = i * g.image_count;
  long long looked = 0;
  for (int m = 0; m < g.image_count; ++m) {
    const Image& im = g.images[static_cast<std::size_t>(m)];
    const double qx = im.mirror_x ? im.offset_x - xi : xi, qy = im.mirror_y ? im.offset_y - yi : yi;
    for (int wx = g.periodic_x ? -1 : 0; wx <= (g.periodic_x ? 1 : 0); ++wx)
      for (int wy = g.periodic_y ? -1 : 0; wy <= (g.periodic_y ? 1 : 0); ++wy) {
        const double cx = qx + wx * g.period_x, cy = qy + wy * g.period_y;
        const int gx0 = std::max(0, grid.column(cx - reach) - 1), gx1 = std::min(grid.nx - 1, grid.column(cx + reach) + 1);
        const int gy0 = std::max(0, grid.row(cy - reach) - 1), gy1 = std::min(grid.ny - 1, grid.row(cy + reach) + 1);
        for (int gy = gy0; gy <= gy1; ++gy)
          for (int gx = gx0; gx <= gx1; ++gx) {
            const int c = gy * grid.nx + gx;
            for (std::int32_t e = grid.start[static_cast<std::size_t>(c)]; e < grid.start[static_cast<std::size_t>(c) + 1]; ++e) {
              const Entry& en = grid.sorted[static_cast<std::size_t>(e)];
              ++looked;
              if (!en.original) continue;
              const std::int32_t site = en.site + m;
              if (site == self) continue;
              if (raw_primary(g, s, i, site) > (best.last().primary + 1.0) * quantum) continue;
              best.offer(make_key(g, s, i, site));
            }
          }
      }
  }
  return looked;
}

}  // namespace

CellListStats nearest_by_cell_list(const Geometry& g, const State& s, int count, SiteLists& out, int threads,
                                   double margin) {
  const int n = static_cast<int>(s.size());
  out.width = count;
  out.sites.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(count));
  const Grid grid = make_grid(g, make_entries(g, s, margin), margin);
  const int nx = grid.nx, ny = grid.ny;
  const double x0 = grid.x0, y0 = grid.y0, cell = grid.cell;

  std::atomic<int> fallbacks{0}, past_margin{0};
  std::atomic<long long> looked_at{0}, cells_looked_into{0};
  const double quantum = g.metric == Metric::Manhattan ? g.length_quantum : g.area_quantum;
  const bool periodic = g.periodic_x || g.periodic_y;
  parallel_for(threads, n, [&](int begin, int end) {
    Best best(count, g.ties);
    Gathered gathered(count);
    long long looked = 0, cells = 0;
    for (int i = begin; i < end; ++i) {
      best.clear();
      gathered.clear();
      const double xi = s.x[static_cast<std::size_t>(i)], yi = s.y[static_cast<std::size_t>(i)];
      const int cx = grid.column(xi), cy = grid.row(yi);
      const std::int32_t self = i * g.image_count;
      // Beyond the ghost margin a missing image or periodic copy could hide.
      double ghost_bound = std::numeric_limits<double>::infinity();
      for (int m = 1; m < g.image_count; ++m) {
        const Image& im = g.images[static_cast<std::size_t>(m)];
        if (im.mirror_x) ghost_bound = std::min(ghost_bound, std::fabs(xi - 0.5 * im.offset_x) + margin);
        if (im.mirror_y) ghost_bound = std::min(ghost_bound, std::fabs(yi - 0.5 * im.offset_y) + margin);
      }
      if (g.periodic_x) ghost_bound = std::min(ghost_bound, std::min(xi - g.left, g.right - xi) + margin);
      if (g.periodic_y) ghost_bound = std::min(ghost_bound, std::min(yi - g.bottom, g.top - yi) + margin);
      bool certified = false, past = false;
      for (int ring = 0;; ++ring) {
        for_each_cell_of_ring(cx, cy, ring, nx, ny, [&](int gx, int gy) {
          ++cells;
          const int c = gy * nx + gx;
          const std::int32_t first = grid.start[static_cast<std::size_t>(c)], stop = grid.start[static_cast<std::size_t>(c) + 1];
          looked += stop - first;
          for (std::int32_t e = first; e < stop; ++e) {
            const Entry& en = grid.sorted[static_cast<std::size_t>(e)];
            if (en.site == self) continue;
            if (periodic) {
              // Most sites lose on the distance alone, measured from the entry's
              // own copy of the position; one quantum of slack so that no
              // rounding of this shortcut can reject a site the full key keeps.
              if (best.full()) {
                double dx, dy;
                difference(g, xi, yi, en.x, en.y, dx, dy);
                const double raw = g.metric == Metric::Manhattan ? std::fabs(dx) + std::fabs(dy) : dx * dx + dy * dy;
                if (raw > (best.last().primary + 1.0) * quantum) continue;
              }
              best.offer(make_key(g, s, i, en.site));
              continue;
            }
            double dx, dy;
            difference(g, xi, yi, en.x, en.y, dx, dy);
            gathered.offer(primary_of(g, dx, dy), e);
          }
        });
        if (!periodic) gathered.end_ring();
        const bool full = periodic ? best.full() : gathered.full();
        const double worst = !full ? 0.0 : periodic ? best.last().primary : gathered.worst();
        // How far the searched square reaches on each side; a border cell
        // holds whatever lies past it.
        const double inf = std::numeric_limits<double>::infinity();
        const double left = cx - ring <= 0 ? inf : xi - (x0 + (cx - ring) * cell);
        const double right = cx + ring >= nx - 1 ? inf : x0 + (cx + ring + 1) * cell - xi;
        const double below = cy - ring <= 0 ? inf : yi - (y0 + (cy - ring) * cell);
        const double above = cy + ring >= ny - 1 ? inf : y0 + (cy + ring + 1) * cell - yi;
        const bool everything = left == inf && right == inf && below == inf && above == inf;
        const double square = std::min(std::min(left, right), std::min(below, above));
        const double reach = std::min(square, ghost_bound);
        // Every site outside has a raw distance >= reach, so a quantised one >= bound.
        const double bound = reach == inf ? reach : quantise_primary(g, g.metric == Metric::Manhattan ? reach : reach * reach);
        if (full && worst < bound) {
          certified = true;
          break;
        }
        // Past the ghost margin more rings cannot certify: search the images.
        if (full && square >= ghost_bound) {
          past = true;
          break;
        }
        if (everything) {
          past = full;
          break;
        }
      }
      if (!periodic && (certified || past))
        gathered.into(best, [&](std::int32_t e) {
          const Entry& en = grid.sorted[static_cast<std::size_t>(e)];
          return key_at(g, xi, yi, en.x, en.y, en.site);
        });
      std::int32_t* o = out.of(i);
      if (past) {
        ++past_margin;
        looked += search_past_margin(g, s, grid, i, best);
        certified = true;
      }
      if (certified) {
        for (int k = 0; k < count; ++k) o[k] = best.keys()[static_cast<std::size_t>(k)].site;
      } else {
        ++fallbacks;
        looked += static_cast<long long>(n) * g.image_count;
        nearest_by_brute_force(g, s, i, count, o);
      }
    }
    looked_at += looked;
    cells_looked_into += cells;
  });
  return {fallbacks.load(), past_margin.load(), looked_at.load(), cells_looked_into.load(), cell};
}

}  // namespace maniac::sim
