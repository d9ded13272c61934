#include "sim/programs/neighbour_program.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "asm/assembler.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/files/atomic_file.hpp"
#include "emulator/files/text_lines.hpp"
#include "emulator/orders.hpp"
#include "emulator/profile.hpp"
#include "sim/fixed40.hpp"
#include "sim/geometry.hpp"
#include "sim/simulation.hpp"
#include "sim/scene_word.hpp"

namespace maniac::sim {

namespace {

constexpr Word kCount1 = Word{1} << 20;  // one word in a control word's count field

// The program's memory map and drum layout, from its own symbols
// (lib/neighbour_defs.mas): X, Y in memory; blocks of velocities and forces,
// then the candidate lists, on the drum.
struct NeighbourMap {
  std::uint32_t x0, y0, block, block_words, cand_words, cand_base, max_images;
};
const NeighbourMap& program_map() {
  static const NeighbourMap m = [] {
    const AssembledProgram p = assemble_program("neighbour.mas");
    return NeighbourMap{p.address("X0"),     p.address("Y0"),    p.address("BLOCK"),  p.address("BLOCKW"),
                        p.address("CANDW"), p.address("CBASE"), p.address("MAXIMG")};
  }();
  return m;
}

// One order as its 20 bits, and a word of two.
constexpr Order order(Op op, std::uint32_t address) { return {static_cast<std::uint8_t>(op), static_cast<std::uint16_t>(address)}; }
constexpr Word pair(Order left, Order right) { return make_word(left, right); }

[[noreturn]] void refuse(const Scene& s, const std::string& what, const std::string& expected) {
  throw InputError({s.file, 0, 0}, "the neighbour program does not do this: " + what, expected);
}

void check_scene(const Scene& s, const Geometry& g, std::size_t points) {
  const NeighbourMap& M = program_map();
  if (s.method != Method::Neighbour) refuse(s, "method = jacobian", "method = \"neighbour\"");
  if (points == 0 || points > 256 || points % M.block != 0)
    refuse(s, fmt::format("{} points", points), "at most 256 points, a multiple of 4");
  if (s.metric != Metric::Manhattan) refuse(s, "metric = euclidean", "metric = \"manhattan\"");
  if (s.ties != TieRule::Max) refuse(s, s.ties == TieRule::Index ? "ties = index" : "ties = euclidean", "ties = \"max\"");
  if (s.variant != ForceVariant::OneSided) refuse(s, "a symmetrised force", "variant = \"one-sided\"");
  if (s.alpha != 1.0) refuse(s, fmt::format("alpha = {}", s.alpha), "alpha = 1");
  if (s.neighbours != 8) refuse(s, fmt::format("{} neighbours", s.neighbours), "count = 8");
  if (s.candidates < 8 || s.candidates > static_cast<int>(3 * M.cand_words)) refuse(s, fmt::format("{} candidates", s.candidates), "8 to 51 candidates");
  if (s.refresh != Refresh::Never) refuse(s, "candidate refresh", "refresh = \"never\"");
  if (s.free_surface != FreeSurface::None) refuse(s, "free_surface = excluded", "free_surface = \"none\" (the program sums every point)");
  if (g.periodic_x || g.periodic_y) refuse(s, "periodic walls", "mirror, reflect or open walls");
  if (g.image_count > static_cast<int>(M.max_images)) refuse(s, "more than 9 images", "at most 4 mirror walls");
  // The keys are rounded to spacing * 2^-24: 9 places of a length, 3 of r^2,
  // as the program's orders say (ADD 2^8, RSH 9; ADD 2^2, RSH 3).
  const auto places = [](double quantum, int scale) {
    return static_cast<int>(std::lround(std::log2(quantum) + kFractionBits - scale));
  };
  if (places(g.length_quantum, 6) != 9 || places(g.area_quantum, 12) != 3)
    refuse(s, fmt::format("gas.spacing = {}", s.spacing), "spacing = 1 (the program's key rounding is fixed)");
}


}  // namespace

NeighbourImage assemble_neighbour() {
  NeighbourImage out{assemble_program("neighbour.mas")};
  const std::uint32_t x0 = out.address("X0");
  for (std::uint32_t w = 0; w < x0; ++w)
    if (out.image.present.test(w)) out.words_used = w + 1;
  // Reserved words (the buffers) are not in the image: blk is the last of them.
  out.words_used = std::max(out.words_used, out.symbol("blk") + out.symbol("BLOCKW"));
  return out;
}

std::uint32_t neighbour_drum_words(const Scene& scene) {
  const NeighbourMap& M = program_map();
  const Lattice lat = make_lattice(scene);
  return M.cand_base + static_cast<std::uint32_t>(lat.state.size()) * M.cand_words;
}

Tape neighbour_tape(const Scene& scene, int cycles, int dump_every) {
  return neighbour_tape(scene, assemble_neighbour(), cycles, dump_every);
}

Tape neighbour_tape(const Scene& scene, const NeighbourImage& program, int cycles, int dump_every) {
  return neighbour_tape(scene, program, Fixed40Model(scene), cycles, dump_every);
}

Tape neighbour_tape(const Scene& scene, const NeighbourImage& program, const Fixed40Model& model, int cycles, int dump_every) {
  const NeighbourMap& M = program_map();
  const Geometry g = make_geometry(scene);
  const std::size_t n = model.x().size();
  check_scene(scene, g, n);
  const auto sym = [&](const char* name) { return program.symbol(name) ; };
  std::vector<Word> tape;

  // The drum image: velocity and force blocks, then the candidate lists.
  std::vector<Word> drum(M.cand_base + n * M.cand_words, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t b = (i / M.block) * M.block_words, k = i % M.block;
    drum[b + k] = model.vx()[i];
    drum[b + M.block + k] = model.vy()[i];
  }
  const SiteLists& cands = model.candidates();
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < scene.candidates; ++c) {
      const std::int32_t site = cands.of(static_cast<int>(i))[c];
      if (site < 0) refuse(scene, "a point with fewer than the asked candidates", "more sites than candidates");
      const Word code = static_cast<Word>(g.point_of(site)) * 16 + g.image_of(site);
      const int shift = 24 - 12 * (c % 3);
      drum[M.cand_base + i * M.cand_words + static_cast<std::size_t>(c / 3)] |= code << shift;
    }
  }
  for (std::size_t at = 0; at < drum.size(); at += 512) {
    const std::size_t len = std::min<std::size_t>(512, drum.size() - at);
    append_loader_block(tape, M.x0, std::vector<Word>(drum.begin() + static_cast<std::ptrdiff_t>(at), drum.begin() + static_cast<std::ptrdiff_t>(at + len)),
                 static_cast<Word>(len) * kCount1 + static_cast<Word>(at));
  }

  // The constants.
  const bool leapfrog = scene.integrator == Integrator::Leapfrog;
  const double h = leapfrog ? 0.5 * scene.dt : scene.dt;
  append_loader_block(tape, sym("npts"), {static_cast<Word>(n)});
  append_loader_block(tape, sym("ncand"), {static_cast<Word>(scene.candidates)});
  append_loader_block(tape, sym("axis"), {scene_word(scene, scene.axis(), 6, "the axis", "the neighbour program")});
  append_loader_block(tape, sym("a12"), {scene_word(scene, scene.a, 12, "force.a", "the neighbour program")});
  auto backstop = [](WallModel m) { return m == WallModel::Mirror || m == WallModel::Reflect; };
  auto wall = [&](WallModel m, double at, std::vector<Word>& out) {
    out.push_back(backstop(m) ? 0 : -1);
    out.push_back(scene_word(scene, at, 6, "a wall", "the neighbour program"));
    out.push_back(scene_word(scene, 2 * at, 6, "a wall", "the neighbour program"));
  };
  std::vector<Word> hdr = {
      static_cast<Word>(cycles < 0 ? scene.cycles : cycles),
      static_cast<Word>(std::max(dump_every, 0)),
      leapfrog ? 0 : -1,
      scene_word(scene, h / scene.mass, 0, "the kick h/m", "the neighbour program"),
      scene_word(scene, scene.dt, 1, "time.dt", "the neighbour program"),
      scene_word(scene, h * scene.gravity_x, 5, "the gravity kick", "the neighbour program"),
      scene_word(scene, h * scene.gravity_y, 5, "the gravity kick", "the neighbour program"),
      scene_word(scene, 0.5 * scene.mass, 0, "gas.mass / 2", "the neighbour program"),
      static_cast<Word>(n / M.block),
  };
  wall(scene.walls.left, scene.left, hdr);
  wall(scene.walls.right, scene.right, hdr);
  wall(scene.walls.bottom, scene.bottom, hdr);
  wall(scene.walls.top, scene.top, hdr);
  append_loader_block(tape, sym("ncyc"), hdr);

  // The image tables: per image, the two orders that make a site's coordinate.
  std::vector<Word> txw, tyw;
  const auto offset_word = [&](double offset, double low, double high, const char* low_name, const char* high_name) {
    if (offset == 2 * low) return sym(low_name);
    if (offset == 2 * high) return sym(high_name);
    throw std::logic_error("an image offset that is no wall's");
  };
  for (const Image& im : g.images) {
    txw.push_back(im.mirror_x ? pair(order(Op::Load, offset_word(im.offset_x, scene.left, scene.right, "wl2", "wr2")), order(Op::Sub, M.x0))
                              : pair(order(Op::Load, sym("zero")), order(Op::Add, M.x0)));
    tyw.push_back(im.mirror_y ? pair(order(Op::Load, offset_word(im.offset_y, scene.bottom, scene.top, "wb2", "wt2")), order(Op::Sub, M.y0))
                              : pair(order(Op::Load, sym("zero")), order(Op::Add, M.y0)));
  }
  append_loader_block(tape, sym("txw"), txw);
  append_loader_block(tape, sym("tyw"), tyw);

  // The positions last.
  append_loader_block(tape, M.x0, model.x());
  append_loader_block(tape, M.y0, model.y());
  tape.push_back(-1);
  tape.push_back(-1);
  Tape t;
  t.words = std::move(tape);
  return t;
}

