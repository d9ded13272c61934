#include "sim/fixed40.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "emulator/files/input_error.hpp"
#include "sim/memory.hpp"
#include "sim/scene_word.hpp"

namespace maniac::sim {


bool precedes40(const Key40& a, const Key40& b, TieRule rule) {
  if (a.l1 != b.l1) return a.l1 < b.l1;
  if (rule == TieRule::Max) {
    if (a.mx != b.mx) return a.mx < b.mx;
    if (a.dy != b.dy) return a.dy < b.dy;
    if (a.toward != b.toward) return a.toward < b.toward;
  } else if (rule == TieRule::Euclidean) {
    if (a.r2 != b.r2) return a.r2 < b.r2;
    if (a.toward != b.toward) return a.toward < b.toward;
    if (a.dy != b.dy) return a.dy < b.dy;
  }
  return a.site < b.site;
}

namespace {

double to_double(Word w, int scale) { return std::ldexp(to_fraction(w), scale); }

}  // namespace


// Newton's iteration for the square root, as an integer iteration on words:
// R <- (R + S/R) / 2, from a start above the root, until R stops decreasing.
// S/R is the machine's divide (S * 2^39 / R, truncated), the halving a right
// shift, so the result is floor(sqrt(S * 2^39)): R = r / 2^6 when S = r^2 / 2^12.
Word Fixed40Model::root(Word square, Word start) const {
  Word r = start;
  for (;;) {
    const Word next = arith::shift_right(add(r, quotient(square, r, "square root: S / R (points coincide?)"), "square root: R + S/R"), 1);
    if (sub(next, r, "square root: compare") >= 0) return r;  // the order "jump if A >= 0"
    r = next;
  }
}

// ---- set-up --------------------------------------------------------------------

Fixed40Model::Fixed40Model(const Scene& scene) : Checked40(cycle_, point_), scene_(scene), geometry_(make_geometry(scene)) {
  using namespace scale40;
  const Lattice lat = make_lattice(scene);
  check_fits(scene, lat.state.size());  // before any list is made
  const std::size_t n = lat.state.size();
  for (double v : {scene.left, scene.right, scene.bottom, scene.top})
    if (!(std::fabs(2 * v) < 64.0))
      throw InputError({scene.file, 0, 0}, fmt::format("a wall at {} is beyond the 40-bit position scale", v),
                       "walls within 32 spacings of the origin (images at 2W must fit 2^6)");
  x_.resize(n);
  y_.resize(n);
  vx_.resize(n);
  vy_.resize(n);
  fx_.assign(n, 0);
  fy_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    x_[i] = scene_word(scene, lat.state.x[i], kPosition, "a position", "the 40-bit model");
    y_[i] = scene_word(scene, lat.state.y[i], kPosition, "a position", "the 40-bit model");
    vx_[i] = scene_word(scene, lat.state.vx[i], kVelocity, "gas.velocity", "the 40-bit model");
    vy_[i] = scene_word(scene, lat.state.vy[i], kVelocity, "gas.velocity", "the 40-bit model");
  }
  for (const Image& im : geometry_.images) {
    image_offset_x_.push_back(im.mirror_x ? scene_word(scene, im.offset_x, kPosition, "a wall image offset", "the 40-bit model") : 0);
    image_offset_y_.push_back(im.mirror_y ? scene_word(scene, im.offset_y, kPosition, "a wall image offset", "the 40-bit model") : 0);
  }
  auto backstop = [](WallModel m) { return m == WallModel::Mirror || m == WallModel::Reflect; };
  auto wall = [&](bool along_x, double at, bool below) {
    walls_.push_back({along_x, scene_word(scene, at, kPosition, "a wall", "the 40-bit model"), scene_word(scene, 2 * at, kPosition, "a wall", "the 40-bit model"), below});
  };
  if (backstop(scene.walls.left)) wall(true, scene.left, true);
  if (backstop(scene.walls.right)) wall(true, scene.right, false);
  if (backstop(scene.walls.bottom)) wall(false, scene.bottom, true);
  if (backstop(scene.walls.top)) wall(false, scene.top, false);
  axis_ = scene_word(scene, scene.axis(), kPosition, "the axis", "the 40-bit model");
  a_ = scene_word(scene, scene.a, kA, "force.a", "the 40-bit model");
  const double h = scene.integrator == Integrator::Leapfrog ? 0.5 * scene.dt : scene.dt;
  kick_ = scene_word(scene, h / scene.mass, 0, "the kick dt/(2m)", "the 40-bit model");
  drift_ = scene_word(scene, scene.dt, 1, "time.dt", "the 40-bit model");
  gravity_ = scene.gravity_x != 0.0 || scene.gravity_y != 0.0;
  gravity_x_ = scene_word(scene, h * scene.gravity_x, kVelocity, "the gravity kick g dt/2", "the 40-bit model");
  gravity_y_ = scene_word(scene, h * scene.gravity_y, kVelocity, "the gravity kick g dt/2", "the 40-bit model");
  half_mass_ = scene_word(scene, 0.5 * scene.mass, 0, "gas.mass / 2", "the 40-bit model");
  // The ranking quanta in bits of the word: spacing * 2^-24 against the last
  // bit of a position (2^-33) and of S (2^-27).
  const auto places = [&](double quantum, int scale) {
    const int p = static_cast<int>(std::lround(std::log2(quantum) + kFractionBits - scale));
    return static_cast<unsigned>(std::clamp(p, 0, 30));
  };
  length_places_ = places(geometry_.length_quantum, kPosition);
  area_places_ = places(geometry_.area_quantum, kSquare);

