#include "sim/report/plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace maniac::report {

namespace {

constexpr double kShadeAlpha = 0.22;  // a band's fill: the lines over it stay readable
constexpr double kDot = 3.0;          // a marker's radius

}  // namespace

std::string tick_label(double v, double step) {
  if (std::fabs(v) < step * 1e-6) return "0";
  // Very small or very large ticks in powers of ten: fixed notation would
  // give "0.000000002" or "300000000", wider than the margin.
  if (step < 1e-3 || std::fabs(v) >= 1e6) {
    const int digits = std::max(1, static_cast<int>(std::floor(std::log10(std::fabs(v)) + 1e-9) - std::floor(std::log10(step) + 1e-9)) + 1);
    return fmt::format("{:.{}g}", v, std::min(digits, 6));
  }
  // As many decimals as the step needs to be exact (a step of 0.25 has two:
  // with one, the ticks 0.25 and 0.75 were labelled "0.2" and "0.8").
  int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  while (decimals < 6 && std::fabs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) > 1e-6) ++decimals;
  return fmt::format("{:.{}f}", v, decimals);
}

namespace {

struct Frame {
  double left, top, right, bottom;  // the plot area in pixels
  double x0, x1, y0, y1;            // the data range
  double px(double x) const { return left + (x - x0) / (x1 - x0) * (right - left); }
  double py(double y) const { return bottom - (y - y0) / (y1 - y0) * (bottom - top); }
};

using Ticks = std::vector<std::pair<double, std::string>>;  // position (data units), label

Ticks labelled(const std::vector<double>& t) {
  Ticks out;
  const double step = t.size() > 1 ? t[1] - t[0] : 1;
  for (double v : t) out.emplace_back(v, tick_label(v, step));
  return out;
}

// Axes, grid, ticks and labels.
void draw_axes(cairo_t* cr, const Frame& f, const Ticks& xt, const Ticks& yt, const std::string& title, const std::string& x_label,
               const std::string& y_label) {
  cairo_set_line_width(cr, 1);
  for (const auto& [y, label] : yt) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, f.left, std::round(f.py(y)) + 0.5);
    cairo_line_to(cr, f.right, std::round(f.py(y)) + 0.5);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, label, f.left - 6, f.py(y), 1, 0.5, 12);
  }
  for (const auto& [x, label] : xt) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, std::round(f.px(x)) + 0.5, f.top);
    cairo_line_to(cr, std::round(f.px(x)) + 0.5, f.bottom);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, label, f.px(x), f.bottom + 6, 0.5, 0, 12);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, f.left + 0.5, f.top + 0.5, f.right - f.left, f.bottom - f.top);
  cairo_stroke(cr);
  text(cr, title, (f.left + f.right) / 2, 12, 0.5, 0, 16);
  if (!x_label.empty()) text(cr, x_label, (f.left + f.right) / 2, f.bottom + 28, 0.5, 0, 13);
  if (!y_label.empty()) text(cr, y_label, 16, (f.top + f.bottom) / 2, 0.5, 0, 13, -M_PI / 2);
}

// How a legend entry shows its series.
enum class Key { Line, Dashed, Dots, Box, Shade };

// The legend's box ends at x (its right edge), or starts at `left` when x < 0.
void legend(cairo_t* cr, double x, double y, const std::vector<std::pair<std::string, Colour>>& entries, const std::vector<Key>& keys,
            double left = 0) {
  cairo_set_font_size(cr, 12);
  double width = 0;
  for (const auto& [label, c] : entries) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, label.c_str(), &e);
    width = std::max(width, e.x_advance);
  }
  const double row = 18, w = width + 46, h = row * static_cast<double>(entries.size()) + 8;
  if (x < 0) x = left + w;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_rectangle(cr, x - w, y, w, h);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double cy = y + 4 + row * (static_cast<double>(i) + 0.5);
    set(cr, entries[i].second);
    const Key key = keys[i];
    if (key == Key::Box) {
      cairo_rectangle(cr, x - w + 8, cy - 6, 22, 12);
      cairo_fill(cr);
    } else if (key == Key::Shade) {
      const Colour c = entries[i].second;
      cairo_set_source_rgba(cr, c.r, c.g, c.b, kShadeAlpha);
      cairo_rectangle(cr, x - w + 8, cy - 6, 22, 12);
      cairo_fill(cr);
    } else if (key == Key::Dots) {
      for (double dx : {11.0, 19.0, 27.0}) {
        cairo_arc(cr, x - w + dx, cy, kDot, 0, 2 * M_PI);
        cairo_fill(cr);
      }
    } else {
      const double dash[] = {6, 4};
      cairo_set_dash(cr, dash, key == Key::Dashed ? 2 : 0, 0);
      cairo_set_line_width(cr, 2);
      cairo_move_to(cr, x - w + 8, cy);
      cairo_line_to(cr, x - w + 30, cy);
      cairo_stroke(cr);
      cairo_set_dash(cr, dash, 0, 0);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, entries[i].first, x - w + 38, cy, 0, 0.5, 12);
  }
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) hi = lo + 1;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step) ticks.push_back(std::fabs(t) < step * 1e-9 ? 0 : t);
  return ticks;
}

