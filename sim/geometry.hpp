// Where a neighbour is: a "site" is a point or one of its mirror images across
// the walls, numbered site = point * image_count + image (image 0 = the point
// itself). Mirror walls act as planes of symmetry: the gas beyond the wall is
// the reflection of the gas inside it, so images are candidates like points.
// Periodic sides are handled by the minimum-image difference instead.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "sim/scene.hpp"
#include "sim/state.hpp"

namespace maniac::sim {

// x' = mirror_x ? offset_x - x : x (and the same for y); offset = 2 * wall.
struct Image {
  bool mirror_x = false, mirror_y = false;
  double offset_x = 0.0, offset_y = 0.0;
  int wall_count() const { return int(mirror_x) + int(mirror_y); }
};

struct Geometry {
  std::vector<Image> images;  // images[0] is the identity
  int image_count = 1;
  bool periodic_x = false, periodic_y = false;
  double period_x = 0.0, period_y = 0.0;
  double axis = 0.0;  // the mirror axis x = axis (for the tie rule)
  double left = 0.0, right = 0.0, bottom = 0.0, top = 0.0;  // the vessel
  // Ranking quanta: distances are compared on a grid of spacing * 2^-24, so
  // that rounding of the coordinates (about 1e-15) cannot split an exact tie
  // of the lattice (method-notes: the tie rule must see ties as ties).
  double length_quantum = 1.0 / 16777216.0;
  double area_quantum = 1.0 / 16777216.0;
  Metric metric = Metric::Manhattan;
  TieRule ties = TieRule::Max;