  view_.scene = scene;
  view_.geometry = geometry_;
  view_.law = {scene.a, scene.alpha};
  probes_ = make_probes(scene);

  choose_candidates();
  choose_neighbours();
  first_chosen_ = chosen_;
  forces();
  energies();
}

// ---- the search ------------------------------------------------------------------

Word Fixed40Model::site_x(std::int32_t site) const {
  const int m = geometry_.image_of(site);
  const Word x = x_[static_cast<std::size_t>(geometry_.point_of(site))];
  return geometry_.images[static_cast<std::size_t>(m)].mirror_x ? sub(image_offset_x_[static_cast<std::size_t>(m)], x, "image x = 2W - x")
                                                                 : x;
}
Word Fixed40Model::site_y(std::int32_t site) const {
  const int m = geometry_.image_of(site);
  const Word y = y_[static_cast<std::size_t>(geometry_.point_of(site))];
  return geometry_.images[static_cast<std::size_t>(m)].mirror_y ? sub(image_offset_y_[static_cast<std::size_t>(m)], y, "image y = 2W - y")
                                                                 : y;
}

Key40 Fixed40Model::key(int i, std::int32_t site) const {
  const Word dx = sub(site_x(site), x_[static_cast<std::size_t>(i)], "dx of a candidate");
  const Word dy = sub(site_y(site), y_[static_cast<std::size_t>(i)], "dy of a candidate");
  // Two non-negative fractions: their sum leaves the word exactly when it
  // comes out negative, which the program sees with "jump if A >= 0". Such a
  // site is 64 or more away: farther than any candidate, so it ranks last.
  const Word l1 = arith::add(abs(dx, "|dx|"), abs(dy, "|dy|")).value;
  // So is a sum within half a ranking quantum of the word's end, whose
  // rounding below would leave the word (found by a last-bit perturbation:
  // a lattice site at exactly 64 wraps, one bit nearer does not).
  const Word half = length_places_ > 0 ? Word{1} << (length_places_ - 1) : 0;
  if (l1 < 0 || l1 > kWordMax - half) return {kWordMax, kWordMax, kWordMax, 0, 0, site};
  // The tie rule's keys; the program needs them only on an equal |dx| + |dy|.
  // max: a subtraction and a jump. r^2 <= (|dx| + |dy|)^2 < 2^12: it fits
  // (only the Euclidean tie rule uses it; the program does not compute it).
  const Word ax = abs(dx, "|dx|"), ay = abs(dy, "|dy|");
  const Word mx = sub(ax, ay, "|dx| - |dy|") >= 0 ? ax : ay;
  const Word r2 = scene_.ties == TieRule::Euclidean ? add(mul_high(dx, dx, "dx^2"), mul_high(dy, dy, "dy^2"), "r^2 of a candidate") : 0;
  const Word side = sub(x_[static_cast<std::size_t>(i)], axis_, "side of the axis");
  const Word toward = side > 0 ? dx : (side < 0 ? neg(dx, "-dx") : 0);
  // Compared to the same quanta as the double model (spacing * 2^-24): add
  // half a quantum, shift the rest away. Rounding noise of the last bits (the
  // floor of every product) then cannot split a tie of the lattice.
  auto quantise = [this](Word w, unsigned places) {
    if (places == 0) return w;
    return arith::shift_right(add(w, Word{1} << (places - 1), "rounding a key"), places);
  };
  return {quantise(l1, length_places_), quantise(mx, length_places_), quantise(r2, area_places_), quantise(toward, length_places_),
          quantise(dy, length_places_), site};
}

