// The fields the 40-bit model and the Jacobian run carry from one cycle to
// the next (sim/state_fields.hpp), beside each other so that a checkpoint's
// contents can be read in one place.
#include "sim/fixed40.hpp"
#include "sim/jacobian.hpp"

namespace maniac::sim {

void Fixed40Model::fields(StateFields& f) {
  f.field("x", x_);
  f.field("y", y_);
  f.field("vx", vx_);
  f.field("vy", vy_);
  f.field("fx", fx_);
  f.field("fy", fy_);
  f.field("candidates", candidates_.sites);
  f.field("chosen", chosen_.sites);
  f.field("first-chosen", first_chosen_.sites);
  f.value("e1", e1_);
  f.value("e2", e2_);
  f.value("cycle", cycle_);
  f.value("bounces", bounces_);
}

void JacobianRun::fields(StateFields& f) {
  f.points(state_);
  f.field("pressure", pressure_);
  f.value("cycle", cycle_);
  f.value("tangled-cycle", tangled_cycle_);
  f.value("tangled-cell", tangled_cell_);
  f.value("bounces", bounces_);
}

}  // namespace maniac::sim
