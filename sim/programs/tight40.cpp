#include "sim/programs/tight40.hpp"

#include <fmt/format.h>

#include <cmath>

#include "emulator/files/input_error.hpp"
#include "sim/fixed40.hpp"
#include "sim/plan.hpp"
#include "sim/scene_word.hpp"

namespace maniac::sim {

namespace {

Word to_word(const Scene& s, double value, int scale, const char* what) {
  Word w = 0;
  if (!from_scaled(value, scale, w))
    throw InputError({s.file, 0, 0}, fmt::format("{} = {} does not fit the tight program's scale 2^{}", what, value, scale),
                     fmt::format("|{}| < 2^{}", what, scale));
  return w;
}

// n for v = 2^n, or a located complaint: the program's kicks and drift are shifts.
int power_of_two(const Scene& s, double v, const char* what) {
  int e = 0;
  if (!(v > 0) || std::frexp(v, &e) != 0.5)
    throw InputError({s.file, 0, 0}, fmt::format("{} = {} is not a power of two", what, v),
                     "dt and gas.mass powers of two (the tight program kicks and drifts by shifts)");
  return e - 1;
}

}  // namespace

Tight40Model::Tight40Model(const Scene& scene) : Checked40(cycle_, point_), scene_(scene), geometry_(make_geometry(scene)) {
  using namespace tight40;
  if (scene.integrator != Integrator::Leapfrog)
    throw InputError({scene.file, 0, 0}, "the tight program does not do integrator = \"euler\"", "integrator = \"leapfrog\"");
  // The initial words and the candidates are the straightforward model's:
  // the same scales for x, y, v, and its ranking at cycle 0.
  const Fixed40Model start(scene);
  x_ = start.x();
  y_ = start.y();
  vx_ = start.vx();
  vy_ = start.vy();
  vx0_ = vx_;
  vy0_ = vy_;
  candidates_ = start.candidates();
  const std::size_t n = x_.size();
  fx_.assign(n, 0);
  fy_.assign(n, 0);

  for (auto [at, what] : {std::pair{scene.left, "vessel.left"}, {scene.right, "vessel.right"}, {scene.bottom, "vessel.bottom"},
                          {scene.top, "vessel.top"}}) {
    walls_.push_back(to_word(scene, at, kPosition, what));
    walls_.push_back(to_word(scene, 2 * at, kPosition, what));
  }
  a_ = to_word(scene, scene.a, kA, "force.a");
  const double h = 0.5 * scene.dt;
  gx_ = to_word(scene, h * scene.gravity_x, kVelocity, "the gravity kick g dt/2");
  gy_ = to_word(scene, h * scene.gravity_y, kVelocity, "the gravity kick g dt/2");
  half_mass_ = to_word(scene, 0.5 * scene.mass, 0, "gas.mass / 2");
  // x += dt v: dt V 2^5 / 2^6 = V dt / 2; v += h F / m: (h/m) F 2^18 / 2^5.
  const int drift = 1 - power_of_two(scene, scene.dt, "time.dt");
  const int kick = 13 + power_of_two(scene, h / scene.mass, "the kick dt/(2m)");
  if (drift < 0 || drift > 39 || kick < 0 || kick > 39)
    throw InputError({scene.file, 0, 0}, fmt::format("dt = {}, mass = {} give a shift of {} places", scene.dt, scene.mass, drift < 0 || drift > 39 ? drift : kick),
                     "dt <= 2 and dt / (2 m) >= 2^-13");
  // The ranking quantum (spacing * 2^-24, the double model's) in the last
  // bits of |dx| + |dy|: keys are rounded to it, so the rounding noise of
  // the last bits cannot break a tie of the lattice.
  const int places = static_cast<int>(std::lround(std::log2(geometry_.length_quantum) + kFractionBits - kPosition));
  if (places < 7 || places > 30)
    throw InputError({scene.file, 0, 0}, fmt::format("gas.spacing = {} is beyond the program's key rounding", scene.spacing), "a spacing near 1");
  places_ = static_cast<unsigned>(places);
  tie_ = Word{1} << (places - 1);
  drift_shift_ = static_cast<unsigned>(drift);
  kick_shift_ = static_cast<unsigned>(kick);

  // Each point's list: its own candidates, an image given an entry of the
  // point's image table in the order the list first names it.
  lists_.resize(n);
  images_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < candidates_.width; ++c) {
      const std::int32_t site = candidates_.of(static_cast<int>(i))[c];
      if (site < 0) continue;
      TightSite ts{site, geometry_.point_of(site), -1};
      const Image& im = geometry_.images[static_cast<std::size_t>(geometry_.image_of(site))];
      if (geometry_.image_of(site) != 0) {
        TightImage e{ts.point, im.mirror_x, im.mirror_y, 0, 0, false, false};
        if (im.mirror_x) {
          e.right = im.offset_x != 2 * scene.left;
          e.twice_x = walls_[e.right ? 3 : 1];
        }
        if (im.mirror_y) {
          e.top = im.offset_y != 2 * scene.bottom;
          e.twice_y = walls_[e.top ? 7 : 5];
        }
        ts.image_entry = static_cast<int>(images_[i].size());
        images_[i].push_back(e);
      }
      lists_[i].push_back(ts);
    }
  }
  chosen_.width = kFirst;
  chosen_.sites.assign(n * kFirst, -1);
  search_and_forces(false);
}