// The program's way is eight passes over the 50 candidates, each taking the
// best one not yet taken, so the eight come out in rank order; the rank is a
// strict order (the site breaks the last tie), so a partial sort gives the
// same eight in the same order with a sixth of the comparisons. Every key is
// made first, in the candidates' order, so an overflow is met where it was.
void Fixed40Model::choose_neighbours() {
  const int n = static_cast<int>(x_.size());
  const int count = scene_.neighbours;
  chosen_.width = count;
  chosen_.sites.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(count), -1);
  std::vector<Key40> keys(static_cast<std::size_t>(candidates_.width));
  const TieRule rule = scene_.ties;
  const auto by_rank = [rule](const Key40& a, const Key40& b) { return precedes40(a, b, rule); };
  for (int i = 0; i < n; ++i) {
    point_ = i;
    int offered = 0;
    for (int c = 0; c < candidates_.width; ++c)
      if (candidates_.of(i)[c] >= 0) keys[static_cast<std::size_t>(offered++)] = key(i, candidates_.of(i)[c]);
    const int take = std::min(count, offered);
    std::partial_sort(keys.begin(), keys.begin() + take, keys.begin() + offered, by_rank);
    for (int pass = 0; pass < take; ++pass) chosen_.of(i)[pass] = keys[static_cast<std::size_t>(pass)].site;
  }
  point_ = -1;
}

// ---- the force, the kick, the drift ---------------------------------------------

void Fixed40Model::forces() {
  const int n = static_cast<int>(x_.size());
  for (int i = 0; i < n; ++i) {
    point_ = i;
    Word fx = 0, fy = 0;
    for (int k = 0; k < chosen_.width; ++k) {
      const std::int32_t site = chosen_.of(i)[k];
      if (site < 0) break;
      const Word dx = sub(x_[static_cast<std::size_t>(i)], site_x(site), "dx = x_i - x_j");
      const Word dy = sub(y_[static_cast<std::size_t>(i)], site_y(site), "dy = y_i - y_j");
      const Word s = add(mul_high(dx, dx, "dx^2"), mul_high(dy, dy, "dy^2"), "r^2 = dx^2 + dy^2");
      const Word start = add(abs(dx, "|dx|"), abs(dy, "|dy|"), "|dx| + |dy|");  // >= r: Newton from above
      const Word r = root(s, start);
      const Word strength = quotient(a_, r, "a / r (points closer than a/64?)");
      const Word twice_r = add(r, r, "2r");
      const Word ux = quotient(dx, twice_r, "dx / 2r");
      const Word uy = quotient(dy, twice_r, "dy / 2r");
      fx = add(fx, mul_high(strength, ux, "a/r * dx/r"), "sum of x forces");
      fy = add(fy, mul_high(strength, uy, "a/r * dy/r"), "sum of y forces");
    }
    fx_[static_cast<std::size_t>(i)] = fx;
    fy_[static_cast<std::size_t>(i)] = fy;
  }
  point_ = -1;
}

