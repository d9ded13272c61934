#include "sim/report/gas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>

#include "sim/geometry.hpp"
#include "sim/report/canvas.hpp"
#include "sim/report/plot.hpp"

namespace maniac::report {

namespace {

using namespace maniac::sim;

constexpr double kScale = 11;  // pixels a lattice spacing
// A panel's longer side at most, so that a large vessel (the million-point
// scene) still makes a picture a browser shows: its spacing drawn smaller.
constexpr double kLargestPanel = 720;
// And at least this, so that a region of few spacings (the Metropolis box,
// 14 disks across) is not drawn as a thumbnail.
constexpr double kSmallestPanel = 220;
constexpr double kGap = 16, kMargin = 46, kTop = 62, kBarWidth = 110, kLegend = 44;

struct Panel {
  double left, top;  // pixel origin of the region's upper-left corner
  const PictureFrame* f;
  double scale;  // pixels a unit of length
  double px(double x) const { return left + (x - f->left) * scale; }
  double py(double y) const { return top + (f->top - y) * scale; }
};

// The gas at the start, as the frame gives it.
void outline(cairo_t* cr, const Panel& p, const PictureFrame& f) {
  if (f.outline.empty()) return;
  cairo_move_to(cr, p.px(f.outline[0][0]), p.py(f.outline[0][1]));
  for (const auto& q : f.outline) cairo_line_to(cr, p.px(q[0]), p.py(q[1]));
  const double dash[] = {4, 3};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
  cairo_set_line_width(cr, 1.2);
  cairo_stroke(cr);
  cairo_set_dash(cr, dash, 0, 0);
}

// A side's line: a wall solid, an open side dashed, a periodic side dotted.
void side_style(cairo_t* cr, WallModel w) {
  // Open: long grey dashes, apart from the outline's short ones; dotted: zero-length dashes, each a round cap.
  static const double dashed[] = {12, 6}, dotted[] = {0, 4.5};
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  cairo_set_line_width(cr, 2);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  if (w == WallModel::Open) {
    cairo_set_source_rgb(cr, 0.40, 0.40, 0.40);
    cairo_set_dash(cr, dashed, 2, 0);
  } else if (w == WallModel::Periodic) {
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_dash(cr, dotted, 2, 0);
  } else {
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);  // the corners closed, as a rectangle's
    cairo_set_dash(cr, dashed, 0, 0);
  }
}

void line(cairo_t* cr, double x0, double y0, double x1, double y1) {
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_stroke(cr);
}

// The four sides, each as the frame says it behaves.
void sides(cairo_t* cr, double l, double t, double w, double h, const Walls& s) {
  side_style(cr, s.left), line(cr, l, t, l, t + h);
  side_style(cr, s.right), line(cr, l + w, t, l + w, t + h);
  side_style(cr, s.top), line(cr, l, t, l + w, t);
  side_style(cr, s.bottom), line(cr, l, t + h, l + w, t + h);
  side_style(cr, WallModel::Mirror);
}

// The kinds of side in the frame, in the legend's order, each once.
std::vector<WallModel> side_kinds(const Walls& s) {
  std::vector<WallModel> out;
  for (WallModel w : {s.left, s.right, s.bottom, s.top})
    if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  return out;
}

// Tick values kept at least `room` pixels apart (the first of a crowded pair stays).
std::vector<double> apart(const std::vector<double>& ticks, double scale, double room) {
  std::vector<double> out;
  for (double t : ticks)
    if (std::none_of(out.begin(), out.end(), [&](double u) { return std::fabs(u - t) * scale < room; })) out.push_back(t);
  return out;
}

// The mesh's cells at a snapshot's positions; the count of tangled ones.
int mesh(cairo_t* cr, const Panel& p, const Geometry& g, const std::vector<MeshCell>& cells, const State& st) {
  int tangled = 0;
  for (const MeshCell& c : cells) {
    double x[4], y[4];
    for (int k = 0; k < 4; ++k) x[k] = site_x(g, st, c.corner[k]), y[k] = site_y(g, st, c.corner[k]);
    // Twice the area: the cross product of the diagonals (corners counter-clockwise).
    const bool bad = !((x[2] - x[0]) * (y[3] - y[1]) - (x[3] - x[1]) * (y[2] - y[0]) > 0);
    cairo_move_to(cr, p.px(x[0]), p.py(y[0]));
    for (int k = 1; k < 4; ++k) cairo_line_to(cr, p.px(x[k]), p.py(y[k]));
    cairo_close_path(cr);
    if (bad) {
      ++tangled;
      cairo_set_source_rgba(cr, 0.90, 0.10, 0.10, 0.55);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.75, 0.0, 0.0);
      cairo_set_line_width(cr, 1.4);
    } else {
      cairo_set_source_rgb(cr, 0.58, 0.64, 0.76);
      cairo_set_line_width(cr, 0.8);
    }
    cairo_stroke(cr);
  }
  return tangled;
}

