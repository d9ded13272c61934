// A scene: everything one run of either 1953 method needs, read from a TOML
// file (sim/scenes/*.toml). The reader is the only code that knows the file
// format; everything downstream sees this struct, already checked.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emulator/files/input_error.hpp"

namespace maniac::sim {

enum class Method { Neighbour, Jacobian, Metropolis };
enum class Precision { Double, Fixed40, Modern };
// How the eight are ranked: |dx| + |dy| as in 1953, or true distance.
enum class Metric { Manhattan, Euclidean };
// How equal distances are ordered. Max (the default, additions and
// comparisons only): then max(|dx|, |dy|), then dy, then toward the mirror
// axis, then index. Index: scan order (what a plain 1953 loop with a strict
// comparison does; lopsided on a lattice). Euclidean: then r^2, then toward
// the mirror axis, then dy, then index. Max and Euclidean are mirror-invariant.
enum class TieRule { Index, Euclidean, Max };
enum class Refresh { Never, Every, Moved };
// One-sided: i feels its own eight (1953). Either: the pair acts if either is
// among the other's eight. Both: only if each is among the other's eight.
enum class ForceVariant { OneSided, Either, Both };
enum class Integrator { Leapfrog, Euler };
// Mirror: the wall is a plane of symmetry (image points are candidates), with a
// reflecting backstop. Reflect: the backstop only. Open: no wall. Periodic: the
// opposite side is joined on (both sides of an axis must say so).
enum class WallModel { Mirror, Reflect, Open, Periodic };

enum class Diagnostic {
  Energy,            // total energy with the pair potential
  Momentum,          // total momentum
  Centre,            // centre of mass
  MinDistance,       // smallest pair distance
  NeighbourChanges,  // points whose eight differ from their first eight
  CandidateMisses,   // points whose exact eight are not all among their candidates
  WallContacts,      // points with a wall image among their eight, and bounces
  MinJacobian,       // Jacobian method: the smallest cell area
  MeshNeighbours,    // Jacobian method: how many of the current eight are initial mesh neighbours
};

// A reading of LA-1557's "special treatment" of points adjoining the walls.
// Searched: wall images compete in the search like points (the default).
// Kept: the wall images among a point's first eight stay among its eight for
// the whole run, and the search fills only the other places, from points; a
// gas moving away from a wall then loses the wall's push gradually, not by a
// swap of neighbours at the first genuine difference of |dx| + |dy|.
enum class WallNeighbours { Searched, Kept };

struct Walls {
  WallModel left = WallModel::Mirror;
  WallModel right = WallModel::Mirror;
  WallModel bottom = WallModel::Mirror;
  WallModel top = WallModel::Mirror;
  WallNeighbours neighbours = WallNeighbours::Searched;
};

// A point moved off its lattice site before the run, and optionally given a
// velocity of its own on top of gas.velocity (gas.shift): the stress scenes'
// close encounters and the ensembles' last-place perturbations.
struct PointShift {
  int point = 0;
  double dx = 0.0, dy = 0.0;
  double dvx = 0.0, dvy = 0.0;
  int line = 0;  // where the file says it, for the error
};

// Metropolis, Rosenbluth, Rosenbluth, Teller and Teller (1953): rigid disks
// in a periodic unit square, started on a triangular lattice (per_row a row,
// alternate rows shifted half a spacing), moved one at a time. Lengths are in
// box units (the box is 1 x 1).
struct MetropolisScene {
  int per_row = 14;
  int rows = 16;
  double nu = 5.0;          // the paper's density parameter: d0 = d (1 - 2^(nu - 8)), d = 1 / per_row
  double diameter = 0.0;    // d0 itself when > 0 (instead of nu)
  double alpha = 0.0;       // the maximum displacement; 0: d - d0, the paper's choice
  double zone_limit = 1.5;  // K: the zones of equal area run from d0 to K d0
  int zones = 64;
  std::int64_t seed = 90524228696;  // the middle-square sequence's first number, 38 digits: 0 < seed < 2^38
  int print_every = 16;     // the sums S are printed (and cleared) every so many cycles
  int line = 0;             // the [metropolis] table's line, for the programs' errors

  int disks() const { return per_row * rows; }
  double spacing() const { return 1.0 / per_row; }
  double d0() const;
  double max_move() const;  // alpha, or d - d0
};

struct Scene {
  std::string file;  // where it was read from ("" when built in code)
  std::string name = "scene";
  Method method = Method::Neighbour;
  // The historical program that runs it (`maniac compare`): empty, the first
  // registered for its method (sim/programs/registry.cpp).
  std::string program;

  // The vessel, in lattice spacings; x = 0 is the mirror axis by default.
  double left = -8.0, right = 8.0, bottom = -17.5, top = 14.5;
  Walls walls;

  // The gas: a square lattice filling [left, right] x [surface, gas_top] plus a
  // triangular prominence below the surface (base on the surface, apex down).
  double spacing = 1.0;
  double surface = -0.5;
  double gas_top = 14.5;
  double prominence_base = 7.0;
  double prominence_height = 5.0;
  double prominence_centre = 0.0;
  int expected_points = 256;  // 0: no check
  int expected_points_line = 0;  // where the file says it, for the error
  double velocity_x = 0.0, velocity_y = 0.0;
  double mass = 1.0;
  std::vector<PointShift> shifts;

  double a = 1.0;
  double alpha = 1.0;
  ForceVariant variant = ForceVariant::OneSided;
  double gravity_x = 0.0, gravity_y = 0.0;

  double dt = 0.0625;
  int cycles = 100;
  Integrator integrator = Integrator::Leapfrog;

  int neighbours = 8;
  int candidates = 50;
  Metric metric = Metric::Manhattan;
  TieRule ties = TieRule::Max;
  Refresh refresh = Refresh::Never;
  int refresh_every = 10;
  double refresh_distance = 0.5;

  Precision precision = Precision::Double;
  int threads = 2;

  // Jacobian method: P = pressure * (J0 / J)^gamma.
  double pressure = 2.0;
  double gamma = 1.0;

  MetropolisScene metropolis;

  std::vector<Diagnostic> record;

  bool records(Diagnostic d) const;
  double axis() const { return 0.5 * (left + right); }
};

// Reads and checks a scene. Throws InputError naming the file, line and key.
Scene parse_scene(const std::string& text, const std::string& file);
Scene load_scene(const std::string& path);
// The checks that tie the precision to the rest of the scene (also run when
// the command line overrides the precision); `where` is blamed.
void check_precision(Scene& scene, const Location& where);
// Finds a scene by name in sim/scenes when `name_or_path` is not a file.
std::string resolve_scene_path(const std::string& name_or_path);

const char* diagnostic_name(Diagnostic d);

}  // namespace maniac::sim
