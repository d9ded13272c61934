#include "sim/accuracy/skip.hpp"
// First: its struct names maniac::Image, which sim/geometry.hpp's sim::Image would shadow if included before.
#include "sim/programs/neighbour_program.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "emulator/cli.hpp"
#include "emulator/machine.hpp"
#include "emulator/trace.hpp"
#include "sim/plan.hpp"
#include "sim/scene.hpp"

namespace maniac::accuracy {

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double timed(const Variant& v) {
  if (v.prepare) v.prepare();
  const double t0 = now();
  v.trial();
  return now() - t0;
}

}  // namespace

std::vector<Ratio> measure_ratios(const std::string& group, const Variant& baseline, const std::vector<Variant>& variants, int rounds) {
  std::vector<double> best(variants.size() + 2, std::numeric_limits<double>::infinity());
  for (int r = 0; r < rounds; ++r) {
    best[0] = std::min(best[0], timed(baseline));
    for (std::size_t i = 0; i < variants.size(); ++i) best[i + 1] = std::min(best[i + 1], timed(variants[i]));
    best.back() = std::min(best.back(), timed(baseline));  // the A/A copy, at the other end of the round
  }
  std::vector<Ratio> out;
  out.push_back({group, "baseline (A/A)", baseline.state, best.back(), best.back() / best[0]});
  for (std::size_t i = 0; i < variants.size(); ++i)
    out.push_back({group, variants[i].feature, variants[i].state, best[i + 1], best[i + 1] / best[0]});
  return out;
}

// ---- the stepping plan: problem 1 with every optional feature off ----

namespace {

sim::Scene bare_scene() {
  sim::Scene s = sim::load_scene(sim::resolve_scene_path("problem1"));
  s.walls = {sim::WallModel::Open, sim::WallModel::Open, sim::WallModel::Open, sim::WallModel::Open};
  s.record.clear();
  return s;
}

Variant plan_variant(const std::string& feature, const std::string& state, const sim::Scene& scene, int cycles, bool record) {
  auto plan = std::make_shared<std::unique_ptr<sim::NeighbourPlan>>();
  Variant v;
  v.feature = feature;
  v.state = state;
  v.prepare = [plan, scene] { *plan = std::make_unique<sim::NeighbourPlan>(scene); };
  v.trial = [plan, cycles, record] {
    double sink = 0;
    for (int c = 0; c < cycles; ++c) {
      (*plan)->step();
      if (record) sink += (*plan)->record().e1;
    }
    if (!std::isfinite(sink)) say_error(fmt::format("(non-finite E1)\n"));
  };
  return v;
}

}  // namespace

std::vector<Ratio> sim_feature_ratios(int rounds, int cycles) {
  const sim::Scene bare = bare_scene();
  std::vector<Variant> vs;
  auto with = [&](auto change) {
    sim::Scene s = bare;
    change(s);
    return s;
  };
  vs.push_back(plan_variant("gravity", "on", with([](sim::Scene& s) { s.gravity_y = -0.5; }), cycles, false));
  vs.push_back(plan_variant("gravity", "off", with([](sim::Scene& s) { s.gravity_x = s.gravity_y = 0.0; }), cycles, false));
  vs.push_back(plan_variant("mirror walls", "on", with([](sim::Scene& s) {
                              s.walls = {sim::WallModel::Mirror, sim::WallModel::Mirror, sim::WallModel::Mirror, sim::WallModel::Mirror};
                            }),
                            cycles, false));
  vs.push_back(plan_variant("mirror walls", "off", bare, cycles, false));
  vs.push_back(plan_variant("candidate refresh (every 10)", "on", with([](sim::Scene& s) {
                              s.refresh = sim::Refresh::Every;
                              s.refresh_every = 10;
                            }),
                            cycles, false));
  vs.push_back(plan_variant("candidate refresh (every 10)", "off", with([](sim::Scene& s) {
                              s.refresh = sim::Refresh::Never;
                              s.refresh_every = 10;
                            }),
                            cycles, false));
  std::vector<Ratio> out = measure_ratios("sim (plan, problem 1, no walls)", plan_variant("baseline", "all off", bare, cycles, false), vs, rounds);
  // Diagnostics: a record each cycle; the baseline records E1 and E2 only.
  std::vector<Variant> ds;
  for (int d = 0; d <= static_cast<int>(sim::Diagnostic::WallContacts); ++d) {
    const auto diag = static_cast<sim::Diagnostic>(d);
    const sim::Scene s = with([&](sim::Scene& x) { x.record = {diag}; });
    ds.push_back(plan_variant(std::string("diagnostic ") + sim::diagnostic_name(diag), "on", s, cycles, true));
  }
  ds.push_back(plan_variant("every diagnostic", "off", bare, cycles, true));
  const auto more = measure_ratios("sim (record each cycle)", plan_variant("baseline", "E1, E2 only", bare, cycles, true), ds, rounds);
  out.insert(out.end(), more.begin(), more.end());
  return out;
}

