// Pictures of the gas: a row of panels, one per chosen cycle, each with what
// the program's picture frame (sim/programs/picture_frame.hpp) gives: the
// region's sides as they behave (a wall solid, an open side dashed, a
// periodic side dotted), the outline of the gas at the start, the points
// coloured by speed on one scale for the whole row or in one colour; and for
// a program whose points are a mesh's corners (the Jacobian program) the
// mesh with the tangled cells (J <= 0) filled. Drawn with cairo.
#pragma once

#include <string>
#include <vector>

#include "sim/programs/picture_frame.hpp"
#include "sim/report/runs.hpp"

namespace maniac::report {

struct GasPicture {
  std::string title;
  int width = 0, height = 0;  // of the PNG, set by render_gas
  int tangled_cells = 0;      // in the panels, all together
  std::string png;
};

// Panels of `snapshots` of a run of `scene`, in `frame` (HistoricalProgram::frame).
// `mesh`: the cells joining the points (HistoricalProgram::mesh), drawn under them; may be empty.
GasPicture render_gas(const sim::Scene& scene, const sim::PictureFrame& frame, const std::vector<sim::MeshCell>& mesh,
                      const std::vector<Snapshot>& snapshots, const std::string& title);

// What the picture of `frame` shows, for its caption: the frame's key, and
// how the points are drawn when they are finer than a pixel.
std::string gas_key(const sim::PictureFrame& frame);

}  // namespace maniac::report
