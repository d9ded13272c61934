// A PNG (as the report writes it) decoded by cairo, read pixel by pixel, 0-1 a channel.
#pragma once

#include <cairo.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>

#include "sim/report/canvas.hpp"

namespace maniac::report {

class Pixels {
 public:
  explicit Pixels(const std::string& png) {
    struct Reader {
      const std::string* s;
      std::size_t at = 0;
    } reader{&png};
    const auto read = [](void* closure, unsigned char* data, unsigned int length) -> cairo_status_t {
      auto* r = static_cast<Reader*>(closure);
      if (r->at + length > r->s->size()) return CAIRO_STATUS_READ_ERROR;
      std::copy_n(r->s->data() + r->at, length, data);
      r->at += length;
      return CAIRO_STATUS_SUCCESS;
    };
    surface_ = cairo_image_surface_create_from_png_stream(read, &reader);
  }
  ~Pixels() { cairo_surface_destroy(surface_); }
  Pixels(const Pixels&) = delete;
  Pixels& operator=(const Pixels&) = delete;
  bool decoded() const { return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return decoded() ? cairo_image_surface_get_width(surface_) : -1; }
  int height() const { return decoded() ? cairo_image_surface_get_height(surface_) : -1; }
  Colour at(int x, int y) const {
    const unsigned char* row = cairo_image_surface_get_data(surface_) + static_cast<std::ptrdiff_t>(y) * cairo_image_surface_get_stride(surface_);
    const std::uint32_t p = reinterpret_cast<const std::uint32_t*>(row)[x];
    return {((p >> 16) & 255) / 255.0, ((p >> 8) & 255) / 255.0, (p & 255) / 255.0};
  }
  // How many pixels `is` takes; -1 when the PNG does not decode.
  int count(const std::function<bool(Colour)>& is) const {
    if (!decoded()) return -1;
    int n = 0;
    for (int y = 0; y < height(); ++y)
      for (int x = 0; x < width(); ++x) n += is(at(x, y));
    return n;
  }

 private:
  cairo_surface_t* surface_;
};

}  // namespace maniac::report
