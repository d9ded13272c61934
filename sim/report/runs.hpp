// The runs `maniac reproduce` reports on: one scene under one profile on the
// emulator, beside the native 40-bit model and the double reference, with
// what the report's pictures need besides the comparison (positions at
// chosen cycles, neighbour changes per cycle, the Jacobian mesh).
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "sim/programs/comparison.hpp"
#include "sim/programs/program.hpp"
#include "sim/scene.hpp"
#include "sim/snapshots.hpp"
#include "sim/state.hpp"

namespace maniac::report {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The gas at the end of one cycle: positions and velocities (x, y, vx, vy).
struct Snapshot {
  int cycle = 0;
  sim::State state;
  std::string note;  // e.g. "the last whole sweep before the mesh tangled"
};

// Per cycle (from cycle 1): how many of a point's eight nearest are not among
// its eight of the cycle before, averaged over the interior and the boundary
// points (boundary: at cycle 0 one of the eight lattice places around the
// point holds no point, being in the vacuum or beyond a wall).
struct NeighbourChanges {
  std::vector<int> cycle;
  std::vector<double> interior, boundary;  // mean changed a point
  int interior_points = 0, boundary_points = 0;
  std::uint64_t interior_total = 0, boundary_total = 0;
};

struct Run {
  const sim::HistoricalProgram* program = nullptr;
  std::string scene_name, profile;
  sim::Scene scene;
  sim::ProgramComparison pc;
  Breakdown breakdown;  // of the cycles timed (neighbour: cycles 1-N; Jacobian: cycle 1)
  std::vector<SectionTime> sections;
  int timed_cycles = 0;  // cycles that breakdown covers
  std::string breakdown_of;
  std::string note, stopped, ended;
  // Machine time of cycles 1-N, summed from the per-cycle record.
  Nanoseconds cycles_time = 0;
  int cycles_counted = 0;
  std::vector<Snapshot> snapshots;  // at the asked cycles (when asked)
  NeighbourChanges changes;         // programs that choose neighbours
  std::vector<sim::Counter> counters;
  std::string label() const { return fmt::format("{}: {} ({})", pc.program, scene_name, profile); }
  double minutes_per_cycle() const {
    return cycles_counted > 0 ? static_cast<double>(cycles_time) / 60e9 / cycles_counted : kNaN;
  }
};

struct RunRequest {
  std::string program;  // empty: the scene's own (sim::program_for)
  std::string scene, profile;
  std::vector<std::string> sets;  // the scene's --set overrides
  int cycles = 100;
  std::vector<int> snapshot_cycles;  // empty: no pictures from this run
  bool with_double = true;
  sim::SnapshotSeries* series = nullptr;  // sees every cycle's points when given
  // Called with the work done since the last call, in units of run_cost:
  // after each cycle of a neighbour run, at the end of a Jacobian run.
  std::function<void(double)> advance;
};

Run execute(const RunRequest& request);  // throws std::runtime_error / InputError

// The work of a run, for the progress bar, in cycles of the straightforward
// neighbour program (ProgramInfo::cycle_cost).
double run_cost(const RunRequest& request);

}  // namespace maniac::report
