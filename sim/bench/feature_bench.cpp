// What each feature of a scene costs per cycle, on and off: the stepping plan
// leaves out what a scene does not use, so "off" should cost nothing.
//   build-sim/sim/sim_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <memory>

#include "emulator/files/home.hpp"
#include "sim/fixed40.hpp"
#include "sim/jacobian.hpp"
#include "sim/plan.hpp"
#include "sim/scene.hpp"

namespace maniac::sim {
namespace {

// Problem 1 with every optional feature off: the baseline.
Scene bare() {
  Scene s = load_scene(home_path("sim/scenes/problem1.toml"));
  s.walls = {WallModel::Open, WallModel::Open, WallModel::Open, WallModel::Open};
  s.record.clear();
  return s;
}

// One iteration is one cycle; every 100 cycles (the scene's horizon) the run
// starts again, untimed, so that every benchmark measures the same motion.
template <typename Model>
void cycles_of(benchmark::State& state, const Scene& scene, bool record) {
  auto model = std::make_unique<Model>(scene);
  int cycle = 0;
  for (auto _ : state) {
    if (++cycle > 100) {
      state.PauseTiming();
      model = std::make_unique<Model>(scene);
      cycle = 1;
      state.ResumeTiming();
    }
    model->step();
    if (record) benchmark::DoNotOptimize(model->record());
  }
}

void run_cycles(benchmark::State& state, const Scene& scene, bool record) { cycles_of<NeighbourPlan>(state, scene, record); }

void Bare(benchmark::State& st) { run_cycles(st, bare(), false); }
void Gravity(benchmark::State& st) {
  Scene s = bare();
  s.gravity_y = -0.5;
  run_cycles(st, s, false);
}
void MirrorWalls(benchmark::State& st) {
  Scene s = bare();
  s.walls = {WallModel::Mirror, WallModel::Mirror, WallModel::Mirror, WallModel::Mirror};
  run_cycles(st, s, false);
}
void RefreshEvery10(benchmark::State& st) {
  Scene s = bare();
  s.refresh = Refresh::Every;
  s.refresh_every = 10;
  run_cycles(st, s, false);
}
void SymmetrisedEither(benchmark::State& st) {
  Scene s = bare();
  s.variant = ForceVariant::Either;
  run_cycles(st, s, false);
}
void EuclideanRanking(benchmark::State& st) {
  Scene s = bare();
  s.metric = Metric::Euclidean;
  run_cycles(st, s, false);
}
void Diagnostic1(benchmark::State& st) {
  Scene s = bare();
  s.record = {static_cast<Diagnostic>(st.range(0))};
  st.SetLabel(diagnostic_name(s.record[0]));
  run_cycles(st, s, true);
}
void RecordOnlyE1E2(benchmark::State& st) { run_cycles(st, bare(), true); }
void Modern(benchmark::State& st) {
  Scene s = bare();
  s.precision = Precision::Modern;
  run_cycles(st, s, false);
}
void Fixed40(benchmark::State& st) {
  Scene s = bare();
  s.precision = Precision::Fixed40;
  cycles_of<Fixed40Model>(st, s, false);
}
void Jacobian(benchmark::State& st) {
  Scene s = load_scene(home_path("sim/scenes/jacobian.toml"));
  s.record.clear();
  s.cycles = 80;  // before the mesh tangles
  cycles_of<JacobianRun>(st, s, false);
}

BENCHMARK(Bare);
BENCHMARK(Gravity);
BENCHMARK(MirrorWalls);
BENCHMARK(RefreshEvery10);
BENCHMARK(SymmetrisedEither);
BENCHMARK(EuclideanRanking);
BENCHMARK(RecordOnlyE1E2);
BENCHMARK(Diagnostic1)->DenseRange(0, static_cast<int>(Diagnostic::WallContacts));
BENCHMARK(Modern);
BENCHMARK(Fixed40);
BENCHMARK(Jacobian);

}  // namespace
}  // namespace maniac::sim

BENCHMARK_MAIN();
