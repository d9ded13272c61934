#include "sim/programs/jacobian40.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "emulator/files/input_error.hpp"
#include "sim/geometry.hpp"
#include "sim/jacobian.hpp"
#include "sim/scene_word.hpp"

namespace maniac::sim {

using namespace jac40;

JacobianStop::JacobianStop(int c, int cl, char k, const std::string& what)
    : std::runtime_error(fmt::format("the Jacobian program stops at cycle {}, cell {} ({}): {}", c, cl, k, what)),
      cycle(c),
      cell(cl),
      code(k) {}

namespace {

Word integer(std::int64_t n) { return n; }

}  // namespace

JacobianLayout jacobian_layout(const Scene& scene, int cycles) {
  const Location where{scene.file, 0, 0};
  for (WallModel w : {scene.walls.left, scene.walls.right, scene.walls.bottom, scene.walls.top})
    if (w == WallModel::Periodic)
      throw InputError(where, "the Jacobian program has no periodic walls", "mirror, reflect or open walls");
  if (scene.gamma != 1.0)
    throw InputError(where, fmt::format("the Jacobian program computes P = P0 J0 / J only (gamma = {})", scene.gamma),
                     "jacobian.gamma = 1");
  if (cycles < 1) throw InputError(where, "the Jacobian program needs at least one cycle", "cycles >= 1");
  const JacobianRun run(scene);
  const Geometry g = make_geometry(scene);
  const State s0 = run.state();
  const int n = static_cast<int>(s0.size());
  if (n > kMaxPoints) throw InputError(where, fmt::format("{} points: the program holds {}", n, kMaxPoints), "at most 256 points");
  if (g.image_count > kMaxImages) throw InputError(where, "too many wall images", "at most 9");

  JacobianLayout L;
  L.points = n;
  L.cycles = cycles;
  L.header.assign(kHeaderWords, 0);
  auto& H = L.header;
  H[kMinusN] = integer(-n);
  H[kMinusCycles] = integer(-cycles);
  const double h = scene.integrator == Integrator::Leapfrog ? 0.5 * scene.dt : scene.dt;
  if (scene.integrator != Integrator::Leapfrog)
    throw InputError(where, "the Jacobian program integrates by leapfrog only", "time.integrator = \"leapfrog\"");
  H[kDtWord] = scene_word(scene, scene.dt, kDt, "time.dt", "the Jacobian program");
  H[kGx] = scene_word(scene, h * scene.gravity_x, kVelocity, "h gx", "the Jacobian program");
  H[kGy] = scene_word(scene, h * scene.gravity_y, kVelocity, "h gy", "the Jacobian program");
  const double walls[4] = {scene.left, scene.right, scene.bottom, scene.top};
  const WallModel models[4] = {scene.walls.left, scene.walls.right, scene.walls.bottom, scene.walls.top};
  for (int w = 0; w < 4; ++w) {
    H[kWl + w] = scene_word(scene, walls[w], kPosition, "a wall", "the Jacobian program");
    H[kWl2 + w] = scene_word(scene, 2 * walls[w], kPosition, "twice a wall", "the Jacobian program");
    H[kBl + w] = (models[w] == WallModel::Mirror || models[w] == WallModel::Reflect) ? integer(-1) : 0;
  }
  for (int m = 0; m < g.image_count; ++m) {
    const Image& im = g.images[static_cast<std::size_t>(m)];
    H[kXm + m] = im.mirror_x ? integer(-1) : 0;
    H[kXo + m] = im.mirror_x ? scene_word(scene, im.offset_x, kPosition, "a wall image offset", "the Jacobian program") : 0;
    H[kYm + m] = im.mirror_y ? integer(-1) : 0;
    H[kYo + m] = im.mirror_y ? scene_word(scene, im.offset_y, kPosition, "a wall image offset", "the Jacobian program") : 0;
  }

  // Point records.
  const auto& mass = run.point_mass();
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    L.drum.push_back(scene_word(scene, s0.vx[u], kVelocity, "a velocity", "the Jacobian program"));
    L.drum.push_back(scene_word(scene, s0.vy[u], kVelocity, "a velocity", "the Jacobian program"));
    L.drum.push_back(scene_word(scene, h / mass[u], kKick, "h / m", "the Jacobian program"));
    L.drum.push_back(scene_word(scene, 0.5 * mass[u], kHalfMass, "m / 2", "the Jacobian program"));
    L.x.push_back(scene_word(scene, s0.x[u], kPosition, "a position", "the Jacobian program"));
    L.y.push_back(scene_word(scene, s0.y[u], kPosition, "a position", "the Jacobian program"));
  }
  L.cell0 = static_cast<int>(L.drum.size());

