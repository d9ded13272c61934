// The points of a run, every K cycles and at its last cycle, as data for
// other tools: one CSV with a cycle column (NAME.csv: every snapshot in one
// table, what pandas, R or gnuplot read in one call), one VTK PolyData file
// a snapshot (NAME_CCCCCC.vtp: the points as vertices, the velocity a point
// vector, the point's index a scalar) and the ParaView collection of them
// (NAME.pvd, each file at its flow time). Written by the project's rule for
// outputs (emulator/outputs.hpp): every file checked before the run, all
// renamed into place by the command's commit at the end.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "emulator/files/outputs.hpp"
#include "sim/scene.hpp"
#include "sim/state.hpp"

namespace maniac::sim {

// The flow time a cycle stands for: dt; a Metropolis cycle (every disk moved
// once) has no flow time, and counts as 1.
double snapshot_time_step(const Scene& scene);

class SnapshotSeries {
 public:
  // A series NAME in `dir` (made when missing), a snapshot when cycle %
  // every == 0 and at the end. `first` to `last`: the cycles the run is to
  // go through, whose files are checked now (std::runtime_error: "cannot
  // write ...").
  SnapshotSeries(Outputs& outputs, const std::string& dir, int every, const std::string& name, double time_step, int first, int last);

  bool wants(int cycle) const { return every_ > 0 && cycle % every_ == 0; }
  // After every cycle of the run: kept when wanted, else remembered in case
  // it is the last. (Safe from another thread than the other series'.)
  void see(int cycle, const State& state);
  // The run's end (on the command's thread): the last cycle seen kept too,
  // and every file put into the outputs.
  void finish();

  const std::vector<int>& cycles() const { return cycles_; }
  std::string vtp_name(int cycle) const;

 private:
  Outputs& outputs_;
  std::string dir_, name_;
  int every_;
  double time_step_;
  AtomicStream* csv_ = nullptr;
  std::vector<int> cycles_;
  std::vector<std::string> vtps_;  // cycles_'s files, put by finish()
  int last_cycle_ = -1;
  State last_;

  void keep(int cycle, const State& state);
};

// One snapshot's file text (also for the tests' round trip).
std::string format_vtp(const State& state);
std::string format_pvd(const std::vector<std::pair<double, std::string>>& files);  // (time, file name)

}  // namespace maniac::sim