NeighbourPrintout parse_neighbour_printout(const std::string& text) {
  NeighbourPrintout p;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  auto word = [&](const std::string& s) {
    Word w = 0;
    if (!parse_octal_word(s, w)) throw std::runtime_error(fmt::format("printout line {}: '{}' is not 14 octal digits", lineno, s));
    return w;
  };
  bool in_dump = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::istringstream f(line);
    std::string a, b, c;
    f >> a >> b >> c;
    if (a == "E") {
      p.e1.push_back(word(b));
      p.e2.push_back(word(c));
      in_dump = false;
    } else if (a == "P") {
      p.dump_x.emplace_back();
      p.dump_y.emplace_back();
      in_dump = true;
    } else if (in_dump && !a.empty() && !b.empty()) {
      p.dump_x.back().push_back(word(a));
      p.dump_y.back().push_back(word(b));
    } else {
      throw std::runtime_error(fmt::format("printout line {}: cannot read '{}'", lineno, line));
    }
  }
  return p;
}

std::vector<Record> neighbour_records(const NeighbourPrintout& p, const Scene& scene) {
  std::vector<Record> out;
  for (std::size_t c = 0; c < p.e1.size() && c < p.e2.size(); ++c) {
    Record r;
    r.cycle = static_cast<int>(c);
    r.time = static_cast<double>(c) * scene.dt;
    r.e1 = std::ldexp(to_fraction(p.e1[c]), scale40::kEnergy);
    r.e2 = std::ldexp(to_fraction(p.e2[c]), scale40::kEnergy);
    out.push_back(r);
  }
  return out;
}