  // Groups: cells in the sim's order, 8 a group, or fewer when the next cell
  // would reach past the force rings' window; after a group's cells, every
  // point that no later cell uses is finished (8 at most a group; more go in
  // groups of no cells).
  const auto& cells = run.cells();
  L.cells = static_cast<int>(cells.size());
  std::vector<int> last_ref(static_cast<std::size_t>(n), -1);
  for (int ci = 0; ci < L.cells; ++ci)
    for (std::int32_t site : cells[static_cast<std::size_t>(ci)].corner)
      last_ref[static_cast<std::size_t>(g.point_of(site))] = ci;
  struct Group {
    std::vector<int> cells;
    int np = 0;
    int first = 0;
  };
  std::vector<Group> groups;
  Group cur;
  int f = 0;
  auto close = [&](int done) {
    int f2 = f;
    while (f2 < n && last_ref[static_cast<std::size_t>(f2)] < done) ++f2;
    int np = f2 - f;
    do {
      cur.np = std::min(np, kGroupPoints);
      cur.first = f;
      groups.push_back(cur);
      cur = {};
      f += groups.back().np;
      np -= groups.back().np;
    } while (np > 0);
  };
  auto fits = [&](int ci) {
    for (std::int32_t site : cells[static_cast<std::size_t>(ci)].corner)
      if (g.image_of(site) == 0 && g.point_of(site) >= f + kRing) return false;
    return true;
  };
  for (int ci = 0; ci < L.cells; ++ci) {
    if (!cur.cells.empty() && !fits(ci)) close(ci);
    cur.cells.push_back(ci);
    if (static_cast<int>(cur.cells.size()) == kGroupCells || ci + 1 == L.cells) close(ci + 1);
  }
  if (L.cells == 0 || f < n) close(L.cells);
  // The window: every corner's point unfinished, every real corner within the ring.
  for (const Group& gr : groups)
    for (int ci : gr.cells)
      for (std::int32_t site : cells[static_cast<std::size_t>(ci)].corner) {
        const int p = g.point_of(site);
        if (p < gr.first || (g.image_of(site) == 0 && p >= gr.first + kRing))
          throw InputError(where, fmt::format("cell {} reaches point {} outside the program's window [{}, {})", ci, p, gr.first,
                                              gr.first + kRing),
                           "a mesh whose cells join points less than 32 apart in the point order");
      }
  L.groups = static_cast<int>(groups.size());
  auto group_word = [](const Group& gr) {
    return (static_cast<Word>(gr.np) << 32) + (static_cast<Word>(3 * gr.cells.size() + 1) << 20);
  };
  H[kGw0] = groups.empty() ? 0 : group_word(groups.front());
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    for (int ci : groups[gi].cells) {
      const Cell& c = cells[static_cast<std::size_t>(ci)];
      Word q[4];
      for (int k = 0; k < 4; ++k) q[k] = g.point_of(c.corner[k]) + 256 * g.image_of(c.corner[k]);
      L.drum.push_back(scene_word(scene, scene.pressure * c.initial_area, kC, "P0 J0", "the Jacobian program"));
      L.drum.push_back((q[0] << 20) + q[1]);
      L.drum.push_back((q[2] << 20) + q[3]);
    }
    L.drum.push_back(gi + 1 < groups.size() ? group_word(groups[gi + 1]) : 0);
  }
  L.stream_words = static_cast<int>(L.drum.size()) - L.cell0;
  while (L.drum.size() % kBlock != 0) L.drum.push_back(0);
  H[kMinusBlocks] = integer(-static_cast<std::int64_t>(L.drum.size() / kBlock));
  H[kCell0] = integer(L.cell0);
  return L;
}

// ---- the model --------------------------------------------------------------

