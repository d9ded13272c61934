// `maniac reproduce --scene FILE`: scenes of one's own in the report. Each
// is run by every historical program of its method that takes it (after the
// report's own runs, so the inference still takes each program's first
// scene, the report's); a program that refuses it says why; a scene no
// program runs gets its pictures from the native reference instead.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "sim/report/report.hpp"
#include "sim/report/runs.hpp"
#include "sim/report/sections.hpp"

namespace maniac::report {

struct OwnScene {
  sim::Scene scene;
  std::string file;   // as given
  std::string note;   // for the report: who ran it, who refused it and why
  bool native = false;  // no program runs it: the native reference's points instead
};

// The scenes of `o.scenes` with `o.sets`, their runs added to `work` (the
// first profile's with `snapshot_cycles`). Throws InputError for a bad scene,
// a --set without a --scene, or a name the report already has.
std::vector<OwnScene> own_scene_runs(const ReportOptions& o, const std::vector<std::string>& profiles, const std::vector<int>& snapshot_cycles,
                                     std::vector<RunRequest>& work);

// The native reference's run of a scene no program takes, for its picture:
// the points at `snapshot_cycles` (and at its end, when it ends earlier);
// `series` (may be null) sees every cycle. Empty when the native reference
// cannot run it either (then the note says so).
std::vector<Snapshot> native_snapshots(OwnScene& own, int cycles, const std::vector<int>& snapshot_cycles, sim::SnapshotSeries* series);

}  // namespace maniac::report