// ---- a cycle ---------------------------------------------------------------------

// Per point, in order: x += V >> d (the shift's floor), y likewise, then the
// backstops left, right, bottom, top: past W, x = 2W - x and v = -v.
void Tight40Model::drift_and_walls() {
  for (std::size_t i = 0; i < x_.size(); ++i) {
    point_ = static_cast<int>(i);
    Word x = add(arith::shift_right(vx_[i], drift_shift_), x_[i], "x += dt v");
    Word y = add(arith::shift_right(vy_[i], drift_shift_), y_[i], "y += dt v");
    if (sub(x, walls_[0], "x - WL") < 0) x = sub(walls_[1], x, "2WL - x"), vx_[i] = neg(vx_[i], "-vx");
    if (sub(walls_[2], x, "WR - x") < 0) x = sub(walls_[3], x, "2WR - x"), vx_[i] = neg(vx_[i], "-vx");
    if (sub(y, walls_[4], "y - WB") < 0) y = sub(walls_[5], y, "2WB - y"), vy_[i] = neg(vy_[i], "-vy");
    if (sub(walls_[6], y, "WT - y") < 0) y = sub(walls_[7], y, "2WT - y"), vy_[i] = neg(vy_[i], "-vy");
    x_[i] = x;
    y_[i] = y;
  }
  point_ = -1;
}