Profile neighbour_profile(const std::string& name, const Scene& scene, std::string* note) {
  return program_profile(name, neighbour_drum_words(scene), note);
}

ProgramComparison compare_neighbour(const Scene& scene, const std::string& profile, int cycles) {
  return compare_neighbour(scene, profile, cycles, nullptr);
}

ProgramComparison compare_neighbour(const Scene& scene_in, const std::string& profile_name, int cycles, NeighbourExtras* extras,
                                    bool with_double) {
  const NeighbourMap& M = program_map();
  Scene scene = scene_in;
  if (cycles < 0) cycles = scene.cycles;
  NeighbourExtras local;
  NeighbourExtras& ex = extras ? *extras : local;
  const NeighbourImage program = assemble_neighbour();
  // The models beside the machine are read for their words, E1, E2 and
  // positions only: no diagnostic of the scene's is measured on them.
  Scene fixed = scene;
  fixed.precision = Precision::Fixed40;
  fixed.record.clear();
  Fixed40Model model(fixed);
  const Tape tape = neighbour_tape(scene, program, model, cycles, 0);  // before the model's first step
  Scene dbl = fixed;
  dbl.precision = Precision::Double;
  std::unique_ptr<Simulation> reference = with_double ? make_simulation(dbl) : nullptr;
  const Profile profile = neighbour_profile(profile_name, scene, &ex.profile_note);

  ProgramComparison out;
  out.program = "neighbour";
  out.scene = scene.name;
  out.profile = profile.name;
  out.reported_minutes_per_cycle = 3.0;
  out.williams_words = program.words_used + 512;
  out.drum_words = neighbour_drum_words(scene);

  const std::unique_ptr<Machine> machine = program_machine(program, profile, tape);
  Machine& m = *machine;
  m.stop_at(program.slot("cycle_end"));
  const std::uint32_t e1_at = program.symbol("e1"), e2_at = program.symbol("e2"), cyc_at = program.symbol("cyc"),
                      ipt_at = program.symbol("ipt");

  const std::size_t n = model.x().size();
  Breakdown at_cycle0{};
  CycleClock clock(ex.checksums);
  const std::vector<Section> sections = sections_of(program.image.symbols);

  for (int c = 0; c <= cycles; ++c) {
    if (c > 0 && !step_models(model, reference.get(), ex.stopped)) break;
    const Stop stop = m.run({});
    if (stop.reason != StopReason::Breakpoint) {
        ex.stopped = fmt::format("the machine stopped in cycle {} (point {}): {}", m.memory[cyc_at],
                               m.memory[ipt_at], describe_stop(m, stop));
      break;
    }
    CycleComparison cc;
    cc.cycle = c;
    const State fs = model.state();
    const auto check = [&](Word got, Word want, const auto& what) { check_word(cc, ex.differing, got, want, what); };
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t b = (i / M.block) * M.block_words, k = i % M.block;
      Word fx = 0, fy = 0;
      from_scaled(fs.fx[i], scale40::kForce, fx);
      from_scaled(fs.fy[i], scale40::kForce, fy);
      check(m.memory[M.x0 + i], model.x()[i], [&] { return fmt::format("x[{}]", i); });
      check(m.memory[M.y0 + i], model.y()[i], [&] { return fmt::format("y[{}]", i); });
      check(m.drum.words[b + k], model.vx()[i], [&] { return fmt::format("vx[{}]", i); });
      check(m.drum.words[b + M.block + k], model.vy()[i], [&] { return fmt::format("vy[{}]", i); });
      check(m.drum.words[b + 2 * M.block + k], fx, [&] { return fmt::format("fx[{}]", i); });
      check(m.drum.words[b + 3 * M.block + k], fy, [&] { return fmt::format("fy[{}]", i); });
    }
    check(m.memory[e1_at], model.e1_word(), [] { return std::string("E1"); });
    check(m.memory[e2_at], model.e2_word(), [] { return std::string("E2"); });
    cc.e1 = m.memory[e1_at];
    cc.e2 = m.memory[e2_at];
    cc.e1_emulated = std::ldexp(to_fraction(cc.e1), scale40::kEnergy);
    cc.e2_emulated = std::ldexp(to_fraction(cc.e2), scale40::kEnergy);
    if (reference) {
      const Record r = reference->record();
      cc.e1_double = r.e1;
      cc.e2_double = r.e2;
      const State ds = reference->state();
      for (std::size_t i = 0; i < n; ++i) {
        const double x = std::ldexp(to_fraction(m.memory[M.x0 + i]), scale40::kPosition);
        const double y = std::ldexp(to_fraction(m.memory[M.y0 + i]), scale40::kPosition);
        cc.max_position_gap = std::max({cc.max_position_gap, std::fabs(x - ds.x[i]), std::fabs(y - ds.y[i])});
      }
    }
    clock.close(m, out.drum_words, cc);
    out.cycles.push_back(cc);
    if (ex.on_cycle) {
      State ms;
      ms.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t b = (i / M.block) * M.block_words, k = i % M.block;
        ms.x[i] = std::ldexp(to_fraction(m.memory[M.x0 + i]), scale40::kPosition);
        ms.y[i] = std::ldexp(to_fraction(m.memory[M.y0 + i]), scale40::kPosition);
        ms.vx[i] = std::ldexp(to_fraction(m.drum.words[b + k]), scale40::kVelocity);
        ms.vy[i] = std::ldexp(to_fraction(m.drum.words[b + M.block + k]), scale40::kVelocity);
      }
      ex.on_cycle(c, ms, model.chosen());
    }
    if (c == 0) {
      at_cycle0 = m.breakdown();
      ex.load_time = m.clock;
    } else {
      ex.cycles_run = c;
    }
  }
  const Breakdown final_breakdown = m.breakdown();
  ex.cycles_breakdown = final_breakdown - at_cycle0;
  ex.cycles_sections = time_by_section(ex.cycles_breakdown, sections);
  const auto runs = [&](const char* label) { return ex.cycles_breakdown.slot_orders[program.slot(label)]; };
  ex.candidates = runs("cand");
  ex.tie_keys = runs("cd_in");
  ex.moves = runs("c_move");
  ex.forces = runs("force");
  ex.newton_steps = runs("f_rt");
  // Let the program finish (the final dump) when every cycle ran.
  if (ex.stopped.empty()) {
    m.clear_stops();
    const Stop stop = m.run({});
    if (stop.reason != StopReason::Halt) ex.stopped = "the machine did not halt after the last cycle: " + describe_stop(m, stop);
  }
  out.breakdown = m.breakdown();
  out.sections = time_by_section(out.breakdown, sections);
  out.read_around_failures = m.read_around.failures();
  out.read_around_report = m.read_around.report(5);
  try {
    ex.printout = parse_neighbour_printout(m.printer.output);
  } catch (const std::exception& e) {
    if (ex.stopped.empty()) ex.stopped = e.what();
  }
  return out;
}

}  // namespace maniac::sim