double speed(const State& s, std::size_t i) { return std::hypot(s.vx[i], s.vy[i]); }

// Points finer than a pixel (a million-point scene): drawn each, they would
// be a black block of outlines. Instead each pixel shows its points' mean
// speed (or the one colour), at full strength where it holds at least half
// the points the starting lattice puts in a pixel (a pixel holds whole
// lattice columns and rows, so at the start the counts alternate: a stricter
// threshold draws that alternation as a grid) and fading where it holds
// fewer; at most 80% opaque, so that the outline of the start, drawn over
// it, and the dark end of the ramp both stay legible.
constexpr double kDenseOpacity = 0.8;
void density(cairo_t* cr, const Panel& p, double vw, double vh, const State& st, double points_a_pixel,
             const std::function<Colour(double)>& colour) {
  const int w = static_cast<int>(std::ceil(vw)), h = static_cast<int>(std::ceil(vh));
  std::vector<double> count(static_cast<std::size_t>(w) * h), sum(count.size());
  for (std::size_t i = 0; i < st.size(); ++i) {
    const double fx = std::floor(p.px(st.x[i]) - p.left), fy = std::floor(p.py(st.y[i]) - p.top);
    if (!(fx >= 0 && fx < w && fy >= 0 && fy < h)) continue;
    const std::size_t k = static_cast<std::size_t>(fy) * w + static_cast<std::size_t>(fx);
    count[k] += 1;
    sum[k] += speed(st, i);
  }
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * w + x;
      auto* px = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride) + x;
      if (count[k] == 0) {
        *px = 0;
        continue;
      }
      const double a = kDenseOpacity * std::min(1.0, count[k] / (0.5 * points_a_pixel));
      const Colour c = colour(sum[k] / count[k]);
      const auto byte = [&](double v) { return static_cast<std::uint32_t>(std::lround(255 * std::clamp(v, 0.0, 1.0) * a)); };
      *px = byte(1) << 24 | byte(c.r) << 16 | byte(c.g) << 8 | byte(c.b);  // premultiplied, as cairo keeps it
    }
  cairo_surface_mark_dirty(img);
  cairo_set_source_surface(cr, img, p.left, p.top);
  cairo_paint(cr);
  cairo_surface_destroy(img);
}

// One entry of the legend: its sample drawn at (x, y) in a 22 px box, then its words.
struct LegendEntry {
  std::function<void(cairo_t*, double, double)> sample;
  std::string words;
};

constexpr double kLegendFont = 11, kSample = 22, kEntryGap = 26, kLegendRow = 22;

double words_width(cairo_t* cr, const std::string& s) {
  cairo_set_font_size(cr, kLegendFont);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

std::vector<LegendEntry> legend(const PictureFrame& f, bool mesh_drawn, Colour one) {
  std::vector<LegendEntry> out;
  for (WallModel w : side_kinds(f.sides))
    out.push_back({[w](cairo_t* cr, double x, double y) { side_style(cr, w), line(cr, x, y, x + kSample, y), side_style(cr, WallModel::Mirror); },
                   side_name(w)});
  if (!f.outline.empty())
    out.push_back({[](cairo_t* cr, double x, double y) {
                     const double dash[] = {4, 3};
                     cairo_set_dash(cr, dash, 2, 0);
                     cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
                     cairo_set_line_width(cr, 1.2);
                     line(cr, x, y, x + kSample, y);
                     cairo_set_dash(cr, dash, 0, 0);
                   },
                   f.outline_is});
  if (!f.by_speed)
    out.push_back({[one](cairo_t* cr, double x, double y) {
                     cairo_new_path(cr);  // the words before leave a current point
                     cairo_arc(cr, x + kSample / 2, y, 5, 0, 2 * M_PI);
                     set(cr, one);
                     cairo_fill_preserve(cr);
                     cairo_set_source_rgba(cr, 0, 0, 0, 0.55);
                     cairo_set_line_width(cr, 0.5);
                     cairo_stroke(cr);
                   },
                   f.point_is});
  if (mesh_drawn) {
    out.push_back({[](cairo_t* cr, double x, double y) {
                     cairo_set_source_rgb(cr, 0.58, 0.64, 0.76);
                     cairo_set_line_width(cr, 0.8);
                     cairo_rectangle(cr, x, y - 6, kSample, 12);
                     cairo_stroke(cr);
                   },
                   "mesh cell"});
    out.push_back({[](cairo_t* cr, double x, double y) {
                     cairo_set_source_rgba(cr, 0.90, 0.10, 0.10, 0.55);
                     cairo_rectangle(cr, x, y - 6, kSample, 12);
                     cairo_fill(cr);
                   },
                   "tangled cell (J <= 0)"});
  }
  return out;
}

// The legend's rows: entries placed left to right from x0, a new row when the next would pass `right`.
std::vector<std::vector<std::pair<double, const LegendEntry*>>> legend_rows(cairo_t* cr, const std::vector<LegendEntry>& entries, double x0,
                                                                          double right) {
  std::vector<std::vector<std::pair<double, const LegendEntry*>>> rows(1);
  double x = x0;
  for (const LegendEntry& e : entries) {
    const double w = kSample + 6 + words_width(cr, e.words);
    if (x > x0 && x + w > right) rows.emplace_back(), x = x0;
    rows.back().push_back({x, &e});
    x += w + kEntryGap;
  }
  return rows;
}

}  // namespace

