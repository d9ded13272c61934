#include "sim/programs/jacobian_program.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/text_lines.hpp"
#include "emulator/profile.hpp"
#include "emulator/read_around.hpp"
#include "emulator/run_report.hpp"
#include "sim/jacobian.hpp"

namespace maniac::sim {

using namespace jac40;

JacobianImage assemble_jacobian() {
  JacobianImage out{assemble_program("jacobian.mas")};
  // The native model's tape layout must be the program's.
  if (out.address("HDRLEN") != static_cast<std::uint32_t>(kHeaderWords))
    throw std::runtime_error(fmt::format("jacobian.mas has HDRLEN {}, the native model {}", out.address("HDRLEN"), kHeaderWords));
  // Code, constants and storage run to mem_end; X and Y fill 0o1000-0o1777.
  out.williams_words = out.address("mem_end") + 2 * kMaxPoints;
  return out;
}

Tape jacobian_tape(const JacobianLayout& L) {
  Tape t;
  t.words = L.header;
  t.words.insert(t.words.end(), L.drum.begin(), L.drum.end());
  std::vector<Word> x(kMaxPoints, 0);
  std::copy(L.x.begin(), L.x.end(), x.begin());
  t.words.insert(t.words.end(), x.begin(), x.end());
  t.words.insert(t.words.end(), L.y.begin(), L.y.end());
  return t;
}

Tape jacobian_tape(const Scene& scene) { return jacobian_tape(jacobian_layout(scene, scene.cycles)); }

JacobianPrintout parse_jacobian_printout(const std::string& text, int points) {
  JacobianPrintout out;
  std::istringstream in(text);
  std::string line;
  std::vector<std::pair<Word, Word>> pairs;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string a, b, extra;
    ls >> a >> b >> extra;
    if (a.empty()) continue;
    Word wa = 0, wb = 0;
    if ((a == "T" || a == "P") && parse_octal_word(b, wb)) {
      out.stop = a[0];
      out.stop_cycle = wb;
      continue;
    }
    if (!extra.empty() || !parse_octal_word(a, wa) || !parse_octal_word(b, wb))
      throw std::runtime_error(fmt::format("the Jacobian printout has a line it cannot read: '{}'", line));
    pairs.emplace_back(wa, wb);
  }
  // The last `points` lines are the dump when the run reached its end.
  const std::size_t dump = out.stop == 0 && pairs.size() >= static_cast<std::size_t>(points) ? static_cast<std::size_t>(points) : 0;
  for (std::size_t i = 0; i + dump < pairs.size(); ++i) out.e1.push_back(pairs[i].first), out.e2.push_back(pairs[i].second);
  for (std::size_t i = pairs.size() - dump; i < pairs.size(); ++i) out.x.push_back(pairs[i].first), out.y.push_back(pairs[i].second);
  return out;
}

namespace {

// The points as the machine holds them: X, Y in memory, the velocities in the
// point records on the drum (none before the first sweep).
State machine_points(const Machine& m, std::uint32_t xa, std::uint32_t ya, int n, bool moving) {
  State s;
  s.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    s.x[k] = std::ldexp(to_fraction(m.memory[xa + static_cast<std::uint32_t>(i)]), kPosition);
    s.y[k] = std::ldexp(to_fraction(m.memory[ya + static_cast<std::uint32_t>(i)]), kPosition);
    if (moving) {
      s.vx[k] = std::ldexp(to_fraction(m.drum.words[kRecord * k]), kVelocity);
      s.vy[k] = std::ldexp(to_fraction(m.drum.words[kRecord * k + 1]), kVelocity);
    }
  }
  return s;
}

}  // namespace

