// The Metropolis program (asm/programs/metropolis.mas) on the emulator, word
// for word against its 40-bit model (metropolis40.*) and measured against
// the double reference: every disk coordinate, the histogram, the sums, the
// random number and the accepted count at the end of every cycle, and every
// word of the printout.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "emulator/files/input_error.hpp"
#include "emulator/files/text_lines.hpp"
#include "emulator/profile.hpp"
#include "emulator/run_report.hpp"
#include "sim/programs/metropolis40.hpp"
#include "sim/programs/program.hpp"

namespace maniac::sim {

namespace {

using namespace met40;

// The printout: one 14-digit octal word a line.
std::vector<Word> printed_words(const std::string& text) {
  std::vector<Word> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    Word w = 0;
    if (!parse_octal_word(line, w)) throw std::runtime_error(fmt::format("the Metropolis printout has a line it cannot read: '{}'", line));
    out.push_back(w);
  }
  return out;
}

// The smallest periodic distance between the two runs' copies of a disk, in lattice spacings.
double gap(double a, double b) {
  double d = a - b;
  d -= std::nearbyint(d);
  return std::fabs(d);
}

class MetropolisProgram final : public HistoricalProgram {
 public:
  const ProgramInfo& info() const override {
    static const ProgramInfo i{"metropolis", "Metropolis et al., rigid disks", "metropolis.mas", Method::Metropolis, 3.0,
                               "Metropolis, Rosenbluth, Rosenbluth, Teller and Teller, J. Chem. Phys. 21, 1087 (1953)",
                               {"metropolis"},
                               0.18, "",  // about 0.42 million orders a cycle against 2.4
                               {"the Metropolis program's disks on the emulated machine", "the disks", ""}};
    return i;
  }
  // The periodic unit box, the disks to scale; one colour, as the disks carry no velocity (a trial move is a jump).
  PictureFrame frame(const Scene& scene) const override {
    PictureFrame f;
    f.left = 0, f.right = 1, f.bottom = 0, f.top = 1;
    f.units = "box lengths";
    f.spacing = scene.metropolis.spacing();
    f.sides = {WallModel::Periodic, WallModel::Periodic, WallModel::Periodic, WallModel::Periodic};
    f.radius = 0.5 * scene.metropolis.d0();
    f.by_speed = false;
    f.point_is = fmt::format("disk drawn to its diameter d0 = {:.4g}", scene.metropolis.d0());
    f.colour_is = "one colour: the method moves a disk by trial jumps and gives it no velocity";
    f.x_ticks = f.y_ticks = {0, 0.5, 1};
    return f;
  }
  void check(const Scene& scene) const override { (void)met40::layout(scene, scene.cycles); }
  Tape tape(const Scene& scene, int cycles, int) const override { return met40::tape(met40::layout(scene, cycles < 0 ? scene.cycles : cycles)); }
  ProgramRun run(const Scene& scene, const std::string& profile, const RunOptions& o) const override;
  void run_models(const Scene& scene, int cycles, bool with_double) const override {
    const int n = cycles < 0 ? scene.cycles : cycles;
    const Layout lay = met40::layout(scene, n);
    Model model(lay);
    Reference ref(scene, lay);
    for (int c = 1; c <= n; ++c) {
      model.cycle();
      if (with_double) ref.cycle();
      model.close_cycle();
      if (with_double) ref.close_cycle();
    }
  }
};

ProgramRun MetropolisProgram::run(const Scene& scene, const std::string& profile_name, const RunOptions& o) const {
  const int cycles = o.cycles < 0 ? scene.cycles : o.cycles;
  const Layout lay = met40::layout(scene, cycles);
  const AssembledProgram program = assemble_program(info().source);
  ProgramRun r;
  ProgramComparison& cmp = r.comparison;
  cmp.program = info().name;
  cmp.scene = scene.name;
  cmp.profile = profile_name;
  cmp.reported_minutes_per_cycle = info().reported_minutes;
  cmp.williams_words = program.address("mem_end");
  cmp.drum_words = 0;

  const Profile profile = program_profile(profile_name, 0, &r.note);
  std::unique_ptr<Machine> m = program_machine(program, profile, met40::tape(lay));
  m->stop_on_overflow = false;  // the periodic box is the adder's wrap-around (docs/programs.md)
  const std::uint32_t run0 = program.slot("run0"), cyc_end = program.slot("cyc_end");
  m->stop_at(run0);
  m->stop_at(cyc_end);
  const std::uint32_t xa = program.address("xarr"), ya = program.address("yarr"), ha = program.address("hist"),
                      sa = program.address("sums"), xia = program.address("xi"), acca = program.address("acc");

  Stop stop = m->run({});
  if (stop.reason != StopReason::Breakpoint || stop.slot != run0) {
    r.stopped = "the machine stopped in the set-up: " + describe_stop(*m, stop);
    return r;
  }
  r.setup_time = m->clock;
  const Breakdown at_run0 = m->breakdown();
  CycleClock clock(o.checksums);
  clock.restart(*m);

  Model model(lay);
  Reference ref(scene, lay);
  std::vector<Word> expected_print;  // what the model says the printer shows
  std::vector<int> print_cycle;      // the cycle each printed word belongs to
  const auto n = static_cast<std::size_t>(lay.disks);
  Work before_run = model.work();
  const auto view_of = [&] {
    State v;
    v.resize(n);
    for (std::size_t i = 0; i < n; ++i) v.x[i] = box(m->memory[xa + i]), v.y[i] = box(m->memory[ya + i]);
    return v;
  };
  if (o.on_cycle) o.on_cycle(CycleView{0, view_of(), nullptr});  // the lattice, as the set-up leaves it

  for (int c = 1; c <= cycles; ++c) {
    model.cycle();
    if (o.with_double) ref.cycle();
    stop = m->run({});
    if (stop.reason != StopReason::Breakpoint || stop.slot != cyc_end) {
      r.stopped = fmt::format("the machine stopped in cycle {}: {}", c, describe_stop(*m, stop));
      break;
    }
    CycleComparison cc;
    cc.cycle = c;
    auto check = [&](Word got, Word want, auto what) { check_word(cc, r.differing, got, want, what); };
    for (std::size_t i = 0; i < n; ++i) {
      check(m->memory[xa + i], model.x()[i], [i] { return fmt::format("x[{}]", i); });
      check(m->memory[ya + i], model.y()[i], [i] { return fmt::format("y[{}]", i); });
    }
    for (std::size_t z = 0; z < static_cast<std::size_t>(kZones); ++z) {
      check(m->memory[ha + z], model.hist()[z], [z] { return fmt::format("H[{}]", z); });
      check(m->memory[sa + z], model.sums()[z], [z] { return fmt::format("S[{}]", z); });
    }
    check(m->memory[xia], model.xi(), [] { return std::string("xi"); });
    check(m->memory[acca], model.accepted(), [] { return std::string("accepted"); });
    cc.e1 = m->memory[acca];
    cc.e2 = m->memory[sa];
    cc.e1_emulated = static_cast<double>(cc.e1);
    cc.e2_emulated = static_cast<double>(cc.e2);
    const State view = view_of();
    for (std::size_t i = 0; i < n; ++i) {
      if (o.with_double)
        cc.max_position_gap = std::max({cc.max_position_gap, gap(view.x[i], ref.x()[i]) * scene.metropolis.per_row,
                                        gap(view.y[i], ref.y()[i]) * scene.metropolis.per_row});
    }
    if (o.with_double) {
      cc.e1_double = static_cast<double>(ref.accepted());
      cc.e2_double = static_cast<double>(ref.sums()[0]);
    }
    clock.close(*m, 0, cc);
    cmp.cycles.push_back(cc);
    if (o.on_cycle) o.on_cycle(CycleView{c, view, nullptr});
    expected_print.push_back(model.accepted());
    print_cycle.push_back(c);
    if (lay.prints(c))
      for (Word s : model.sums()) expected_print.push_back(s), print_cycle.push_back(c);
    model.close_cycle();
    if (o.with_double) ref.close_cycle();
  }
  if (r.stopped.empty()) {
    m->clear_stops();
    stop = m->run({});
    if (stop.reason != StopReason::Halt) r.stopped = "the machine did not halt after the last cycle: " + describe_stop(*m, stop);
  }
  // Every printed word against the model's.
  if (r.stopped.empty()) {
    try {
      const std::vector<Word> got = printed_words(m->printer.output);
      if (got.size() != expected_print.size())
        r.stopped = fmt::format("the printout has {} words; the model printed {}", got.size(), expected_print.size());
      for (std::size_t k = 0; k < std::min(got.size(), expected_print.size()); ++k)
        check_word(cmp.cycles[static_cast<std::size_t>(print_cycle[k] - 1)], r.differing, got[k], expected_print[k],
                   [k] { return fmt::format("printed word {}", k); });
    } catch (const std::exception& e) {
      r.stopped = e.what();
    }
  }
  cmp.breakdown = m->breakdown();
  const std::vector<Section> sections = sections_of(program.image.symbols);
  cmp.sections = time_by_section(cmp.breakdown, sections);
  cmp.read_around_failures = m->read_around.failures();
  cmp.read_around_report = m->read_around.report(5);
  r.timed = cmp.breakdown - at_run0;  // every cycle with its printing, to the halt
  r.timed_sections = time_by_section(r.timed, sections);
  r.timed_cycles = static_cast<int>(cmp.cycles.size());
  r.timed_of = fmt::format("the mean of cycles 1-{}, their printing included", r.timed_cycles);

  const Work& w = model.work();
  const double per = r.timed_cycles > 0 ? 1.0 / r.timed_cycles : 0.0;
  const auto count = [&](const char* name, std::uint64_t v, const char* what) {
    r.counters.push_back({name, static_cast<double>(v) * per, what});
  };
  const auto runs = [&](const char* label) { return r.timed.slot_orders[program.slot(label)]; };
  count("scan steps", runs("a0"), "other disks looked at by the scan (the sentinel included)");
  count("near in x", runs("nearx"), "of those, inside the window in x (then tested in y)");
  count("trial moves", w.moves - before_run.moves, "trial moves (one a disk)");
  count("accepted", w.accepted - before_run.accepted, "moves that stand (no overlap)");
  count("window disks", w.window - before_run.window, "disks in the window |dx|, |dy| < K d0 + alpha of a trial position (given r^2)");
  count("zoned pairs", w.zoned - before_run.zoned, "pairs given a zone after an accepted move (r^2 and the zone's multiplication)");
  return r;
}

}  // namespace

const HistoricalProgram& metropolis_program() {
  static const MetropolisProgram p;
  return p;
}

}  // namespace maniac::sim
