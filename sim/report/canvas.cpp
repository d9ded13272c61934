#include "sim/report/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace maniac::report {

Colour palette(std::size_t i) {
  static const Colour colours[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                                   {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50},
                                   {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}, {0.20, 0.20, 0.20}, {0.65, 0.81, 0.89}};
  return colours[i % (sizeof colours / sizeof colours[0])];
}

Colour ramp(double t) {
  // Five stops of the viridis map, interpolated linearly.
  static const Colour stops[] = {{0.267, 0.005, 0.329}, {0.231, 0.322, 0.545}, {0.128, 0.567, 0.551}, {0.369, 0.789, 0.383},
                                 {0.993, 0.906, 0.144}};
  if (!std::isfinite(t)) t = 0;
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int k = std::min(3, static_cast<int>(t));
  const double f = t - k;
  const Colour& a = stops[k];
  const Colour& b = stops[k + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

Canvas::Canvas(int width, int height)
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height)), cr_(cairo_create(surface_)) {
  if (cairo_status(cr_) != CAIRO_STATUS_SUCCESS) {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
    throw std::runtime_error("cairo: cannot create a drawing surface");
  }
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

Canvas::~Canvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

std::string Canvas::png() {
  cairo_surface_flush(surface_);
  std::string out;
  const auto write = [](void* closure, const unsigned char* data, unsigned int length) -> cairo_status_t {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  };
  if (cairo_surface_write_to_png_stream(surface_, write, &out) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo: cannot encode the PNG");
  return out;
}

void set(cairo_t* cr, Colour c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

void text(cairo_t* cr, const std::string& s, double x, double y, double ax, double ay, double size, double angle) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  cairo_move_to(cr, -e.x_bearing - ax * e.width, -e.y_bearing - ay * e.height);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

}  // namespace maniac::report
