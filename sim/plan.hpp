// The stepping plan of the neighbour method (double precision and modern
// mode): a scene is turned once into a list of stages, and a step runs just
// those stages. A scene without gravity, walls, candidate refresh or some
// diagnostic has no stage or probe for it, so it pays nothing for it per step.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/diagnostics.hpp"
#include "sim/forces.hpp"
#include "sim/geometry.hpp"
#include "sim/neighbours.hpp"

namespace maniac::sim {

// Everything the stages read and write.
struct NeighbourRun {
  Scene scene;
  Geometry geometry;
  PairLaw law;
  State state;
  SiteLists candidates;  // empty in modern mode
  SiteLists chosen;      // this cycle's neighbours, in rank order
  SiteLists first_chosen;
  Interactions pairs;  // the symmetrised variants' lists
  bool symmetric = false;
  std::vector<double> x_at_choice, y_at_choice;  // for refresh = "moved"
  std::vector<char> counted;  // free_surface = excluded: the points E1 and E2 count (sim/surface.hpp); else empty
  int cycle = 0;
  double time = 0.0;
  int bounces = 0;
  int refreshes = 0;
  long long search_work = 0;  // sites looked at choosing candidates: the count of work of set-up and refreshes
};

class Stage {
 public:
  virtual ~Stage() = default;
  virtual void run(NeighbourRun& r) = 0;
  virtual const char* name() const = 0;
};

class Probe {
 public:
  virtual ~Probe() = default;
  virtual void measure(const NeighbourRun& r, Record& out) = 0;
};

class NeighbourPlan {
 public:
  explicit NeighbourPlan(const Scene& scene);
  void step();
  Record record();  // E1, E2 and the recorded diagnostics of the current state
  NeighbourRun& run() { return run_; }
  const NeighbourRun& run() const { return run_; }
  std::vector<std::string> stage_names() const;

 private:
  NeighbourRun run_;
  std::vector<std::unique_ptr<Stage>> stages_;
  std::vector<std::unique_ptr<Probe>> probes_;
};

// The neighbour search of the plan: from candidates, or exact by cell list.
void choose_neighbours(NeighbourRun& r);

// The probes of the diagnostics a scene records (shared with the 40-bit model,
// which measures a double view of its words).
std::vector<std::unique_ptr<Probe>> make_probes(const Scene& scene);

}  // namespace maniac::sim
