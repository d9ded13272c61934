#include "sim/report/gas.hpp"

#include <algorithm>
#include <cmath>

#include "sim/geometry.hpp"
#include "sim/report/canvas.hpp"
#include "sim/report/plot.hpp"

namespace maniac::report {

namespace {

using namespace maniac::sim;

constexpr double kScale = 11;  // pixels a lattice spacing
constexpr double kGap = 16, kMargin = 46, kTop = 62, kBarWidth = 110, kLegend = 44;

struct Panel {
  double left, top;  // pixel origin of the vessel's upper-left corner
  const Scene* s;
  double px(double x) const { return left + (x - s->left) * kScale; }
  double py(double y) const { return top + (s->top - y) * kScale; }
};

// The gas at the start: the flat surface and the triangle hanging below it.
void outline(cairo_t* cr, const Panel& p, const Scene& s) {
  const double half = 0.5 * s.prominence_base, c = s.prominence_centre;
  const double pts[][2] = {{s.left, s.gas_top},
                           {s.left, s.surface},
                           {c - half, s.surface},
                           {c, s.surface - s.prominence_height},
                           {c + half, s.surface},
                           {s.right, s.surface},
                           {s.right, s.gas_top}};
  cairo_move_to(cr, p.px(pts[0][0]), p.py(pts[0][1]));
  for (const auto& q : pts) cairo_line_to(cr, p.px(q[0]), p.py(q[1]));
  const double dash[] = {4, 3};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
  cairo_set_line_width(cr, 1.2);
  cairo_stroke(cr);
  cairo_set_dash(cr, dash, 0, 0);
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

}  // namespace

GasPicture render_gas(const Scene& scene, const std::vector<MeshCell>& cells, const std::vector<Snapshot>& snaps, const std::string& title) {
  GasPicture out;
  out.title = title;
  const double vw = (scene.right - scene.left) * kScale, vh = (scene.top - scene.bottom) * kScale;
  const int n = std::max<int>(1, static_cast<int>(snaps.size()));
  // At least wide enough for the title and the legend; the panels are centred.
  const double panels = n * vw + (n - 1) * kGap;
  out.width = static_cast<int>(std::ceil(std::max(kMargin + panels + kBarWidth, 900.0)));
  const double x0 = (out.width - kBarWidth - panels + kMargin) / 2;
  out.height = static_cast<int>(std::ceil(kTop + vh + 34 + kLegend));
  const Geometry g = make_geometry(scene);

  double vmax = 0;
  for (const Snapshot& s : snaps)
    for (std::size_t i = 0; i < s.state.size(); ++i) vmax = std::max(vmax, speed(s.state, i));
  const std::vector<double> ticks = nice_ticks(0, vmax > 0 ? vmax : 1, 5);
  const double top_speed = std::max(vmax > 0 ? vmax : 1, ticks.back());

  Canvas canvas(out.width, out.height);
  cairo_t* cr = canvas.cr();
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, title, out.width / 2.0, 10, 0.5, 0, 15);
  for (int k = 0; k < n && k < static_cast<int>(snaps.size()); ++k) {
    const Snapshot& s = snaps[static_cast<std::size_t>(k)];
    const Panel p{x0 + k * (vw + kGap), kTop, &scene};
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, fmt::format("cycle {}", s.cycle), p.left + vw / 2, kTop - 30, 0.5, 0, 13);
    if (!s.note.empty()) text(cr, "(the last whole sweep)", p.left + vw / 2, kTop - 9, 0.5, 0.5, 10);
    cairo_save(cr);
    cairo_rectangle(cr, p.left, p.top, vw, vh);
    cairo_clip(cr);
    cairo_set_source_rgb(cr, 0.985, 0.985, 0.985);
    cairo_paint(cr);
    out.tangled_cells += mesh(cr, p, g, cells, s.state);
    outline(cr, p, scene);
    for (std::size_t i = 0; i < s.state.size(); ++i) {
      cairo_arc(cr, p.px(s.state.x[i]), p.py(s.state.y[i]), 2.7, 0, 2 * M_PI);
      set(cr, ramp(speed(s.state, i) / top_speed));
      cairo_fill_preserve(cr);
      cairo_set_source_rgba(cr, 0, 0, 0, 0.55);
      cairo_set_line_width(cr, 0.5);
      cairo_stroke(cr);
    }
    cairo_restore(cr);
    // The walls.
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_set_line_width(cr, 2);
    cairo_rectangle(cr, p.left, p.top, vw, vh);
    cairo_stroke(cr);
    // Coordinates: x under every panel, y beside the first.
    for (double x : {scene.left, scene.axis(), scene.right})
      text(cr, fmt::format("{:g}", x), p.px(x), p.top + vh + 4, 0.5, 0, 10);
    if (k == 0)
      for (double y : {scene.bottom, scene.surface, scene.top})
        text(cr, fmt::format("{:g}", y), p.left - 4, p.py(y), 1, 0.5, 10);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, "y", x0 - 38, kTop + vh / 2, 0, 0.5, 12);
  text(cr, "x (lattice spacings)", x0 + panels / 2, kTop + vh + 18, 0.5, 0, 12);

  // The speed scale.
  const double bx = out.width - kBarWidth + 22, bh = vh * 0.6, by = kTop + (vh - bh) / 2;
  for (int i = 0; i < 100; ++i) {
    set(cr, ramp((i + 0.5) / 100));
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

  // The legend.
  const double ly = out.height - kLegend / 2 - 4;
  double lx = x0;
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  cairo_set_line_width(cr, 2);
  cairo_move_to(cr, lx, ly);
  cairo_line_to(cr, lx + 22, ly);
  cairo_stroke(cr);
  text(cr, "wall", lx + 28, ly, 0, 0.5, 11);
  lx += 80;
  const double dash[] = {4, 3};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
  cairo_set_line_width(cr, 1.2);
  cairo_move_to(cr, lx, ly);
  cairo_line_to(cr, lx + 22, ly);
  cairo_stroke(cr);
  cairo_set_dash(cr, dash, 0, 0);
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, "gas at cycle 0 (surface and prominence)", lx + 28, ly, 0, 0.5, 11);
  lx += 270;
  if (!cells.empty()) {
    cairo_set_source_rgb(cr, 0.58, 0.64, 0.76);
    cairo_set_line_width(cr, 0.8);
    cairo_rectangle(cr, lx, ly - 6, 22, 12);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, "mesh cell", lx + 28, ly, 0, 0.5, 11);
    lx += 95;
    cairo_set_source_rgba(cr, 0.90, 0.10, 0.10, 0.55);
    cairo_rectangle(cr, lx, ly - 6, 22, 12);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, "tangled cell (J <= 0)", lx + 28, ly, 0, 0.5, 11);
  }
  out.png = canvas.png();
  return out;
}

}  // namespace maniac::report