Jacobian40::Jacobian40(const Scene& scene, int cycles) : Jacobian40(jacobian_layout(scene, cycles)) {}

Jacobian40::Jacobian40(JacobianLayout layout) : Checked40(sweeps_, point_), layout_(std::move(layout)) {
  x_.assign(kMaxPoints, 0);
  y_.assign(kMaxPoints, 0);
  std::copy(layout_.x.begin(), layout_.x.end(), x_.begin());
  std::copy(layout_.y.begin(), layout_.y.end(), y_.begin());
  drum_ = layout_.drum;
  fxr_.assign(kRing, 0);
  fyr_.assign(kRing, 0);
}


// The site with code q = p + 256 m: its coordinates and its ring slot (-1 for an image).
void Jacobian40::corner(Word q, Word& x, Word& y, Word& slot) const {
  const auto& H = layout_.header;
  if (sub(q, 256, "q - 256") >= 0) {
    const Word m = arith::shift_right(q, 8);
    const Word p = sub(q, shl(m, 8, "m << 8"), "p = q - 256 m");
    point_ = static_cast<int>(p);
    const auto mi = static_cast<std::size_t>(m);
    const auto pi = static_cast<std::size_t>(p);
    x = H[kXm + mi] < 0 ? sub(H[kXo + mi], x_[pi], "image x = 2W - x") : x_[pi];
    y = H[kYm + mi] < 0 ? sub(H[kYo + mi], y_[pi], "image y = 2W - y") : y_[pi];
    slot = -1;
  } else {
    point_ = static_cast<int>(q);
    x = x_[static_cast<std::size_t>(q)];
    y = y_[static_cast<std::size_t>(q)];
    slot = sub(q, shl(arith::shift_right(q, 5), 5, "slot"), "slot");
  }
}

void Jacobian40::cell(Word c, Word w1, Word w2, int index) {
  const Word q0 = arith::shift_right(w1, 20);
  const Word q1 = sub(w1, shl(q0, 20, "q0 << 20"), "q1");
  const Word q2 = arith::shift_right(w2, 20);
  const Word q3 = sub(w2, shl(q2, 20, "q2 << 20"), "q3");
  Word xe[6], ye[6], sl[4];
  corner(q0, xe[1], ye[1], sl[0]);
  corner(q1, xe[2], ye[2], sl[1]);
  corner(q2, xe[3], ye[3], sl[2]);
  corner(q3, xe[4], ye[4], sl[3]);
  xe[0] = xe[4], ye[0] = ye[4], xe[5] = xe[1], ye[5] = ye[1];
  point_ = -1;
  const Word d1 = sub(xe[3], xe[1], "x2 - x0");
  const Word d2 = sub(ye[4], ye[2], "y3 - y1");
  const Word d3 = sub(xe[4], xe[2], "x3 - x1");
  const Word d4 = sub(ye[3], ye[1], "y2 - y0");
  const Word j2 = sub(mul_high(d1, d2, "(x2-x0)(y3-y1)"), mul_high(d3, d4, "(x3-x1)(y2-y0)"), "2J");
  if (sub(j2, 1, "2J - 1") < 0) throw JacobianStop(sweeps_, index, 'T', "the mesh has tangled (2J <= 0)");
  if (sub(sub(j2, c, "2J - P0 J0"), 1, "- 1") < 0)
    throw JacobianStop(sweeps_, index, 'P', "P/2 beyond its scale (compression J0/J >= 16)");
  const auto q = arith::div(c, j2);
  if (q.check) throw Overflow40(sweeps_, -1, "P/2 = P0 J0 / 2J");
  const Word hp = q.quotient;
  for (int k = 0; k < 4; ++k) {
    if (sl[k] < 0) continue;
    const auto s = static_cast<std::size_t>(sl[k]);
    point_ = -1;
    fxr_[s] = add(mul_high(hp, sub(ye[k + 2], ye[k], "y_next - y_prev"), "P/2 dy"), fxr_[s], "sum of x forces");
    fyr_[s] = add(mul_high(hp, sub(xe[k], xe[k + 2], "x_prev - x_next"), "P/2 dx"), fyr_[s], "sum of y forces");
  }
}

