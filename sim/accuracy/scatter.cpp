#include "sim/accuracy/scatter.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace maniac::accuracy {

namespace {

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

// Log axes span whole decades; a linear axis its nice ticks.
std::vector<double> ticks(Range& r, bool log) {
  if (!(r.lo <= r.hi)) r = {log ? 1e-3 : 0.0, 1.0};
  std::vector<double> t;
  if (log) {
    const int a = static_cast<int>(std::floor(std::log10(r.lo))), b = static_cast<int>(std::ceil(std::log10(r.hi)));
    r = {std::pow(10.0, a), std::pow(10.0, std::max(b, a + 1))};
    for (int e = a; e <= std::max(b, a + 1); ++e) t.push_back(std::pow(10.0, e));
    return t;
  }
  if (r.hi == r.lo) r.hi = r.lo + 1;
  t = report::nice_ticks(r.lo, r.hi);
  r = {std::min(r.lo, t.front()), std::max(r.hi, t.back())};
  return t;
}

std::string tick_text(double v, bool log) {
  if (log) return fmt::format("1e{}", static_cast<int>(std::lround(std::log10(v))));
  return fmt::format("{:g}", v);
}

}  // namespace

std::string render_scatter_png(const Scatter& p) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, p.width, p.height);
  cairo_t* cr = cairo_create(surface);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  Range xr, yr;
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (usable(s.x[i], true) && usable(s.y[i], p.log_y)) {
        xr.add(s.x[i]);
        yr.add(s.y[i]);
      }
  for (double f : p.floor_y)
    if (usable(f, p.log_y)) yr.add(f);
  const auto xt = ticks(xr, true), yt = ticks(yr, p.log_y);
  const double legend_w = 290, left = 80, top = 40, right = p.width - legend_w - 20, bottom = p.height - 60;
  auto X = [&](double v) { return left + (std::log10(v) - std::log10(xr.lo)) / (std::log10(xr.hi) - std::log10(xr.lo)) * (right - left); };
  auto Y = [&](double v) {
    const double f = p.log_y ? (std::log10(v) - std::log10(yr.lo)) / (std::log10(yr.hi) - std::log10(yr.lo)) : (v - yr.lo) / (yr.hi - yr.lo);
    return bottom - f * (bottom - top);
  };

  // Grid, ticks, labels.
  cairo_set_font_size(cr, 12);
  cairo_set_line_width(cr, 1);
  for (double v : xt) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, X(v), top);
    cairo_line_to(cr, X(v), bottom);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    const std::string s = tick_text(v, true);
    cairo_move_to(cr, X(v) - 12, bottom + 16);
    cairo_show_text(cr, s.c_str());
  }
  for (double v : yt) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, left, Y(v));
    cairo_line_to(cr, right, Y(v));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    const std::string s = tick_text(v, p.log_y);
    cairo_move_to(cr, left - 44, Y(v) + 4);
    cairo_show_text(cr, s.c_str());
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 14);
  cairo_move_to(cr, left, 24);
  cairo_show_text(cr, p.title.c_str());
  cairo_set_font_size(cr, 12);
  cairo_move_to(cr, (left + right) / 2 - 60, p.height - 20);
  cairo_show_text(cr, p.x_label.c_str());
  {
    // Centred on the axis, whatever its length (a fixed offset cut long labels off at the top).
    cairo_text_extents_t e;
    cairo_text_extents(cr, p.y_label.c_str(), &e);
    cairo_save(cr);
    cairo_move_to(cr, 20, (top + bottom) / 2 + e.x_advance / 2);
    cairo_rotate(cr, -M_PI / 2);
    cairo_show_text(cr, p.y_label.c_str());
    cairo_restore(cr);
  }

  cairo_save(cr);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_clip(cr);
  // The reference's own error: dotted.
  for (std::size_t k = 0; k < p.floor_y.size(); ++k) {
    const double f = p.floor_y[k];
    if (!usable(f, p.log_y)) continue;
    const report::Colour c = k < p.floor_colours.size() ? p.floor_colours[k] : report::Colour{0.4, 0.4, 0.4};
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    const double dots[] = {2, 4};
    cairo_set_dash(cr, dots, 2, 0);
    cairo_move_to(cr, left, Y(f));
    cairo_line_to(cr, right, Y(f));
    cairo_stroke(cr);
  }
  // The Pareto front: steps, dashed.
  if (p.front_x.size() > 1) {
    cairo_set_source_rgba(cr, 0, 0, 0, 0.6);
    cairo_set_line_width(cr, 2);
    const double dash[] = {7, 5};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, X(p.front_x[0]), Y(p.front_y[0]));
    for (std::size_t i = 1; i < p.front_x.size(); ++i) {
      cairo_line_to(cr, X(p.front_x[i]), Y(p.front_y[i - 1]));
      cairo_line_to(cr, X(p.front_x[i]), Y(p.front_y[i]));
    }
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
  for (const auto& s : p.series) {
    cairo_set_source_rgb(cr, s.colour.r, s.colour.g, s.colour.b);
    cairo_set_line_width(cr, 1.2);
    bool first = true;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!usable(s.x[i], true) || !usable(s.y[i], p.log_y)) continue;
      if (first) cairo_move_to(cr, X(s.x[i]), Y(s.y[i]));
      else cairo_line_to(cr, X(s.x[i]), Y(s.y[i]));
      first = false;
    }
    cairo_stroke(cr);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!usable(s.x[i], true) || !usable(s.y[i], p.log_y)) continue;
      cairo_arc(cr, X(s.x[i]), Y(s.y[i]), 4.5, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
  // Point labels after every marker, so no marker covers one; each to the
  // upper right of its point, in its series' colour darkened.
  cairo_set_font_size(cr, 11);
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.labels.size(); ++i) {
      if (!usable(s.x[i], true) || !usable(s.y[i], p.log_y) || s.labels[i].empty()) continue;
      cairo_set_source_rgb(cr, 0.6 * s.colour.r, 0.6 * s.colour.g, 0.6 * s.colour.b);
      cairo_move_to(cr, X(s.x[i]) + 6, Y(s.y[i]) - 5);
      cairo_show_text(cr, s.labels[i].c_str());
    }
  cairo_set_font_size(cr, 12);
  cairo_restore(cr);

  // Legend.
  double ly = top + 8;
  for (const auto& s : p.series) {
    cairo_set_source_rgb(cr, s.colour.r, s.colour.g, s.colour.b);
    cairo_arc(cr, right + 28, ly, 4.5, 0, 2 * M_PI);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, right + 40, ly + 4);
    cairo_show_text(cr, s.label.c_str());
    ly += 20;
  }
  if (p.front_x.size() > 1) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    const double dash[] = {7, 5};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, right + 18, ly);
    cairo_line_to(cr, right + 38, ly);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_move_to(cr, right + 40, ly + 4);
    cairo_show_text(cr, "Pareto front");
    ly += 20;
  }
  if (!p.floor_label.empty()) {
    cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
    const double dots[] = {2, 4};
    cairo_set_dash(cr, dots, 2, 0);
    cairo_move_to(cr, right + 18, ly);
    cairo_line_to(cr, right + 38, ly);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, right + 40, ly + 4);
    cairo_show_text(cr, p.floor_label.c_str());
  }

  std::string out;
  auto write = [](void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  };
  const cairo_status_t st = cairo_surface_write_to_png_stream(surface, write, &out);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cairo could not write the PNG");
  return out;
}

}  // namespace maniac::accuracy