std::string render_png(const LinePlot& plot_in) {
  LinePlot plot = plot_in;
  if (plot.log_y)
    for (Series& se : plot.series)
      for (double& y : se.y) y = y > 0 ? std::log10(y) : std::numeric_limits<double>::quiet_NaN();
  if (plot.log_y) plot.shades.clear();  // bands are drawn on linear axes only
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Series& s : plot.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    }
  for (const Shade& sh : plot.shades)
    for (std::size_t i = 0; i < sh.x.size() && i < sh.low.size() && i < sh.high.size(); ++i) {
      if (!std::isfinite(sh.low[i]) || !std::isfinite(sh.high[i])) continue;
      x0 = std::min(x0, sh.x[i]), x1 = std::max(x1, sh.x[i]);
      y0 = std::min(y0, sh.low[i]), y1 = std::max(y1, sh.high[i]);
    }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (plot.y_max > 0 && !plot.log_y) y1 = std::min(y1, plot.y_max), y0 = std::min(y0, plot.y_max);
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  const Ticks xt = labelled(nice_ticks(x0, x1));
  double ylo = 0, yhi = 0;
  Ticks yt;
  if (plot.log_y) {
    // Whole decades, labelled as powers of ten.
    ylo = std::floor(y0), yhi = std::max(ylo + 1, std::ceil(y1));
    const int every = std::max(1, static_cast<int>(std::ceil((yhi - ylo) / 8)));
    for (int e = static_cast<int>(ylo); e <= static_cast<int>(yhi); e += every) yt.emplace_back(e, e == 0 ? "1" : fmt::format("1e{}", e));
  } else {
    const std::vector<double> yt0 = nice_ticks(y0, y1);
    const double ystep = yt0.size() > 1 ? yt0[1] - yt0[0] : 1;
    // The y range widened to whole ticks so that the lines do not touch the frame.
    ylo = std::floor(y0 / ystep - 1e-9) * ystep, yhi = std::ceil(y1 / ystep + 1e-9) * ystep;
    yt = labelled(nice_ticks(ylo, yhi));
  }
  Canvas s(plot.width, plot.height);
  cairo_t* cr = s.cr();
  const bool x2 = plot.x2_per_x > 0;
  const Frame f{70, x2 ? 76.0 : 40.0, plot.width - 20.0, plot.height - 50.0, x0, x1, ylo, yhi};
  draw_axes(cr, f, xt, yt, plot.title, plot.x_label, plot.y_label);
  if (x2) {
    // The second axis: its own nice ticks, placed where x = x2 / x2_per_x.
    const Ticks t2 = labelled(nice_ticks(x0 * plot.x2_per_x, x1 * plot.x2_per_x));
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    for (const auto& [v, label] : t2) {
      const double px = std::round(f.px(v / plot.x2_per_x)) + 0.5;
      if (px < f.left - 1 || px > f.right + 1) continue;
      cairo_move_to(cr, px, f.top);
      cairo_line_to(cr, px, f.top - 5);
      cairo_stroke(cr);
      text(cr, label, px, f.top - 7, 0.5, 1, 12);
    }
    text(cr, plot.x2_label, (f.left + f.right) / 2, f.top - 24, 0.5, 1, 13);
  }
  cairo_save(cr);
  cairo_rectangle(cr, f.left, f.top, f.right - f.left, f.bottom - f.top);
  cairo_clip(cr);
  std::vector<std::pair<std::string, Colour>> entries;
  std::vector<Key> keys;
  for (const Shade& sh : plot.shades) {
    cairo_set_source_rgba(cr, sh.colour.r, sh.colour.g, sh.colour.b, kShadeAlpha);
    // Each stretch of finite bounds is one polygon: along the top, back along the bottom.
    std::size_t i = 0;
    const std::size_t n = std::min({sh.x.size(), sh.low.size(), sh.high.size()});
    while (i < n) {
      while (i < n && !(std::isfinite(sh.low[i]) && std::isfinite(sh.high[i]))) ++i;
      std::size_t j = i;
      while (j < n && std::isfinite(sh.low[j]) && std::isfinite(sh.high[j])) ++j;
      if (j > i) {
        cairo_move_to(cr, f.px(sh.x[i]), f.py(sh.high[i]));
        for (std::size_t k = i + 1; k < j; ++k) cairo_line_to(cr, f.px(sh.x[k]), f.py(sh.high[k]));
        for (std::size_t k = j; k-- > i;) cairo_line_to(cr, f.px(sh.x[k]), f.py(sh.low[k]));
        cairo_close_path(cr);
        cairo_fill(cr);
      }
      i = j;
    }
    entries.emplace_back(sh.label, sh.colour);
    keys.push_back(Key::Shade);
  }
  for (const Series& se : plot.series) {
    set(cr, se.colour);
    if (se.markers) {
      for (std::size_t i = 0; i < se.x.size() && i < se.y.size(); ++i) {
        if (!std::isfinite(se.y[i])) continue;
        cairo_arc(cr, f.px(se.x[i]), f.py(se.y[i]), kDot, 0, 2 * M_PI);
        cairo_fill(cr);
      }
      entries.emplace_back(se.label, se.colour);
      keys.push_back(Key::Dots);
      continue;
    }
    cairo_set_line_width(cr, 2);
    const double dash[] = {6, 4};
    cairo_set_dash(cr, dash, se.dashed ? 2 : 0, 0);
    bool pen = false;
    for (std::size_t i = 0; i < se.x.size() && i < se.y.size(); ++i) {
      if (!std::isfinite(se.y[i])) {
        pen = false;
        continue;
      }
      if (pen) {
        cairo_line_to(cr, f.px(se.x[i]), f.py(se.y[i]));
      } else {
        cairo_move_to(cr, f.px(se.x[i]), f.py(se.y[i]));
        pen = true;
      }
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
    entries.emplace_back(se.label, se.colour);
    keys.push_back(se.dashed ? Key::Dashed : Key::Line);
  }
  cairo_restore(cr);
  if (!entries.empty()) legend(cr, plot.legend_left ? -1 : f.right - 8, f.top + 8, entries, keys, f.left + 8);
  return s.png();
}

