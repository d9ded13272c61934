// The "classical" method the report set against the neighbour method: a
// Lagrangian mesh over the initial lattice. Each cell is the quadrilateral of
// four lattice neighbours; its area J (the Jacobian) against its initial area
// gives the compression, P = pressure * (J0 / J)^gamma the pressure, and the
// pressure pushes each corner along the gradient of the area:
//   F_k = P dJ/dp_k = P/2 (y_{k+1} - y_{k-1}, x_{k-1} - x_{k+1})   (corners counter-clockwise)
// so momentum is conserved exactly and energy up to the integrator. Mirror walls
// close the mesh with cells whose far corners are the images of the wall's
// nodes; the free surface has no cell beyond it (vacuum, P = 0). The run stops
// at the first cycle where a cell has J <= 0 (the mesh has tangled).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/diagnostics.hpp"
#include "sim/geometry.hpp"
#include "sim/scene.hpp"
#include "sim/state.hpp"
#include "sim/state_fields.hpp"

namespace maniac::sim {

struct Cell {
  std::int32_t corner[4];  // sites, counter-clockwise from the lower left
  double mass;             // rho0 * J0: constant, so mass per cell is exact
  double initial_area;
  double gas_share;        // 1 for a cell of gas, 1/2 for a cell straddling a mirror wall
};

class JacobianRun {
 public:
  explicit JacobianRun(const Scene& scene);
  void step();
  Record record();
  State state() const { return state_; }
  std::string stopped() const { return stopped_; }
  void fields(StateFields& f);  // what a step carries to the next, for checkpoints

  const std::vector<Cell>& cells() const { return cells_; }
  double area(const Cell& c) const;
  int tangled_cycle() const { return tangled_cycle_; }  // -1 while the mesh holds
  double total_cell_mass() const;
  const std::vector<double>& point_mass() const { return point_mass_; }

 private:
  void compute_forces();
  void corners(const Cell& c, double (&x)[4], double (&y)[4]) const;

  Scene scene_;
  Geometry geometry_;
  State state_;
  std::vector<Cell> cells_;
  std::vector<double> point_mass_;
  std::vector<double> pressure_;
  std::vector<std::vector<int>> mesh_neighbours_;  // the lattice's eight around each point
  std::vector<char> on_surface_;                   // a lattice place around it is vacuum
  Geometry search_;  // points only, no images: for "current eight nearest"
  int cycle_ = 0;
  int tangled_cycle_ = -1;
  int tangled_cell_ = -1;
  int bounces_ = 0;
  std::string stopped_;
};

}  // namespace maniac::sim
