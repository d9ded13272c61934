#include "sim/programs/metropolis40.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "emulator/files/input_error.hpp"

namespace maniac::sim::met40 {

namespace {

constexpr double kTwo39 = 549755813888.0;
constexpr double kTwo40 = 2.0 * kTwo39;
constexpr Word kHalf = Word{1} << 38;  // .frac 0.5
constexpr Word kOne = 1;

Word hi(Word a, Word b) { return arith::mul(a, b).high; }
Word add(Word a, Word b) { return arith::add(a, b).value; }  // wrap-around meant: no overflow stop
Word sub(Word a, Word b) { return arith::sub(a, b).value; }

Word position(double box_coordinate) {
  const double f = box_coordinate - std::floor(box_coordinate);
  return wrap(static_cast<std::int64_t>(std::llround(f * kTwo40)));
}

// The displacement of one coordinate, and the step of the random number.
Word draw(Word& xi, Word a2) {
  xi = middle_square(xi);
  return hi(a2, sub(xi, kHalf));  // LOADR t (xi - 1/2); MUL a2
}

}  // namespace

double pressure(const std::array<Word, kZones>& sums, int cycles, int disks, double zone_limit, int fit) {
  double sm = 0, sn = 0, smm = 0, smn = 0;
  for (int k = 1; k <= fit; ++k) {
    const double n = static_cast<double>(sums[static_cast<std::size_t>(k - 1)]) / cycles;
    sm += k, sn += n, smm += k * k, smn += k * n;
  }
  const double slope = (fit * smn - sm * sn) / (fit * smm - sm * sm), at0 = (sn - slope * sm) / fit;
  const double contact = at0 + 0.5 * slope;
  return kZones * contact / (static_cast<double>(disks) * disks * (zone_limit * zone_limit - 1));
}

double box(Word w) { return static_cast<double>(bits(w)) / kTwo40; }

Word middle_square(Word xi) {
  const arith::Product p = arith::mul(xi, xi);
  const Word t = arith::shift_left(p.high, 19).value;  // LSH 19 (the digits shifted out are lost)
  Word a = add(arith::shift_right(p.low, 20), t);       // RTOA; RSH 20; ADD t
  if (a < 0) a = add(a, kWordMin);                      // ADD m1
  return arith::shift_left(arith::shift_right(a, 1), 1).value;  // RSH 1; LSH 1: 38 digits
}

// Brent's cycle finding: the index of the first number equal to an earlier
// one is mu + lambda (the tail and the cycle's length).
long first_repeat(Word seed, long limit) {
  long power = 1, lambda = 1;
  Word tortoise = seed, hare = middle_square(seed);
  while (tortoise != hare) {
    if (power == lambda) tortoise = hare, power *= 2, lambda = 0;
    if (power > limit) return limit;
    hare = middle_square(hare);
    ++lambda;
  }
  long mu = 0;
  tortoise = hare = seed;
  for (long k = 0; k < lambda; ++k) hare = middle_square(hare);
  while (tortoise != hare && mu + lambda < limit) tortoise = middle_square(tortoise), hare = middle_square(hare), ++mu;
  return std::min(limit, mu + lambda);
}

std::vector<Word> Layout::header() const {
  return {-Word{cycles}, -Word{print_every}, -Word{print_every}, seed, a2, wp, kk, kw, d0sq, dd, Word{disks}};
}

Layout layout(const Scene& scene, int cycles) {
  const MetropolisScene& m = scene.metropolis;
  const Location at{scene.file, m.line, 1};
  if (scene.method != Method::Metropolis) throw InputError(at, "the Metropolis program runs only method = \"metropolis\"", "method = \"metropolis\"");
  if (m.disks() > kMaxDisks)
    throw InputError(at, fmt::format("{} disks do not fit the program's arrays", m.disks()), fmt::format("at most {} disks", kMaxDisks));
  if (m.zones != kZones) throw InputError(at, fmt::format("the program tallies {} zones", kZones), "zones = 64");
  const double d0 = m.d0(), alpha = m.max_move(), k = m.zone_limit;
  // No more disks can sit in a window of side 2 W' than hexagonal packing of
  // the square 2 W' + d0 allows (Thue): the list's bound.
  const double window = k * d0 + alpha;
  const double most = (2 * window + d0) * (2 * window + d0) / (d0 * d0) * 2.0 / std::sqrt(3.0);
  if (std::floor(most) + 1 > kList)
    throw InputError(at, fmt::format("up to {:.0f} disks could lie in the window of a trial position; the program's list holds {}", most, kList - 1),
                     "a smaller zone_limit or alpha, or larger disks");

  Layout l;
  l.disks = m.disks();
  l.cycles = cycles;
  l.print_every = m.print_every;
  l.seed = 2 * m.seed;  // 38 digits, in the word's first 38 fraction digits
  const long draws = 2L * l.disks * cycles;
  if (const long n = first_repeat(l.seed, draws + 1); n <= draws)
    throw InputError(at, fmt::format("the middle-square sequence from seed {} repeats itself after {} numbers; the run needs {}", m.seed, n, draws),
                     "another seed, or fewer cycles");
  l.a2 = static_cast<Word>(std::llround(alpha * 2.0 * kTwo40));
  l.dd = static_cast<Word>(std::llround((k * k - 1) * d0 * d0 * 2.0 * kTwo40));  // q words are r^2 * 2^41
  l.wp = static_cast<Word>(std::ceil((k * d0 + alpha) * kTwo40)) + 2;  // and 2 for the squares' truncation
  l.kk = (Word{1} << 39) - 2 * l.wp + 1;
  l.kw = (Word{1} << 39) - l.wp + 1;
  l.d0sq = static_cast<Word>(std::llround(d0 * d0 * 2.0 * kTwo40));
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.per_row; ++c) {
      l.x.push_back(position((c + 0.25 + 0.5 * (r % 2)) / m.per_row));
      l.y.push_back(position((r + 0.5) / m.rows));
    }
  Model check(l);  // the set-up refuses a lattice that overlaps
  return l;
}

