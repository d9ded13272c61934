// One interface over the three ways to run a scene (neighbour method in double
// or modern mode, its 40-bit model, the Jacobian method), so the command line
// and the tests drive them the same way.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/diagnostics.hpp"
#include "sim/scene.hpp"
#include "sim/state.hpp"
#include "sim/state_fields.hpp"

namespace maniac::sim {

class Simulation {
 public:
  virtual ~Simulation() = default;
  virtual void step() = 0;
  virtual Record record() = 0;
  // Positions and velocities as doubles (the 40-bit model converts its words).
  virtual State state() const = 0;
  // Non-empty once the run cannot go on (a tangled mesh, a 40-bit overflow).
  virtual std::string stopped() const { return {}; }
  // A failed run (a 40-bit overflow) has no valid state for the stopping
  // cycle; a run that ended by its physics (a tangled mesh) has.
  virtual bool failed() const { return false; }
  virtual std::vector<std::string> stage_names() const { return {}; }
  // What the run carries between cycles, for checkpoints (sim/checkpoint.hpp).
  virtual void fields(StateFields& f) = 0;
};

std::unique_ptr<Simulation> make_simulation(const Scene& scene);

struct RunSummary {
  std::vector<Record> records;  // cycle 0 to the last cycle run
  std::string stopped;          // why it stopped early, if it did
  bool failed = false;          // stopped by an error (overflow), not by the physics
};

// Runs `cycles` cycles (the scene's when negative); on_record sees each record
// as it is made.
RunSummary run_scene(const Scene& scene, int cycles = -1, const std::function<void(const Record&)>& on_record = {});

// Goes on with a run whose records so far (cycle 0 on) are `summary.records`,
// to `cycles` cycles in all; after each cycle kept, between_cycles may return
// false to stop there (an interrupt) with the run still able to go on.
void continue_run(Simulation& sim, RunSummary& summary, int cycles, const std::function<void(const Record&)>& on_record,
                  const std::function<bool()>& between_cycles = {});

}  // namespace maniac::sim
