#include "sim/scene_word.hpp"

#include <fmt/format.h>

#include <cmath>

#include "emulator/files/input_error.hpp"

namespace maniac::sim {

Word scene_word(const Scene& scene, double value, int scale, const std::string& what, const std::string& whose) {
  Word w = 0;
  if (!from_scaled(value, scale, w))
    throw InputError({scene.file, 0, 0}, fmt::format("{} = {} does not fit {}'s scale 2^{}", what, value, whose, scale),
                     fmt::format("|{}| < 2^{}", what, scale));
  return w;
}

State state_of_words(const std::vector<Word>& x, const std::vector<Word>& y, const std::vector<Word>& vx, const std::vector<Word>& vy,
                     const std::vector<Word>& fx, const std::vector<Word>& fy, double mass, WordScales k) {
  State s;
  s.resize(x.size());
  s.mass = mass;
  const auto value = [](Word w, int scale) { return std::ldexp(to_fraction(w), scale); };
  for (std::size_t i = 0; i < x.size(); ++i) {
    s.x[i] = value(x[i], k.position);
    s.y[i] = value(y[i], k.position);
    s.vx[i] = value(vx[i], k.velocity);
    s.vy[i] = value(vy[i], k.velocity);
    s.fx[i] = value(fx[i], k.force);
    s.fy[i] = value(fy[i], k.force);
  }
  return s;
}

}  // namespace maniac::sim