std::string render_png(const StackedBars& chart) {
  double top = 0;
  for (const Bar& b : chart.bars) {
    double sum = 0;
    top = std::max(top, b.reference);
    for (double v : b.values) sum += std::max(0.0, v);
    top = std::max(top, sum);
  }
  if (top <= 0) top = 1;
  std::vector<double> yt = nice_ticks(0, top);
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
  const double yhi = std::ceil(top / ystep - 1e-9) * ystep;
  yt = nice_ticks(0, yhi);
  Canvas s(chart.width, chart.height);
  cairo_t* cr = s.cr();
  const double legend_width = 150;
  // Bar labels wider than their slot are drawn at 45 degrees, the plot raised to make room.
  double widest = 0;
  cairo_set_font_size(cr, 12);
  for (const Bar& b : chart.bars) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, b.label.c_str(), &e);
    widest = std::max(widest, e.width);
  }
  const double plot_width = chart.width - 90.0 - legend_width;
  const bool slanted = widest > 0.95 * plot_width / static_cast<double>(std::max<std::size_t>(1, chart.bars.size()));
  const double bottom = slanted ? std::min(chart.height * 0.4, 24 + widest * 0.71) : 60.0;
  const double slot_guess = plot_width / static_cast<double>(std::max<std::size_t>(1, chart.bars.size()));
  const double left = slanted ? std::max(70.0, 0.71 * widest - 0.5 * slot_guess + 6) : 70.0;
  const Frame f{left, 40, chart.width - 20.0 - legend_width, chart.height - bottom, 0, static_cast<double>(chart.bars.size()), 0, yhi};
  draw_axes(cr, f, {}, labelled(yt), chart.title, "", chart.y_label);
  const double slot = (f.right - f.left) / std::max<std::size_t>(1, chart.bars.size());
  for (std::size_t i = 0; i < chart.bars.size(); ++i) {
    const Bar& b = chart.bars[i];
    const double x = f.left + slot * (static_cast<double>(i) + 0.2), w = slot * 0.6;
    double base = 0;
    for (std::size_t k = 0; k < b.values.size(); ++k) {
      const double v = std::max(0.0, b.values[k]);
      if (v <= 0) continue;
      set(cr, palette(k));
      cairo_rectangle(cr, x, f.py(base + v), w, f.py(base) - f.py(base + v));
      cairo_fill(cr);
      base += v;
    }
    if (b.reference >= 0) {
      const double dash[] = {5, 3};
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 2);
      cairo_set_dash(cr, dash, 2, 0);
      cairo_move_to(cr, x - slot * 0.1, f.py(b.reference));
      cairo_line_to(cr, x + w + slot * 0.1, f.py(b.reference));
      cairo_stroke(cr);
      cairo_set_dash(cr, dash, 0, 0);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (slanted) {
      text(cr, b.label, x + w / 2 + 4, f.bottom + 6, 1, 0, 12, -M_PI / 4);
    } else {
      text(cr, b.label, x + w / 2, f.bottom + 8, 0.5, 0, 12);
    }
    text(cr, fmt::format("{:.1f}", base), x + w / 2, f.py(base) - 4, 0.5, 1, 11);
  }
  std::vector<std::pair<std::string, Colour>> entries;
  for (std::size_t k = 0; k < chart.segments.size(); ++k) entries.emplace_back(chart.segments[k], palette(k));
  if (!entries.empty()) legend(cr, chart.width - 10.0, f.top, entries, std::vector<Key>(entries.size(), Key::Box));
  if (!chart.reference_label.empty()) {
    const double dash[] = {5, 3};
    const double y = f.top + 18.0 * static_cast<double>(entries.size()) + 30;
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 2);
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, chart.width - legend_width, y);
    cairo_line_to(cr, chart.width - legend_width + 22, y);
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
    text(cr, chart.reference_label, chart.width - legend_width + 30, y, 0, 0.5, 12);
  }
  return s.png();
}

}  // namespace maniac::report