// ---- the machine: the neighbour program on problem 1 ----

namespace {

struct ProgramRun {
  sim::NeighbourImage program;
  Tape tape;
  Profile profile;
};

Variant machine_variant(const std::string& feature, const std::string& state, std::shared_ptr<const ProgramRun> pr,
                        std::function<void(Machine&)> attach, std::function<void(Machine&)> between) {
  auto m = std::make_shared<std::unique_ptr<Machine>>();
  Variant v;
  v.feature = feature;
  v.state = state;
  v.prepare = [m, pr, attach] {
    *m = std::make_unique<Machine>(pr->profile);
    (*m)->load(pr->program.image);
    (*m)->tape = pr->tape;
    (*m)->stop_on_overflow = true;
    if (attach) attach(**m);
  };
  v.trial = [m, between] {
    // In chunks of orders, as a monitor or a per-cycle reader would run it.
    for (;;) {
      const Stop s = (*m)->run({200000, 0});
      if (between) between(**m);
      if (s.reason != StopReason::OrderLimit) {
        if (s.reason != StopReason::Halt) say_error(fmt::format("the program stopped: {}\n", stop_name(s.reason)));
        return;
      }
    }
  };
  return v;
}

}  // namespace

std::vector<Ratio> emulator_feature_ratios(int rounds, int cycles) {
  auto pr = std::make_shared<ProgramRun>();
  sim::Scene scene = sim::load_scene(sim::resolve_scene_path("problem1"));
  scene.precision = sim::Precision::Fixed40;
  pr->program = sim::assemble_neighbour();
  pr->tape = sim::neighbour_tape(scene, pr->program, cycles, 0);
  pr->profile = sim::neighbour_profile("maniac", scene);
  const std::shared_ptr<const ProgramRun> p = pr;
  auto sink = std::make_shared<std::size_t>(0);
  std::vector<Variant> vs;
  vs.push_back(machine_variant("read-around accounting", "on (count)", p,
                               [p](Machine& m) { m.read_around = ReadAround(p->profile, ReadAroundPolicy::Count); }, {}));
  vs.push_back(machine_variant("read-around accounting", "off (after on)", p, [p](Machine& m) {
    m.read_around = ReadAround(p->profile, ReadAroundPolicy::Count);
    m.read_around = ReadAround(p->profile, ReadAroundPolicy::Off);
  }, {}));
  vs.push_back(machine_variant("trace (a line per order)", "on", p, [sink](Machine& m) {
    m.instruments.before_order = [&m, sink](std::uint32_t slot) { *sink += trace_line(m, slot).size(); };
  }, {}));
  vs.push_back(machine_variant("trace (a line per order)", "off (after on)", p, [sink](Machine& m) {
    m.instruments.before_order = [sink](std::uint32_t) { ++*sink; };
    m.instruments.before_order = nullptr;
  }, {}));
  vs.push_back(machine_variant("time breakdown (read every 200,000 orders)", "on", p, {},
                               [sink](Machine& m) { *sink += static_cast<std::size_t>(m.breakdown().total() & 1); }));
  return measure_ratios(fmt::format("emulator (neighbour program, problem 1, {} cycles)", cycles),
                        machine_variant("baseline", "nothing attached", p, {}, {}), vs, rounds);
}

void register_skip_command(CLI::App& bench) {
  struct Opts {
    int rounds = 7, cycles = 100, machine_cycles = 2;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* skip = bench.add_subcommand("skip", "What each optional feature costs, on and off, as ratios measured in one run");
  skip->add_option("--rounds", o->rounds, "Interleaved rounds (the smallest time of each is kept)")->check(CLI::Range(1, 1000));
  skip->add_option("--cycles", o->cycles, "Cycles of the sim's trials")->check(CLI::Range(1, 100000));
  skip->add_option("--machine-cycles", o->machine_cycles, "Cycles of the emulated program's trials")->check(CLI::Range(1, 1000));
  skip->callback([o] {
    std::vector<Ratio> rows = sim_feature_ratios(o->rounds, o->cycles);
    const auto em = emulator_feature_ratios(o->rounds, o->machine_cycles);
    rows.insert(rows.end(), em.begin(), em.end());
    fmt::print("| group | feature | state | smallest trial (ms) | ratio to baseline |\n|---|---|---|---|---|\n");
    for (const auto& r : rows) fmt::print("| {} | {} | {} | {:.3f} | {:.3f} |\n", r.group, r.feature, r.state, 1e3 * r.seconds, r.ratio);
  });
}

}  // namespace maniac::accuracy