Tape tape(const Layout& l) {
  Tape t;
  t.words = l.header();
  std::vector<Word> x(kArray, 0), y(kArray, 0);
  std::copy(l.x.begin(), l.x.end(), x.begin());
  std::copy(l.y.begin(), l.y.end(), y.begin());
  t.words.insert(t.words.end(), x.begin(), x.end());
  t.words.insert(t.words.end(), y.begin(), y.end());
  return t;
}

Model::Model(const Layout& l) : l_(l), x_(l.x), y_(l.y), xi_(l.seed) {
  for (int i = 0; i < l_.disks; ++i)
    if (!trial(i, 0, 0, true)) throw std::runtime_error(fmt::format("the starting lattice overlaps at disk {}", i));
  for (Word& h : hist_) h = arith::shift_right(h, 1);  // every pair was counted from both ends
  acc_ = 0;
  work_ = {};
}

void Model::cycle() {
  for (int i = 0; i < l_.disks; ++i) {
    const Word ax = draw(xi_, l_.a2);
    const Word ay = draw(xi_, l_.a2);
    trial(i, ax, ay, false);
    for (int z = 0; z < kZones; ++z) sums_[z] = add(sums_[z], hist_[z]);  // S += H: this configuration
  }
  ++cycles_;
}

bool Layout::prints(int cycle) const { return cycle % print_every == 0 || cycle == cycles; }

void Model::close_cycle() {
  acc_ = 0;
  if (l_.prints(cycles_)) sums_.fill(0);
}

// One trial move of disk i, as the scan and the tally do it.
bool Model::trial(int i, Word ax, Word ay, bool setup) {
  ++work_.moves;
  const Word xn = add(x_[i], ax), yn = add(y_[i], ay);
  const Word xl = sub(xn, l_.wp), yl = sub(yn, l_.wp);
  int list[kList];
  int listed = 0;
  // Disk i sits half a box away meanwhile: c = xl - (xn - 1) is never in the window.
  for (int j = 0; j < l_.disks; ++j) {
    if (j == i) continue;
    Word c = sub(xl, x_[j]);
    if (c >= 0) continue;
    c = sub(c, l_.kk);
    if (c >= 0) continue;
    Word cy = sub(yl, y_[j]);
    if (cy >= 0) continue;
    cy = sub(cy, l_.kk);
    if (cy >= 0) continue;
    ++work_.window;
    const Word mdy = add(cy, l_.kw), mdx = sub(xn, x_[j]);
    const Word r2 = add(hi(mdy, mdy), hi(mdx, mdx));
    if (sub(r2, l_.d0sq) < 0) return false;  // overlap: x_[i] was never changed
    if (listed == kList - 1) throw std::runtime_error(fmt::format("the window list of disk {} overflows", i));
    list[listed++] = j;
  }
  for (int k = 0; k < listed; ++k) {
    const int j = list[k];
    const Word mdx = sub(xn, x_[j]), mdy = sub(yn, y_[j]);
    zone(mdx, mdy, true);
    if (!setup) zone(sub(mdx, ax), sub(mdy, ay), false);
  }
  x_[i] = xn;
  y_[i] = yn;
  acc_ = add(acc_, kOne);
  ++work_.accepted;
  return true;
}

