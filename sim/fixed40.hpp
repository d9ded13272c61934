// The neighbour method as the 40-bit machine computes it: every quantity a
// fixed-point fraction at a fixed binary scale, every operation one of the
// machine's orders (maniac::arith: add, subtract, abs, multiply with the high
// part kept, divide with the quotient kept, shifts), in the order the
// historical program performs them. No double enters the stepping. The
// scaling plan (docs/method.md, "Fixed-point scaling plan"):
//
//   X, Y   positions        x / 2^6     (|x| < 64; differences of points in the vessel fit)
//   VX, VY velocities       v / 2^5
//   FX, FY forces (sums)    f / 2^7     (a point may near its own wall image)
//   S      r^2              r^2 / 2^12  (the high parts of dX*dX + dY*dY)
//   R      r                r / 2^6     (integer Newton square root of S, by divisions)
//   FR     a / r            a / (64 r)  (A12 / R, with A12 = a / 2^12: r > a/64)
//   U      dx / r           dx / (2 r)  (dX / (R + R))
//   C      a dx / r^2       high(FR * U), at the force scale 2^7
//   KICK   h / m            h = dt/2 (leapfrog) or dt (Euler), at scale 1;
//                           high(KICK * F) shifted left 2 is the velocity step
//   DRIFT  dt               dt / 2 (so DRIFT * V lands at the position scale)
//   E1, E2                  sum of high(V*V) / 2^8, times m/2: E / 2^18
//
// Any order that leaves the word (overflow, divide check) stops the run with
// an Overflow40 naming the cycle, the point and the operation.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "emulator/word.hpp"
#include "sim/checked40.hpp"
#include "sim/diagnostics.hpp"
#include "sim/geometry.hpp"
#include "sim/neighbours.hpp"
#include "sim/plan.hpp"
#include "sim/scene.hpp"
#include "sim/state.hpp"
#include "sim/state_fields.hpp"

namespace maniac::sim {


namespace scale40 {
inline constexpr int kPosition = 6, kVelocity = 5, kForce = 7, kSquare = 12, kDistance = 6;
inline constexpr int kStrength = 6;  // a / r
inline constexpr int kA = 12;
inline constexpr int kEnergy = 18;
}  // namespace scale40

// The rank key of the 40-bit search: |dX| + |dY| first, then (the tie rule)
// S, dX toward the axis, dY, site. All exact word comparisons.
struct Key40 {
  Word l1, mx, r2, toward, dy;  // mx = max(|dx|, |dy|)
  std::int32_t site;
};
bool precedes40(const Key40& a, const Key40& b, TieRule rule);

class Fixed40Model : private Checked40 {
 public:
  explicit Fixed40Model(const Scene& scene);  // throws InputError if a scene value does not fit its scale
  void step();                                // throws Overflow40
  Record record();
  State state() const;  // words converted to doubles (exact)
  void fields(StateFields& f);  // what a step carries to the next, for checkpoints

  const SiteLists& chosen() const { return chosen_; }
  const SiteLists& candidates() const { return candidates_; }
  const std::vector<Word>& x() const { return x_; }
  const std::vector<Word>& y() const { return y_; }
  const std::vector<Word>& vx() const { return vx_; }
  const std::vector<Word>& vy() const { return vy_; }
  Word e1_word() const { return e1_; }
  Word e2_word() const { return e2_; }
  int cycle() const { return cycle_; }
  // Sites looked at choosing the candidates at set-up: its count of work.
  long long search_work() const { return search_work_; }
  // The candidates by looking at every site from every point (O(N^2)): the
  // reference the set-up's grid search must equal (tests/sim, fuzz_scene).
  SiteLists candidates_by_brute_force();

 private:
  struct Wall {
    bool along_x;
    Word position, twice;  // W and 2W at the position scale
    bool below;            // the gas lies at coordinates >= W
  };
  Word site_x(std::int32_t site) const;
  Word site_y(std::int32_t site) const;
  Key40 key(int i, std::int32_t site) const;
  void choose_candidates();  // sim/fixed40_candidates.cpp
  void choose_neighbours();
  void forces();
  void kick();
  void drift_and_bounce();
  void energies();

  Word root(Word square, Word start) const;  // floor(sqrt(S * 2^39)) by Newton's iteration

  Scene scene_;
  Geometry geometry_;  // the image numbering (shared with the double model)
  std::vector<Word> image_offset_x_, image_offset_y_;
  std::vector<Wall> walls_;
  Word axis_ = 0;
  Word a_ = 0, kick_ = 0, drift_ = 0, gravity_x_ = 0, gravity_y_ = 0, half_mass_ = 0;
  bool gravity_ = false;
  unsigned length_places_ = 0, area_places_ = 0;  // key rounding, in bits
  std::vector<Word> x_, y_, vx_, vy_, fx_, fy_;
  SiteLists candidates_, chosen_, first_chosen_;
  Word e1_ = 0, e2_ = 0;
  int cycle_ = 0;
  int bounces_ = 0;
  mutable int point_ = -1;  // for overflow reports
  long long search_work_ = 0;
  NeighbourRun view_;       // a double view of the state, for the shared diagnostics
  std::vector<std::unique_ptr<Probe>> probes_;
};

}  // namespace maniac::sim