namespace maniac::sim {

namespace {

class NeighbourProgram final : public HistoricalProgram {
 public:
  const ProgramInfo& info() const override {
    static const ProgramInfo i{"neighbour", "neighbour method, straightforward", "neighbour.mas", Method::Neighbour, 3.0,
                               "LA-1557 (Ulam and Pasta 1953)", {"problem1", "problem2"}, 1.0, "",
                               {"the neighbour program's points on the emulated machine", "the points", ""}};
    return i;
  }
  void check(const Scene& scene) const override {
    const Geometry g = make_geometry(scene);
    check_scene(scene, g, make_lattice(scene).state.size());
  }
  Tape tape(const Scene& scene, int cycles, int dump_every) const override { return neighbour_tape(scene, cycles, dump_every); }
  void run_models(const Scene& scene, int cycles, bool with_double) const override {
    Scene fixed = scene;
    fixed.precision = Precision::Fixed40;
    fixed.record.clear();
    Fixed40Model model(fixed);
    Scene dbl = fixed;
    dbl.precision = Precision::Double;
    std::unique_ptr<Simulation> reference = with_double ? make_simulation(dbl) : nullptr;
    std::string stopped;
    for (int c = 1; c <= (cycles < 0 ? scene.cycles : cycles); ++c) {
      if (!step_models(model, reference.get(), stopped)) break;
      if (reference) (void)reference->record();
    }
  }
  ProgramRun run(const Scene& scene, const std::string& profile, const RunOptions& o) const override {
    ProgramRun r;
    NeighbourExtras ex;
    ex.checksums = o.checksums;
    if (o.on_cycle)
      ex.on_cycle = [&](int c, const State& machine, const SiteLists& chosen) { o.on_cycle(CycleView{c, machine, &chosen}); };
    r.comparison = compare_neighbour(scene, profile, o.cycles, &ex, o.with_double);
    r.timed = ex.cycles_breakdown;
    r.timed_sections = ex.cycles_sections;
    r.timed_cycles = ex.cycles_run;
    r.timed_of = fmt::format("the mean of cycles 1-{}", ex.cycles_run);
    r.setup_time = ex.load_time;
    r.note = ex.profile_note;
    r.stopped = ex.stopped;
    r.differing = ex.differing;
    const double per = ex.cycles_run > 0 ? 1.0 / ex.cycles_run : 0.0;
    const auto count = [&](const char* name, std::uint64_t v, const char* what) {
      r.counters.push_back({name, static_cast<double>(v) * per, what});
    };
    count("candidates", ex.candidates, "candidates looked at");
    count("tie keys", ex.tie_keys, "candidates given their tie keys (could enter the eight)");
    count("moves", ex.moves, "moves of an entry of the sorted eight");
    count("forces", ex.forces, "pair forces");
    count("newton steps", ex.newton_steps, "Newton steps of the square roots");
    return r;
  }
};

}  // namespace

const HistoricalProgram& neighbour_program() {
  static const NeighbourProgram p;
  return p;
}

}  // namespace maniac::sim