double panel_scale(const PictureFrame& f) {
  const double longer = std::max(f.right - f.left, f.top - f.bottom);
  return std::clamp(kScale / f.spacing, kSmallestPanel / longer, kLargestPanel / longer);
}

std::string gas_key(const PictureFrame& f) {
  std::string key = f.key();
  if (panel_scale(f) * f.spacing < 1)
    key += f.by_speed ? "; the points are finer than a pixel: each pixel shows the mean speed of its points, full where it holds at least half "
                        "as many as the starting lattice and paler where it holds fewer"
                      : "; the points are finer than a pixel: each pixel full where it holds at least half as many as the "
                        "starting lattice and paler where it holds fewer";
  return key;
}

GasPicture render_gas(const Scene& scene, const PictureFrame& f, const std::vector<MeshCell>& cells, const std::vector<Snapshot>& snaps,
                      const std::string& title) {
  GasPicture out;
  out.title = title;
  const double scale = panel_scale(f);
  const double vw = (f.right - f.left) * scale, vh = (f.top - f.bottom) * scale;
  const int n = std::max<int>(1, static_cast<int>(snaps.size()));
  const double bar = f.by_speed ? kBarWidth : 20;  // the speed scale, or a right margin
  // At least wide enough for the title and the legend; the panels are centred.
  const double panels = n * vw + (n - 1) * kGap;
  out.width = static_cast<int>(std::ceil(std::max(kMargin + panels + bar, 900.0)));
  const double x0 = (out.width - bar - panels + kMargin) / 2;
  const Geometry g = make_geometry(scene);
  const Colour one = palette(0);
  const std::vector<LegendEntry> entries = legend(f, !cells.empty(), one);
  std::size_t legend_lines = 1;
  {
    Canvas measure(1, 1);
    legend_lines = legend_rows(measure.cr(), entries, x0, out.width - 10).size();
  }
  out.height = static_cast<int>(std::ceil(kTop + vh + 34 + kLegend + (legend_lines - 1) * kLegendRow));

  double vmax = 0;
  if (f.by_speed)
    for (const Snapshot& s : snaps)
      for (std::size_t i = 0; i < s.state.size(); ++i) vmax = std::max(vmax, speed(s.state, i));
  const std::vector<double> ticks = nice_ticks(0, vmax > 0 ? vmax : 1, 5);
  const double top_speed = std::max(vmax > 0 ? vmax : 1, ticks.back());
  // A point's radius in pixels: the frame's to scale, else a dot sized to the picture (2.7 px at 11 px a spacing).
  const double radius = f.radius > 0 ? f.radius * scale : std::clamp(0.245 * scale * f.spacing, 0.4, 2.7);
  // The copies of a point across a periodic side that reach into the region.
  const double width = f.right - f.left, height = f.top - f.bottom, reach = radius / scale;
  const bool wrap_x = f.sides.left == WallModel::Periodic && f.sides.right == WallModel::Periodic;
  const bool wrap_y = f.sides.bottom == WallModel::Periodic && f.sides.top == WallModel::Periodic;
  const bool dense = scale * f.spacing < 1;  // more than a point a pixel: the density raster instead of the dots

  Canvas canvas(out.width, out.height);
  cairo_t* cr = canvas.cr();
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, title, out.width / 2.0, 10, 0.5, 0, 15);
  for (int k = 0; k < n && k < static_cast<int>(snaps.size()); ++k) {
    const Snapshot& s = snaps[static_cast<std::size_t>(k)];
    const Panel p{x0 + k * (vw + kGap), kTop, &f, scale};
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, fmt::format("cycle {}", s.cycle), p.left + vw / 2, kTop - 30, 0.5, 0, 13);
    if (!s.note.empty()) text(cr, "(the last whole sweep)", p.left + vw / 2, kTop - 9, 0.5, 0.5, 10);
    cairo_save(cr);
    cairo_rectangle(cr, p.left, p.top, vw, vh);
    cairo_clip(cr);
    cairo_set_source_rgb(cr, 0.985, 0.985, 0.985);
    cairo_paint(cr);
    out.tangled_cells += mesh(cr, p, g, cells, s.state);
    if (!dense) outline(cr, p, f);
    const auto colour = [&](double v) { return f.by_speed ? ramp(v / top_speed) : one; };
    if (dense) density(cr, p, vw, vh, s.state, 1 / ((scale * f.spacing) * (scale * f.spacing)), colour), outline(cr, p, f);
    for (std::size_t i = 0; i < (dense ? 0 : s.state.size()); ++i) {
      const double x = s.state.x[i], y = s.state.y[i];
      for (double dx : {0.0, -width, width}) {
        if (dx != 0 && !(wrap_x && (dx > 0 ? x - f.left < reach : f.right - x < reach))) continue;
        for (double dy : {0.0, -height, height}) {
          if (dy != 0 && !(wrap_y && (dy > 0 ? y - f.bottom < reach : f.top - y < reach))) continue;
          cairo_arc(cr, p.px(x + dx), p.py(y + dy), radius, 0, 2 * M_PI);
          set(cr, colour(speed(s.state, i)));
          cairo_fill_preserve(cr);
          cairo_set_source_rgba(cr, 0, 0, 0, 0.55);
          cairo_set_line_width(cr, 0.5);
          cairo_stroke(cr);
        }
      }
    }
    cairo_restore(cr);
    sides(cr, p.left, p.top, vw, vh, f.sides);
    // Coordinates: x under every panel, y beside the first; the ends anchored
    // inward, so that neighbouring panels' labels do not meet in the gap.
    for (double x : apart(f.x_ticks, scale, 34))
      text(cr, fmt::format("{:g}", x), p.px(x), p.top + vh + 4, x == f.left ? 0 : x == f.right ? 1 : 0.5, 0, 10);
    if (k == 0)
      for (double y : apart(f.y_ticks, scale, 14)) text(cr, fmt::format("{:g}", y), p.left - 4, p.py(y), 1, y == f.top ? 0 : y == f.bottom ? 1 : 0.5, 10);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, "y", x0 - 38, kTop + vh / 2, 0, 0.5, 12);
  text(cr, fmt::format("x ({})", f.units), x0 + panels / 2, kTop + vh + 18, 0.5, 0, 12);

  if (f.by_speed) {  // the speed scale
    const double bx = out.width - kBarWidth + 22, bh = vh * 0.6, by = kTop + (vh - bh) / 2;
    for (int i = 0; i < 100; ++i) {
      const Colour c = ramp((i + 0.5) / 100);
      cairo_set_source_rgba(cr, c.r, c.g, c.b, dense ? kDenseOpacity : 1.0);  // as the panels draw it
      cairo_rectangle(cr, bx, by + bh * (1 - (i + 1) / 100.0), 16, bh / 100 + 0.5);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, bx + 0.5, by + 0.5, 16, bh);
    cairo_stroke(cr);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
    for (double t : ticks)
      text(cr, fmt::format("{:.{}f}", t, std::max(0, static_cast<int>(std::ceil(-std::log10(step))))), bx + 20, by + bh * (1 - t / top_speed), 0,
           0.5, 10);
    text(cr, "speed", bx, by - 26, 0, 0, 12);
    text(cr, "(spacings/time)", bx - 10, by - 12, 0, 0, 10);
  }

  // The legend.
  const auto rows = legend_rows(cr, entries, x0, out.width - 10);
  double ly = kTop + vh + 34 + kLegend / 2 - 4;
  for (const auto& row : rows) {
    for (const auto& [x, e] : row) {
      e->sample(cr, x, ly);
      cairo_set_source_rgb(cr, 0, 0, 0);
      text(cr, e->words, x + kSample + 6, ly, 0, 0.5, kLegendFont);
    }
    ly += kLegendRow;
  }
  out.png = canvas.png();
  return out;
}

}  // namespace maniac::report