void Model::zone(Word mdx, Word mdy, bool plus) {
  ++work_.zoned;
  const Word t = hi(mdx, mdx);
  const Word q = sub(add(hi(mdy, mdy), t), l_.d0sq);
  if (q < 0) throw std::runtime_error("a pair of the tally overlaps");  // the program would index H below its start
  if (sub(q, l_.dd) >= 0) return;  // beyond K d0
  const Word z = arith::shift_right(arith::div(q, l_.dd).quotient, 33);
  Word& h = hist_[static_cast<std::size_t>(z)];
  h = plus ? add(h, kOne) : sub(h, kOne);
}

std::array<Word, kZones> Model::recount() const {
  std::array<Word, kZones> h{};
  for (int i = 0; i < l_.disks; ++i)
    for (int j = i + 1; j < l_.disks; ++j) {
      const Word mdx = sub(x_[i], x_[j]), mdy = sub(y_[i], y_[j]);
      const Word q = sub(add(hi(mdy, mdy), hi(mdx, mdx)), l_.d0sq);
      if (q < 0 || q >= l_.dd) continue;
      h[static_cast<std::size_t>(arith::shift_right(arith::div(q, l_.dd).quotient, 33))] += 1;
    }
  return h;
}

Reference::Reference(const Scene& scene, const Layout& l)
    : hist_(static_cast<std::size_t>(scene.metropolis.zones), 0),
      sums_(hist_.size(), 0),
      xi_(l.seed),
      alpha_(scene.metropolis.max_move()),
      d0sq_(scene.metropolis.d0() * scene.metropolis.d0()),
      width_((scene.metropolis.zone_limit * scene.metropolis.zone_limit - 1) * d0sq_ / scene.metropolis.zones),
      zones_(scene.metropolis.zones),
      print_every_(l.print_every),
      last_(l.cycles) {
  for (Word w : l.x) x_.push_back(box(w));
  for (Word w : l.y) y_.push_back(box(w));
  for (std::size_t i = 0; i < x_.size(); ++i)
    for (std::size_t j = i + 1; j < x_.size(); ++j)
      if (const int z = zone_of(x_[i] - x_[j], y_[i] - y_[j]); z >= 0) ++hist_[static_cast<std::size_t>(z)];
}

int Reference::zone_of(double dx, double dy) const {
  dx -= std::nearbyint(dx);
  dy -= std::nearbyint(dy);
  const double z = std::floor((dx * dx + dy * dy - d0sq_) / width_);
  return z >= 0 && z < zones_ ? static_cast<int>(z) : -1;
}

void Reference::cycle() {
  const std::size_t n = x_.size();
  for (std::size_t i = 0; i < n; ++i) {
    xi_ = middle_square(xi_);
    const double ax = alpha_ * (2.0 * to_fraction(xi_) - 1.0);
    xi_ = middle_square(xi_);
    const double ay = alpha_ * (2.0 * to_fraction(xi_) - 1.0);
    double xn = x_[i] + ax, yn = y_[i] + ay;
    xn -= std::floor(xn);
    yn -= std::floor(yn);
    bool overlap = false;
    for (std::size_t j = 0; j < n && !overlap; ++j) {
      if (j == i) continue;
      double dx = xn - x_[j], dy = yn - y_[j];
      dx -= std::nearbyint(dx);
      dy -= std::nearbyint(dy);
      overlap = dx * dx + dy * dy < d0sq_;
    }
    if (!overlap) {
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        if (const int z = zone_of(x_[i] - x_[j], y_[i] - y_[j]); z >= 0) --hist_[static_cast<std::size_t>(z)];
        if (const int z = zone_of(xn - x_[j], yn - y_[j]); z >= 0) ++hist_[static_cast<std::size_t>(z)];
      }
      x_[i] = xn;
      y_[i] = yn;
      ++acc_;
    }
    for (std::size_t z = 0; z < hist_.size(); ++z) sums_[z] += hist_[z];
  }
  ++cycles_;
}

void Reference::close_cycle() {
  acc_ = 0;
  if (cycles_ % print_every_ == 0 || cycles_ == last_) std::fill(sums_.begin(), sums_.end(), 0);
}

}  // namespace maniac::sim::met40