JacobianRunResult run_jacobian(const Scene& scene, const std::string& profile, int cycles,
                               const std::function<void(const CycleView&)>& on_cycle) {
  JacobianRunResult res;
  ProgramComparison& cmp = res.comparison;
  const JacobianLayout layout = jacobian_layout(scene, cycles);
  const JacobianImage img = assemble_jacobian();
  const int n = layout.points;
  cmp.program = "jacobian";
  cmp.scene = scene.name;
  cmp.profile = profile;
  cmp.williams_words = img.williams_words;
  cmp.drum_words = layout.drum.size();
  cmp.reported_minutes_per_cycle = 2.0;

  const Profile named = find_profile(profile);
  if (layout.drum.size() > named.drum_words)
    throw std::runtime_error(fmt::format("the Jacobian program needs {} drum words; profile {} has {}", layout.drum.size(), profile,
                                         named.drum_words));
  const std::unique_ptr<Machine> machine = program_machine(img, named, jacobian_tape(layout));
  Machine& m = *machine;
  const std::uint32_t sweep_slot = img.slot("sweep"), end_slot = img.slot("cycle_end");
  m.stop_at(sweep_slot);
  m.stop_at(end_slot);
  const std::uint32_t xa = img.address("xarr"), ya = img.address("yarr");

  Jacobian40 model(layout);
  Scene read_for_energies = scene;
  read_for_energies.record.clear();  // the double method is read for E1, E2 and positions only
  JacobianRun dbl(read_for_energies);
  int dbl_steps = 0;
  int sweeps_started = 0;
  CycleClock clock;
  Breakdown cycle1_start;

  for (;;) {
    const Stop st = m.run({4'000'000'000ull, 0});
    res.stop = st;
    if (st.reason == StopReason::Breakpoint && st.slot == sweep_slot) {
      if (++sweeps_started == 1 && on_cycle) {  // the tape is read: the lattice
        State lattice;
        lattice.resize(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) {
          const auto k = static_cast<std::size_t>(i);
          lattice.x[k] = std::ldexp(to_fraction(layout.x[k]), kPosition);
          lattice.y[k] = std::ldexp(to_fraction(layout.y[k]), kPosition);
        }
        on_cycle(CycleView{0, lattice, nullptr});
      }
      if (sweeps_started == 2) {  // sweep 1 begins: the set-up is over
        res.setup_time = m.clock;
        clock.restart(m);
        cycle1_start = m.breakdown();
      }
      continue;
    }
    if (st.reason != StopReason::Breakpoint || st.slot != end_slot) break;
    const int cycle = static_cast<int>(cmp.cycles.size()) + 1;
    CycleComparison c;
    c.cycle = cycle;
    try {
      while (model.sweeps_done() <= cycle) model.sweep();
    } catch (const std::exception& e) {
      res.model_stop = e.what();
      res.model_stop_cycle = model.sweeps_done();
    }
    // State: X, Y and the point records.
    std::vector<Word> emu;
    for (int i = 0; i < n; ++i) emu.push_back(m.memory[xa + static_cast<std::uint32_t>(i)]);
    for (int i = 0; i < n; ++i) emu.push_back(m.memory[ya + static_cast<std::uint32_t>(i)]);
    for (int i = 0; i < kRecord * n; ++i) emu.push_back(m.drum.words[static_cast<std::size_t>(i)]);
    const std::vector<Word> mod = model.state_words();
    c.state_words = emu.size();
    for (std::size_t i = 0; i < emu.size(); ++i) c.differing_words += (i >= mod.size() || emu[i] != mod[i]) ? 1 : 0;
    const JacobianPrintout pr = parse_jacobian_printout(m.printer.output, n);
    if (!pr.e1.empty()) c.e1 = pr.e1.back(), c.e2 = pr.e2.back();
    c.differing_words += (c.e1 != model.e1()) + (c.e2 != model.e2());
    c.e1_emulated = std::ldexp(to_fraction(c.e1), kEnergy);
    c.e2_emulated = std::ldexp(to_fraction(c.e2), kEnergy);
    // The double method: E at this cycle; positions one step on (the sweep
    // has drifted the points already), except at the last cycle.
    while (dbl_steps < cycle && dbl.stopped().empty()) dbl.step(), ++dbl_steps;
    const Record r = dbl.record();
    c.e1_double = r.e1;
    c.e2_double = r.e2;
    if (cycle < cycles && dbl.stopped().empty()) dbl.step(), ++dbl_steps;
    const State ds = dbl.state();
    for (int i = 0; i < n; ++i) {
      const double ex = std::ldexp(to_fraction(m.memory[xa + static_cast<std::uint32_t>(i)]), kPosition);
      const double ey = std::ldexp(to_fraction(m.memory[ya + static_cast<std::uint32_t>(i)]), kPosition);
      c.max_position_gap = std::max(c.max_position_gap, std::hypot(ex - ds.x[static_cast<std::size_t>(i)], ey - ds.y[static_cast<std::size_t>(i)]));
    }
    clock.close(m, m.drum.words.size(), c);
    if (cycle == 1) {
      res.cycle_breakdown = m.breakdown() - cycle1_start;
      res.cycle_sections = time_by_section(res.cycle_breakdown, sections_of(img.image.symbols));
    }
    cmp.cycles.push_back(c);
    if (on_cycle && res.model_stop.empty()) on_cycle(CycleView{cycle, machine_points(m, xa, ya, n, true), nullptr});
  }
  // A stop the model also made (T or P), at the same sweep.
  if (res.model_stop.empty() && !model.finished()) {
    try {
      while (!model.finished()) model.sweep();
    } catch (const std::exception& e) {
      res.model_stop = e.what();
      res.model_stop_cycle = model.sweeps_done();
    }
  }
  res.printout = parse_jacobian_printout(m.printer.output, n);
  res.final_x.assign(model.x().begin(), model.x().begin() + n);
  res.final_y.assign(model.y().begin(), model.y().begin() + n);
  cmp.breakdown = m.breakdown();
  cmp.sections = time_by_section(cmp.breakdown, sections_of(img.image.symbols));
  cmp.read_around_failures = m.read_around.failures();
  cmp.read_around_report = m.read_around.report(8);
  return res;
}

ProgramComparison compare_jacobian(const Scene& scene, const std::string& profile, int cycles) {
  return run_jacobian(scene, profile, cycles).comparison;
}

}  // namespace maniac::sim

namespace maniac::sim {

namespace {

class JacobianProgram final : public HistoricalProgram {
 public:
  std::vector<MeshCell> mesh(const Scene& scene) const override {
    const JacobianRun model(scene);
    std::vector<MeshCell> out;
    for (const Cell& c : model.cells()) out.push_back({{c.corner[0], c.corner[1], c.corner[2], c.corner[3]}});
    return out;
  }
  const ProgramInfo& info() const override {
    static const ProgramInfo i{"jacobian", "Jacobian (mesh) method", "jacobian.mas", Method::Jacobian, 2.0,
                               "LA-1557 (Ulam and Pasta 1953)", {"jacobian"},
                               0.05, "",  // 117,000 orders a cycle (traces/jacobian.trace)
                               {"the Jacobian program's points and mesh (40-bit model = emulator)", "points and mesh",
                                "The Jacobian method's pictures are the positions of its native 40-bit model after each sweep (the emulator's "
                                "words equal the model's, 0 differing, table below); its mesh is sim/jacobian's, the cells of four lattice "
                                "neighbours plus the cells closed by the mirror walls' images (drawn clipped to the vessel)."}};
    return i;
  }
  void check(const Scene& scene) const override { (void)jacobian_layout(scene, scene.cycles); }
  Tape tape(const Scene& scene, int cycles, int) const override {
    Scene s = scene;
    if (cycles >= 0) s.cycles = cycles;
    return jacobian_tape(s);
  }
  void run_models(const Scene& scene, int cycles, bool with_double) const override {
    const int n = cycles < 0 ? scene.cycles : cycles;
    Jacobian40 model(jacobian_layout(scene, n));
    try {
      while (!model.finished()) model.sweep();
    } catch (const std::exception&) {  // the mesh tangled (or an overflow): the run ends there too
    }
    if (!with_double) return;
    Scene read_for_energies = scene;
    read_for_energies.record.clear();
    JacobianRun dbl(read_for_energies);
    for (int c = 1; c <= n && dbl.stopped().empty(); ++c) dbl.step(), (void)dbl.record();
  }
  ProgramRun run(const Scene& scene, const std::string& profile, const RunOptions& o) const override {
    ProgramRun r;
    JacobianRunResult jr = run_jacobian(scene, profile, o.cycles < 0 ? scene.cycles : o.cycles, o.on_cycle);
    r.comparison = std::move(jr.comparison);
    r.timed = jr.cycle_breakdown;
    r.timed_sections = jr.cycle_sections;
    r.timed_cycles = 1;
    r.timed_of = "cycle 1";
    r.setup_time = jr.setup_time;
    if (!jr.model_stop.empty()) r.ended = fmt::format("ended at cycle {}: {}", jr.model_stop_cycle, jr.model_stop);
    if (jr.stop.reason != StopReason::Halt) r.stopped = fmt::format("the machine stopped: {}", stop_name(jr.stop.reason));
    return r;
  }
};

}  // namespace

const HistoricalProgram& jacobian_program() {
  static const JacobianProgram p;
  return p;
}

}  // namespace maniac::sim
