// A cairo drawing surface for the report's pictures, and the two drawing
// helpers every picture uses (colours, anchored text). The PNG is made in
// memory, so that the caller writes it atomically with the rest of the report.
#pragma once

#include <cairo.h>

#include <string>

namespace maniac::report {

struct Colour {
  double r = 0, g = 0, b = 0;
};
// A fixed palette of distinguishable colours; index wraps.
Colour palette(std::size_t i);
// A perceptually even blue-green-yellow ramp (viridis-like), t in [0, 1].
Colour ramp(double t);

class Canvas {
 public:
  Canvas(int width, int height);  // white; throws std::runtime_error if cairo fails
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  cairo_t* cr() const { return cr_; }
  std::string png();  // throws std::runtime_error if the encoding fails

 private:
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

void set(cairo_t* cr, Colour c);
// Text anchored at (x, y): ax, ay in [0, 1] pick the anchor within its box.
void text(cairo_t* cr, const std::string& s, double x, double y, double ax, double ay, double size, double angle = 0);

}  // namespace maniac::report