void Fixed40Model::kick() {
  for (std::size_t i = 0; i < x_.size(); ++i) {
    point_ = static_cast<int>(i);
    vx_[i] = add(vx_[i], shl(mul_high(kick_, fx_[i], "h/m * F"), 2, "h F / m to the velocity scale"), "v += h F / m");
    vy_[i] = add(vy_[i], shl(mul_high(kick_, fy_[i], "h/m * F"), 2, "h F / m to the velocity scale"), "v += h F / m");
    if (gravity_) {
      vx_[i] = add(vx_[i], gravity_x_, "v += h g");
      vy_[i] = add(vy_[i], gravity_y_, "v += h g");
    }
  }
  point_ = -1;
}

void Fixed40Model::drift_and_bounce() {
  bounces_ = 0;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    point_ = static_cast<int>(i);
    x_[i] = add(x_[i], mul_high(drift_, vx_[i], "dt * v"), "x += dt v");
    y_[i] = add(y_[i], mul_high(drift_, vy_[i], "dt * v"), "y += dt v");
  }
  for (const Wall& w : walls_)
    for (std::size_t i = 0; i < x_.size(); ++i) {
      point_ = static_cast<int>(i);
      Word& pos = w.along_x ? x_[i] : y_[i];
      Word& vel = w.along_x ? vx_[i] : vy_[i];
      const Word beyond = w.below ? sub(pos, w.position, "x - W") : sub(w.position, pos, "W - x");
      if (beyond < 0) {
        pos = sub(w.twice, pos, "2W - x");
        vel = neg(vel, "-v");
        ++bounces_;
      }
    }
  point_ = -1;
}

void Fixed40Model::energies() {
  Word sx = 0, sy = 0;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    point_ = static_cast<int>(i);
    sx = add(sx, arith::shift_right(mul_high(vx_[i], vx_[i], "vx^2"), 8), "sum of vx^2");
    sy = add(sy, arith::shift_right(mul_high(vy_[i], vy_[i], "vy^2"), 8), "sum of vy^2");
  }
  point_ = -1;
  e1_ = mul_high(half_mass_, sx, "E1 = m/2 sum");
  e2_ = mul_high(half_mass_, sy, "E2 = m/2 sum");
}

void Fixed40Model::step() {
  const bool leapfrog = scene_.integrator == Integrator::Leapfrog;
  // The cycle counts from its first kick, as the program's does (it counts
  // up before its integration phase), so an overflow in the kick or the drift
  // names the same cycle as the machine's stop.
  ++cycle_;
  kick();
  drift_and_bounce();
  choose_neighbours();
  forces();
  if (leapfrog) kick();
  energies();
}

// ---- output --------------------------------------------------------------------------

State Fixed40Model::state() const {
  using namespace scale40;
  return state_of_words(x_, y_, vx_, vy_, fx_, fy_, scene_.mass, {kPosition, kVelocity, kForce});
}

Record Fixed40Model::record() {
  Record out;
  out.cycle = cycle_;
  out.time = cycle_ * scene_.dt;
  // E1 and E2 as the machine computes and prints them.
  out.e1 = to_double(e1_, scale40::kEnergy);
  out.e2 = to_double(e2_, scale40::kEnergy);
  // The rest measured on a double view of the words (exact conversions).
  view_.state = state();
  view_.candidates = candidates_;
  view_.chosen = chosen_;
  view_.first_chosen = first_chosen_;
  view_.cycle = cycle_;
  view_.time = out.time;
  view_.bounces = bounces_;
  const double e1 = out.e1, e2 = out.e2;
  for (auto& p : probes_) p->measure(view_, out);
  out.e1 = e1;
  out.e2 = e2;
  return out;
}

}  // namespace maniac::sim