void Tight40Model::search_and_forces(bool second_kick) {
  using namespace tight40;
  const std::size_t n = x_.size();
  constexpr std::size_t kChunk = 8;
  Word sx = 0, sy = 0;
  std::vector<Word> ix, iy;
  for (std::size_t c0 = 0; c0 < n; c0 += kChunk) {
    for (std::size_t i = c0; i < c0 + kChunk; ++i) {
      point_ = static_cast<int>(i);
      const Word xi = x_[i], yi = y_[i];
      // The image table: ready-made orders, LOAD 2W / SUB X+2p or LOAD X+2p.
      ix.clear();
      iy.clear();
      for (const TightImage& e : images_[i]) {
        const auto p = static_cast<std::size_t>(e.point);
        ix.push_back(e.mirror_x ? sub(e.twice_x, x_[p], "image x = 2W - x") : x_[p]);
        iy.push_back(e.mirror_y ? sub(e.twice_y, y_[p], "image y = 2W - y") : y_[p]);
      }
      Word l1[kFirst], dx[kFirst], dy[kFirst];
      std::int32_t site[kFirst];
      Word thr = 0;
      std::size_t largest = 0;
      // A slot's key: |dx| + |dy| rounded to the ranking quantum, with the
      // candidate's place in the list in the bits below (the program adds
      // the address sl to the place; a constant, it changes no comparison).
      const auto key = [&](Word d, std::size_t place) {
        const Word q = shl(arith::shift_right(add(d, tie_, "rounding |dx| + |dy|"), places_), places_, "the rounded key");
        return add(q, static_cast<Word>(place), "the key's place");
      };
      // The largest key of the eight (keys differ), then the threshold: the
      // next lower quantum's top, so an equal rounded |dx| + |dy| does not
      // displace an earlier candidate.
      const auto scan = [&] {
        thr = l1[0], largest = 0;
        for (std::size_t k = 1; k < kFirst; ++k)
          if (sub(thr, l1[k], "threshold - key") < 0) thr = l1[k], largest = k;
        thr = sub(shl(arith::shift_right(thr, places_), places_, "the threshold"), tie_, "the threshold");
      };
      const std::vector<TightSite>& list = lists_[i];
      for (std::size_t c = 0; c < list.size(); ++c) {
        const TightSite& t = list[c];
        const auto p = static_cast<std::size_t>(t.point);
        const auto j = static_cast<std::size_t>(t.image_entry);
        const Word ddx = sub(xi, t.image_entry < 0 ? x_[p] : ix[j], "dx = xi - x");
        const Word ddy = sub(yi, t.image_entry < 0 ? y_[p] : iy[j], "dy = yi - y");
        const Word d = add(abs(ddx, "|dx|"), abs(ddy, "|dy|"), "|dx| + |dy|");
        if (c < kFirst) {
          l1[c] = key(d, c), dx[c] = ddx, dy[c] = ddy, site[c] = t.site;
          if (c + 1 == kFirst) scan();
        } else if (sub(d, thr, "|d| - threshold") < 0) {
          l1[largest] = key(d, c), dx[largest] = ddx, dy[largest] = ddy, site[largest] = t.site;
          scan();
        }
      }
      Word fx = 0, fy = 0;
      for (std::size_t k = 0; k < kFirst; ++k) {
        chosen_.of(static_cast<int>(i))[static_cast<int>(k)] = site[k];
        const Word sq = add(mul_high(dy[k], dy[k], "dy^2"), mul_high(dx[k], dx[k], "dx^2"), "S = dx^2 + dy^2");
        // Closer than a / 64 (S < a/2^24 + 2^-39 would not divide): the
        // largest q, the force of a / 64.
        const Word q = sub(sq, a_ + 1, "S - a/2^24") < 0 ? kWordMax : quotient(a_, sq, "q = a / S");
        const Word cx = mul_high(dx[k], q, "q dx"), cy = mul_high(dy[k], q, "q dy");
        fx = k == 0 ? cx : add(cx, fx, "sum of x forces");
        fy = k == 0 ? cy : add(cy, fy, "sum of y forces");
      }
      fx_[i] = fx;
      fy_[i] = fy;
    }
    // The chunk's kicks: v += (F << k) + h g, before and after E.
    for (std::size_t i = c0; i < c0 + kChunk; ++i) {
      point_ = static_cast<int>(i);
      const auto kick = [&](Word f, Word v, Word g) {
        return add(add(shl(f, kick_shift_, "F << k"), v, "v += h F / m"), g, "v += h g");
      };
      if (second_kick) {
        vx_[i] = kick(fx_[i], vx_[i], gx_);
        vy_[i] = kick(fy_[i], vy_[i], gy_);
      }
      sx = add(arith::shift_right(mul_high(vx_[i], vx_[i], "vx^2"), 8), sx, "sum of vx^2");
      sy = add(arith::shift_right(mul_high(vy_[i], vy_[i], "vy^2"), 8), sy, "sum of vy^2");
      vx_[i] = kick(fx_[i], vx_[i], gx_);
      vy_[i] = kick(fy_[i], vy_[i], gy_);
    }
  }
  point_ = -1;
  e1_ = mul_high(half_mass_, sx, "E1 = m/2 sum");
  e2_ = mul_high(half_mass_, sy, "E2 = m/2 sum");
}

void Tight40Model::step() {
  ++cycle_;
  drift_and_walls();
  search_and_forces(true);
}

State Tight40Model::state() const {
  using namespace tight40;
  return state_of_words(x_, y_, vx_, vy_, fx_, fy_, scene_.mass, {kPosition, kVelocity, kForce});
}

}  // namespace maniac::sim
