// `show raster ... png FILE`: the tube's face as a picture, the spots as
// phosphor dots (dark: nothing; bright green: a 1, or a disturbance at the
// read-around limit; red: a failed spot), rows labelled by their first word
// in octal as the terminal drawing has them, and a legend underneath.
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "emulator/console/raster.hpp"

namespace maniac::monitor {

namespace {

constexpr int kSide = static_cast<int>(ReadAround::kSide);
constexpr int kPitch = 16;      // pixels from one spot to the next
constexpr int kLeft = 52;       // room for the rows' labels
constexpr int kTop = 40;        // the title and the columns' labels
constexpr int kLegend = 64;     // below the face
constexpr int kWidth = kLeft + kSide * kPitch + 16;
constexpr int kHeight = kTop + kSide * kPitch + kLegend;

struct Rgb {
  double r, g, b;
};

Rgb shade(double level) {
  if (level == kFailedSpot) return {0.95, 0.15, 0.10};
  const double t = std::clamp(level, 0.0, 1.0);
  // From a dark spot to the bright green of a P1 phosphor.
  return {0.10 + 0.45 * t, 0.16 + 0.84 * t, 0.10 + 0.45 * t};
}

void dot(cairo_t* cr, double x, double y, Rgb c) {
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  cairo_arc(cr, x, y, kPitch * 0.38, 0, 6.283185307179586);
  cairo_fill(cr);
}

void label(cairo_t* cr, const std::string& s, double x, double y, double size) {
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

}  // namespace

PixelSize raster_png_size() { return {kWidth, kHeight}; }

PixelPoint raster_png_spot(unsigned address) {
  const int row = static_cast<int>(address) / kSide, column = static_cast<int>(address) % kSide;
  return {kLeft + column * kPitch + kPitch / 2, kTop + row * kPitch + kPitch / 2};
}

std::string raster_png(const RasterFace& face) {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, kWidth, kHeight), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()), cairo_destroy);
  cairo_t* cr = context.get();
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cairo: cannot create a drawing surface");
  cairo_set_source_rgb(cr, 0.03, 0.05, 0.03);
  cairo_paint(cr);
  cairo_select_font_face(cr, "monospace", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0.85, 0.9, 0.85);
  label(cr,
        face.bit ? fmt::format("Williams tube {}: machine bit {} of every word{}", *face.bit, *face.bit, *face.bit == 0 ? " (the sign)" : "")
                 : fmt::format("read-around: worst disturbance between regenerations, {} accesses", face.accesses),
        8, 16, 13);
  for (int c = 0; c < kSide; c += 8) label(cr, fmt::format("{:o}", c), kLeft + c * kPitch + 4, kTop - 6, 10);
  for (int r = 0; r < kSide; ++r) label(cr, fmt::format("{:04o}", r * kSide), 8, kTop + r * kPitch + 12, 10);
  for (unsigned a = 0; a < kMemoryWords; ++a) {
    const PixelPoint p = raster_png_spot(a);
    dot(cr, p.x, p.y, shade(face.spot[a]));
  }
  // The legend: the shades from none to the limit (or 0 and 1), and a failed spot.
  const double y = kTop + kSide * kPitch + 22;
  if (face.bit) {
    dot(cr, kLeft, y, shade(0));
    cairo_set_source_rgb(cr, 0.85, 0.9, 0.85);
    label(cr, "0", kLeft + 12, y + 4, 11);
    dot(cr, kLeft + 48, y, shade(1));
    cairo_set_source_rgb(cr, 0.85, 0.9, 0.85);
    label(cr, fmt::format("1   ({} of {} spots lit)", face.lit, kMemoryWords), kLeft + 60, y + 4, 11);
  } else {
    for (int k = 0; k <= 10; ++k) dot(cr, kLeft + k * kPitch, y, shade(k / 10.0));
    cairo_set_source_rgb(cr, 0.85, 0.9, 0.85);
    label(cr, "none", kLeft - 8, y + 20, 10);
    label(cr, "at the limit", kLeft + 9 * kPitch, y + 20, 10);
    dot(cr, kLeft + 16 * kPitch, y, shade(kFailedSpot));
    cairo_set_source_rgb(cr, 0.85, 0.9, 0.85);
    label(cr, fmt::format("failed ({} spots)", face.failed), kLeft + 17 * kPitch, y + 4, 11);
  }
  cairo_surface_flush(surface.get());
  std::string out;
  const auto write = [](void* closure, const unsigned char* data, unsigned int length) -> cairo_status_t {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  };
  if (cairo_surface_write_to_png_stream(surface.get(), write, &out) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo: cannot encode the PNG");
  return out;
}

}  // namespace maniac::monitor