  int point_of(std::int32_t site) const { return site / image_count; }
  int image_of(std::int32_t site) const { return site % image_count; }
  bool has_images() const { return image_count > 1; }
};

Geometry make_geometry(const Scene& scene);

inline double site_x(const Geometry& g, const State& s, std::int32_t site) {
  const Image& im = g.images[static_cast<std::size_t>(g.image_of(site))];
  const double x = s.x[static_cast<std::size_t>(g.point_of(site))];
  return im.mirror_x ? im.offset_x - x : x;
}
inline double site_y(const Geometry& g, const State& s, std::int32_t site) {
  const Image& im = g.images[static_cast<std::size_t>(g.image_of(site))];
  const double y = s.y[static_cast<std::size_t>(g.point_of(site))];
  return im.mirror_y ? im.offset_y - y : y;
}

// Minimum-image difference along a periodic axis.
inline double wrap_difference(double d, double period) {
  if (d >= 0.5 * period) return d - period;
  if (d < -0.5 * period) return d + period;
  return d;
}

// The ranking key of site relative to point i: smaller ranks first. The
// first five are whole numbers of quanta (rounded to the nearest, so a lattice value sits mid-bin) (held in doubles); r2 is also kept exact.
struct Key {
  double primary;  // |dx| + |dy| or r^2, per the metric, in quanta
  double maxq;     // max(|dx|, |dy|) in quanta
  double r2q;      // r^2 in quanta
  double toward;   // dx * side(i) in quanta: negative when the site lies toward the axis
  double dy;       // in quanta
  std::int32_t site;
  double r2;       // exact r^2 (not part of the ranking)
};

// Nearest whole number (ties to even) for |v| < 2^51, without a call into
// libm: adding and removing 1.5 * 2^52 leaves no fraction bits (IEEE
// arithmetic; the project never builds with -ffast-math, which would fold it).
inline double nearest_whole(double v) {
  constexpr double magic = 6755399441055744.0;  // 1.5 * 2^52
  return (v + magic) - magic;
}

// The quantised primary distance: what a search bound is compared against.
inline double quantise_primary(const Geometry& g, double raw) {
  return nearest_whole(raw / (g.metric == Metric::Manhattan ? g.length_quantum : g.area_quantum));
}

// The raw primary distance alone: cheap enough to reject most sites before the full key.
inline double raw_primary(const Geometry& g, const State& s, int i, std::int32_t site) {
  double dx = site_x(g, s, site) - s.x[static_cast<std::size_t>(i)];
  double dy = site_y(g, s, site) - s.y[static_cast<std::size_t>(i)];
  if (g.periodic_x) dx = wrap_difference(dx, g.period_x);
  if (g.periodic_y) dy = wrap_difference(dy, g.period_y);
  return g.metric == Metric::Manhattan ? std::fabs(dx) + std::fabs(dy) : dx * dx + dy * dy;
}

// The first key of a site at the difference (dx, dy), periodic sides
// wrapped: what precedes compares first, so a site whose primary is above
// another's count-th best's cannot rank among them whatever its other keys.
// A run that has blown up (points at inf or nan) must still give an
// ordering the sorts can rely on: such a site's primary is infinity.
inline double primary_of(const Geometry& g, double dx, double dy) {
  const double primary = quantise_primary(g, g.metric == Metric::Manhattan ? std::fabs(dx) + std::fabs(dy) : dx * dx + dy * dy);
  return primary <= std::numeric_limits<double>::max() ? primary : std::numeric_limits<double>::infinity();
}

// The difference from a point at (xi, yi) to a site at (sx, sy), periodic sides wrapped.
inline void difference(const Geometry& g, double xi, double yi, double sx, double sy, double& dx, double& dy) {
  dx = sx - xi;
  dy = sy - yi;
  if (g.periodic_x) dx = wrap_difference(dx, g.period_x);
  if (g.periodic_y) dy = wrap_difference(dy, g.period_y);
}

// The key of a site at (sx, sy) relative to a point at (xi, yi).
inline Key key_at(const Geometry& g, double xi, double yi, double sx, double sy, std::int32_t site) {
  double dx, dy;
  difference(g, xi, yi, sx, sy, dx, dy);
  const double r2 = dx * dx + dy * dy;
  const double side = xi > g.axis ? 1.0 : (xi < g.axis ? -1.0 : 0.0);
  const double primary = primary_of(g, dx, dy);
  const double q = g.length_quantum;
  // A blown-up site ranks last, by index.
  if (primary == std::numeric_limits<double>::infinity()) return {primary, 0, 0, 0, 0, site, r2};
  return {primary, nearest_whole(std::fmax(std::fabs(dx), std::fabs(dy)) / q), nearest_whole(r2 / g.area_quantum),
          nearest_whole(dx * side / q), nearest_whole(dy / q), site, r2};
}

inline Key make_key(const Geometry& g, const State& s, int i, std::int32_t site) {
  return key_at(g, s.x[static_cast<std::size_t>(i)], s.y[static_cast<std::size_t>(i)], site_x(g, s, site), site_y(g, s, site), site);
}

// The primary alone of site relative to point i (make_key's first key).
inline double primary_key(const Geometry& g, const State& s, int i, std::int32_t site) {
  double dx, dy;
  difference(g, s.x[static_cast<std::size_t>(i)], s.y[static_cast<std::size_t>(i)], site_x(g, s, site), site_y(g, s, site), dx, dy);
  return primary_of(g, dx, dy);
}

// The tie rule. Every component but the last is mirror-invariant, so mirror
// partners rank their mirrored sites in the same order.
inline bool precedes(const Key& a, const Key& b, TieRule rule) {
  if (a.primary != b.primary) return a.primary < b.primary;
  if (rule == TieRule::Max) {
    // Diagonals before points two along an axis; a lower site before a
    // higher one (the vacuum is below: ties there break first); then toward
    // the axis, which only ever parts a mirror pair (dx, dy), (-dx, dy).
    if (a.maxq != b.maxq) return a.maxq < b.maxq;
    if (a.dy != b.dy) return a.dy < b.dy;
    if (a.toward != b.toward) return a.toward < b.toward;
  } else if (rule == TieRule::Euclidean) {
    if (a.r2q != b.r2q) return a.r2q < b.r2q;
    if (a.toward != b.toward) return a.toward < b.toward;
    if (a.dy != b.dy) return a.dy < b.dy;
  }
  return a.site < b.site;
}

}  // namespace maniac::sim
