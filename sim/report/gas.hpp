// Pictures of the gas: a row of panels, one per chosen cycle, each with the
// vessel's walls, the outline of the gas at the start (the surface with its
// triangular prominence), the points coloured by speed on one scale for the
// whole row, and for a program whose points are a mesh's corners (the
// Jacobian program) the mesh with the tangled cells (J <= 0) filled. Drawn
// with cairo.
#pragma once

#include <string>
#include <vector>

#include "sim/report/runs.hpp"

namespace maniac::report {

struct GasPicture {
  std::string title;
  int width = 0, height = 0;  // of the PNG, set by render_gas
  int tangled_cells = 0;      // in the panels, all together
  std::string png;
};

// Panels of `snapshots`.
// `mesh`: the cells joining the points (HistoricalProgram::mesh), drawn under them; may be empty.
GasPicture render_gas(const sim::Scene& scene, const std::vector<sim::MeshCell>& mesh, const std::vector<Snapshot>& snapshots,
                      const std::string& title);

}  // namespace maniac::report