void Jacobian40::finish_point(int p, std::size_t rec) {
  const auto& H = layout_.header;
  point_ = p;
  const auto pi = static_cast<std::size_t>(p);
  const auto slot = static_cast<std::size_t>(p % kRing);
  Word vx = drum_[rec], vy = drum_[rec + 1];
  const Word kk = drum_[rec + 2], hm = drum_[rec + 3];
  Word xx = x_[pi], yy = y_[pi];
  const Word dvx = add(shl(mul_high(kk, fxr_[slot], "h/m F"), 3, "h F/m to the velocity scale"), H[kGx], "+ h g");
  const Word dvy = add(shl(mul_high(kk, fyr_[slot], "h/m F"), 3, "h F/m to the velocity scale"), H[kGy], "+ h g");
  fxr_[slot] = fyr_[slot] = 0;
  if (!first_) {
    vx = add(vx, dvx, "v += h F/m");
    vy = add(vy, dvy, "v += h F/m");
    e1_ = add(shl(mul_high(mul_high(vx, vx, "vx^2"), hm, "m/2 vx^2"), 2, "m/2 vx^2 to the E scale"), e1_, "E1");
    e2_ = add(shl(mul_high(mul_high(vy, vy, "vy^2"), hm, "m/2 vy^2"), 2, "m/2 vy^2 to the E scale"), e2_, "E2");
  }
  if (!last_) {
    vx = add(vx, dvx, "v += h F/m");
    vy = add(vy, dvy, "v += h F/m");
    xx = add(mul_high(vx, H[kDtWord], "dt vx"), xx, "x += dt v");
    yy = add(mul_high(vy, H[kDtWord], "dt vy"), yy, "y += dt v");
    if (H[kBl] < 0 && sub(xx, H[kWl], "x - WL") < 0) xx = sub(H[kWl2], xx, "2WL - x"), vx = neg(vx, "-vx");
    if (H[kBr] < 0 && sub(H[kWr], xx, "WR - x") < 0) xx = sub(H[kWr2], xx, "2WR - x"), vx = neg(vx, "-vx");
    if (H[kBb] < 0 && sub(yy, H[kWb], "y - WB") < 0) yy = sub(H[kWb2], yy, "2WB - y"), vy = neg(vy, "-vy");
    if (H[kBt] < 0 && sub(H[kWt], yy, "WT - y") < 0) yy = sub(H[kWt2], yy, "2WT - y"), vy = neg(vy, "-vy");
    x_[pi] = xx;
    y_[pi] = yy;
  }
  drum_[rec] = vx;
  drum_[rec + 1] = vy;
}

void Jacobian40::sweep() {
  if (finished()) return;
  last_ = sweeps_ == layout_.cycles;
  e1_ = e2_ = 0;
  int f = 0;
  std::size_t pdr = 0, cdr = static_cast<std::size_t>(layout_.cell0);
  Word gw = layout_.header[kGw0];
  int cell_index = 0;
  while (gw != 0) {
    const Word np = arith::shift_right(gw, 32);
    const Word cw = sub(gw, shl(np, 32, "np << 32"), "count");
    const auto count = static_cast<std::size_t>(arith::shift_right(cw, 20));
    const std::size_t end = cdr + count - 1;
    for (std::size_t cp = cdr; cp < end; cp += 3) cell(drum_[cp], drum_[cp + 1], drum_[cp + 2], cell_index++);
    const Word next = drum_[end];
    cdr += count;
    for (Word j = 0; j < np; ++j) {
      finish_point(f, pdr + static_cast<std::size_t>(kRecord * j));
      ++f;
    }
    pdr += static_cast<std::size_t>(kRecord * np);
    gw = next;
  }
  point_ = -1;
  first_ = false;
  ++sweeps_;
}

std::vector<Word> Jacobian40::state_words() const {
  const auto n = static_cast<std::size_t>(layout_.points);
  std::vector<Word> out(x_.begin(), x_.begin() + static_cast<std::ptrdiff_t>(n));
  out.insert(out.end(), y_.begin(), y_.begin() + static_cast<std::ptrdiff_t>(n));
  out.insert(out.end(), drum_.begin(), drum_.begin() + static_cast<std::ptrdiff_t>(kRecord * n));
  return out;
}

}  // namespace maniac::sim
