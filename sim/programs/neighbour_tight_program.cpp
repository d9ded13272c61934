// The tight neighbour program on the emulator beside its 40-bit twin
// (tight40) and the double reference: its tape, its run, its counts.
#include "sim/programs/neighbour_tight_program.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "emulator/files/input_error.hpp"
#include "emulator/orders.hpp"
#include "emulator/run_report.hpp"
#include "sim/geometry.hpp"
#include "sim/neighbours.hpp"
#include "sim/programs/neighbour_program.hpp"
#include "sim/programs/tight40.hpp"
#include "sim/simulation.hpp"

namespace maniac::sim {

namespace {

// The program's memory map and drum layout, from its own symbols (lib/tight_defs.mas).
struct TightMap {
  std::uint32_t xy, chunk, list_words, fill_words, velocity_words;
};
const TightMap& program_map() {
  static const TightMap m = [] {
    const AssembledProgram p = assemble_program("neighbour_tight.mas");
    const std::uint32_t chunk = p.address("NCH"), chunk_words = p.address("CHW");
    return TightMap{p.address("XY"), chunk, p.address("LISTW"), p.address("FILLW"), 256 / chunk * chunk_words};
  }();
  return m;
}
constexpr int kCandidates = 50;  // 8 filled, then 14 words of 3
constexpr Word kCount1 = Word{1} << 20;

// One order as its 20 bits, laid out by the order table.
constexpr Word order(Op op, std::uint32_t address) {
  return join_order({static_cast<std::uint8_t>(op), static_cast<std::uint16_t>(address)});
}

[[noreturn]] void refuse(const Scene& s, const std::string& what, const std::string& expected) {
  throw InputError({s.file, 0, 0}, "the tight neighbour program does not do this: " + what, expected);
}

void check_scene(const Scene& s, std::size_t points) {
  if (s.method != Method::Neighbour) refuse(s, "method = jacobian", "method = \"neighbour\"");
  if (points == 0 || points > 256 || points % program_map().chunk != 0)
    refuse(s, fmt::format("{} points", points), "at most 256 points, a multiple of 8");
  if (s.metric != Metric::Manhattan) refuse(s, "metric = euclidean", "metric = \"manhattan\"");
  if (s.variant != ForceVariant::OneSided) refuse(s, "a symmetrised force", "variant = \"one-sided\"");
  if (s.alpha != 1.0) refuse(s, fmt::format("alpha = {} (the force a dx / r^2 needs alpha = 1)", s.alpha), "alpha = 1");
  if (s.neighbours != 8) refuse(s, fmt::format("{} neighbours", s.neighbours), "count = 8");
  if (s.candidates != kCandidates) refuse(s, fmt::format("{} candidates", s.candidates), "candidates = 50");
  if (s.refresh != Refresh::Never) refuse(s, "candidate refresh", "refresh = \"never\"");
  if (s.free_surface != FreeSurface::None) refuse(s, "free_surface = excluded", "free_surface = \"none\" (the program sums every point)");
  if (s.integrator != Integrator::Leapfrog) refuse(s, "integrator = \"euler\"", "integrator = \"leapfrog\"");
  const Geometry g = make_geometry(s);
  if (std::lround(std::log2(g.length_quantum) + kFractionBits - 6) != 9)
    refuse(s, fmt::format("gas.spacing = {}", s.spacing), "spacing = 1 (the program rounds its keys by RSH 9, LSH 9)");
  const auto backstop = [](WallModel m) { return m == WallModel::Mirror || m == WallModel::Reflect; };
  if (!backstop(s.walls.left) || !backstop(s.walls.right) || !backstop(s.walls.bottom) || !backstop(s.walls.top))
    refuse(s, "an open or periodic wall", "all four walls \"mirror\" or \"reflect\"");
}

struct Built {
  std::vector<Word> drum;
  Word first_control = 0;
  Word dump_control = 0, drift_control = 0, overlay_control = 0;
  TightLayout layout;
};

// The drum image: velocities, then each point's block (its list of
// addresses, the sentinel, the orders that make its image coordinates).
Built build(const Scene& scene, const AssembledProgram& program, const Tight40Model& model) {
  const std::size_t n = model.points();
  check_scene(scene, n);
  const std::uint32_t cb = program.address("cb"), img = program.address("cbimg");
  const std::uint32_t back = program.address("img_back");
  if (program.slot("img_back") % 2 != 0) throw std::logic_error("img_back must be a left order");
  Built b;
  b.layout.program_words = cb;
  b.layout.buffer_words = program_map().xy - cb;
  b.drum.assign(program_map().velocity_words, 0);
  for (std::size_t i = 0; i < n; ++i) {
    b.drum[2 * i] = model.initial_vx()[i];
    b.drum[2 * i + 1] = model.initial_vy()[i];
  }
  std::vector<std::vector<Word>> blocks(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& list = model.list(static_cast<int>(i));
    if (list.size() != static_cast<std::size_t>(kCandidates)) refuse(scene, "a point with fewer than 50 candidates", "more sites than candidates");
    std::vector<Word>& w = blocks[i];
    w.assign(program_map().list_words + 1, 0);
    for (std::size_t c = 0; c < list.size(); ++c) {
      const TightSite& t = list[c];
      const Word address = t.image_entry < 0 ? program_map().xy + 2 * static_cast<Word>(t.point) : img + 2 * static_cast<Word>(t.image_entry);
      const std::size_t word = c < 8 ? c / 3 : program_map().fill_words + (c - 8) / 3;
      const std::size_t field = c < 8 ? c % 3 : (c - 8) % 3;
      w[word] |= address << (12 * field);
    }
    // Five or six orders an entry, packed: entry j's coordinates (at img +
    // 2j, 2j + 1) then only overwrite words whose orders are done (its x
    // store is order 5j + 1 or later, in word 2j or later; its y store order
    // 5j + 4 or later, in word 2j + 2 or later).
    std::vector<Word> orders;
    const auto& images = model.images(static_cast<int>(i));
    for (std::size_t j = 0; j < images.size(); ++j) {
      const TightImage& e = images[j];
      const auto px = static_cast<std::uint32_t>(program_map().xy + 2 * e.point);
      const std::uint32_t at = img + 2 * static_cast<std::uint32_t>(j);
      std::vector<Word> o;
      if (e.mirror_x) o = {order(Op::Load, program.address(e.right ? "wr2" : "wl2")), order(Op::Sub, px)};
      else o = {order(Op::Load, px)};
      o.push_back(order(Op::Store, at));
      if (e.mirror_y) o.insert(o.end(), {order(Op::Load, program.address(e.top ? "wt2" : "wb2")), order(Op::Sub, px + 1)});
      else o.push_back(order(Op::Load, px + 1));
      o.push_back(order(Op::Store, at + 1));
      orders.insert(orders.end(), o.begin(), o.end());
    }
    orders.push_back(order(Op::JumpLeft, back));
    if (orders.size() % 2) orders.push_back(order(Op::ShiftLeft, 0));
    for (std::size_t k = 0; k < orders.size(); k += 2) w.push_back((orders[k] << 20) | orders[k + 1]);
    b.layout.largest_block = std::max(b.layout.largest_block, w.size());
    b.layout.most_images = std::max(b.layout.most_images, images.size());
  }
  if (b.layout.largest_block > b.layout.buffer_words)
    refuse(scene, fmt::format("a point whose list and image orders take {} words", b.layout.largest_block),
           fmt::format("at most {} (the program's point buffer)", b.layout.buffer_words));
  std::vector<Word> control(n);
  std::size_t at = program_map().velocity_words;
  for (std::size_t i = 0; i < n; ++i) {
    control[i] = static_cast<Word>(blocks[i].size()) * kCount1 + static_cast<Word>(at);
    at += blocks[i].size();
  }
  for (std::size_t i = 0; i < n; ++i) {
    blocks[i][program_map().list_words] = -control[(i + 1) % n];
    b.drum.insert(b.drum.end(), blocks[i].begin(), blocks[i].end());
  }
  b.first_control = control[0];
  // The drift's and the dump's orders (assembled in the buffer, written
  // here by the loader; the drift is read back at every cycle's start, the
  // dump at the end).
  const std::uint32_t drift = program.address("ph1"), dump = program.address("dump"), dump_end = program.address("dump_end");
  const auto at_drum = static_cast<Word>(b.drum.size());
  b.overlay_control = static_cast<Word>(dump_end - drift) * kCount1 + at_drum;
  b.drift_control = static_cast<Word>(dump - drift) * kCount1 + at_drum;
  b.dump_control = static_cast<Word>(dump_end - dump) * kCount1 + at_drum + static_cast<Word>(dump - drift);
  b.drum.resize(b.drum.size() + (dump_end - drift), 0);
  b.layout.drum_words = b.drum.size();
  return b;
}


Tape make_tape(const Scene& scene, const AssembledProgram& program, const Tight40Model& model, int cycles) {
  const Built b = build(scene, program, model);
  std::vector<Word> tape;
  for (std::size_t at = 0; at < b.drum.size(); at += 512) {
    const std::size_t len = std::min<std::size_t>(512, b.drum.size() - at);
    append_loader_block(tape, program_map().xy, std::vector<Word>(b.drum.begin() + static_cast<std::ptrdiff_t>(at), b.drum.begin() + static_cast<std::ptrdiff_t>(at + len)),
                 static_cast<Word>(len) * kCount1 + static_cast<Word>(at));
  }
  const std::size_t n = model.points();
  // The header, word by word at its symbol.
  const std::uint32_t hdr0 = program.address("hdr");
  std::vector<Word> hdr(program.address("hdr_end") - hdr0, 0);
  std::vector<bool> set(hdr.size(), false);
  const auto put = [&](const char* name, Word w) {
    const std::uint32_t at = program.address(name) - hdr0;
    if (at >= hdr.size()) throw std::logic_error(std::string("the tight program's header has no word ") + name);
    hdr[at] = w;
    set[at] = true;
  };
  put("ncyc", static_cast<Word>(cycles < 0 ? scene.cycles : cycles));
  put("gx", model.gravity_x());
  put("gy", model.gravity_y());
  put("halfm", model.half_mass());
  put("a24", model.a());
  put("a24u", model.a() + 1);
  put("nchunk", static_cast<Word>(n / program_map().chunk));
  put("npts1", static_cast<Word>(n - 1));
  put("kdel", model.tie());
  put("ncw", -b.first_control);
  put("kdcw", b.dump_control);
  put("kdrcw", b.drift_control);
  put("kovw", b.overlay_control);
  const char* walls[] = {"wl", "wl2", "wr", "wr2", "wb", "wb2", "wt", "wt2"};
  for (int k = 0; k < 8; ++k) put(walls[k], model.wall(k));
  if (std::find(set.begin(), set.end(), false) != set.end()) throw std::logic_error("a word of the tight program's header is not on the tape");
  append_loader_block(tape, program.address("hdr"), hdr);
  append_loader_block(tape, program.address("kdt"), {static_cast<Word>(model.drift_shift()), static_cast<Word>(model.kick_shift())});
  std::vector<Word> xy;
  for (std::size_t i = 0; i < n; ++i) xy.insert(xy.end(), {model.x()[i], model.y()[i]});
  append_loader_block(tape, program_map().xy, xy);
  tape.push_back(-1);
  tape.push_back(-1);
  Tape t;
  t.words = std::move(tape);
  return t;
}

double scaled(Word w, int scale) { return std::ldexp(to_fraction(w), scale); }

class NeighbourTightProgram final : public HistoricalProgram {
 public:
  const ProgramInfo& info() const override {
    static const ProgramInfo i{"neighbour-tight", "neighbour method, tight", "neighbour_tight.mas", Method::Neighbour, 3.0,
                               "LA-1557 (Ulam and Pasta 1953)", {"problem1", "problem2"},
                               0.16,  // about 0.39 million orders a cycle against 2.4
                               "ties between equal |dx| + |dy| (rounded to 2^-24 spacings) go to the earlier candidate of the "
                               "point's cycle-0 list, where the double reference breaks them by the present geometry; points "
                               "closer than a/64 feel the force at a/64 (docs/programs.md)",
                               {"the tight neighbour program's points on the emulated machine", "the points", ""}};
    return i;
  }
  void check(const Scene& scene) const override { tight_layout(scene, assemble_tight()); }
  Tape tape(const Scene& scene, int cycles, int dump_every) const override {
    if (dump_every > 0) refuse(scene, "positions every K cycles (--dump-every)", "the positions at the end only");
    return tight_tape(scene, assemble_tight(), cycles);
  }
  ProgramRun run(const Scene& scene, const std::string& profile, const RunOptions& o) const override;
  void run_models(const Scene& scene, int cycles, bool with_double) const override {
    Tight40Model model(scene);
    Scene dbl = scene;
    dbl.precision = Precision::Double;
    dbl.record.clear();
    std::unique_ptr<Simulation> reference = with_double ? make_simulation(dbl) : nullptr;
    std::string stopped;
    for (int c = 1; c <= (cycles < 0 ? scene.cycles : cycles); ++c) {
      if (!step_models(model, reference.get(), stopped)) break;
      if (reference) (void)reference->record();
    }
  }
};

ProgramRun NeighbourTightProgram::run(const Scene& scene, const std::string& profile_name, const RunOptions& o) const {
  const int cycles = o.cycles < 0 ? scene.cycles : o.cycles;
  const AssembledProgram program = assemble_tight();
  Tight40Model model(scene);
  const Built built = build(scene, program, model);
  ProgramRun r;
  ProgramComparison& out = r.comparison;
  out.program = info().name;
  out.scene = scene.name;
  out.reported_minutes_per_cycle = info().reported_minutes;
  out.williams_words = 1024;  // the buffer runs to word 511, X and Y fill the rest
  out.drum_words = built.layout.drum_words;
  auto m = program_machine(program, program_profile(profile_name, out.drum_words, &r.note), make_tape(scene, program, model, cycles));
  out.profile = m->profile().name;
  m->stop_at(program.slot("cycle_end"));
  // The drift runs in the point buffer (an overlay), so its share is taken
  // between the cycle's end and ph2, not from the sections.
  m->stop_at(program.slot("ph2"));
  Breakdown at_end{};
  Nanoseconds drift_time = 0;
  std::uint64_t drift_orders = 0;
  const std::uint32_t e1_at = program.address("e1"), e2_at = program.address("e2"), cyc_at = program.address("cyc"),
                      ipt_at = program.address("ipt");
  Scene dbl = scene;
  dbl.precision = Precision::Double;
  dbl.record.clear();  // read for E1, E2 and positions only
  std::unique_ptr<Simulation> reference = o.with_double ? make_simulation(dbl) : nullptr;
  const std::size_t n = model.points();
  const std::vector<Section> sections = sections_of(program.image.symbols);
  CycleClock clock(o.checksums);
  Breakdown at_cycle0{};
  for (int c = 0; c <= cycles; ++c) {
    if (c > 0 && !step_models(model, reference.get(), r.stopped)) break;
    Stop stop = m->run({});
    while (stop.reason == StopReason::Breakpoint && m->control == program.slot("ph2")) {
      if (c > 0) {
        const Breakdown d = m->breakdown() - at_end;
        drift_time += d.total();
        for (std::uint64_t k : d.class_orders) drift_orders += k;
      }
      stop = m->run({});
    }
    if (stop.reason != StopReason::Breakpoint) {
      r.stopped = fmt::format("the machine stopped in cycle {} (point {}): {}", m->memory[cyc_at], m->memory[ipt_at], describe_stop(*m, stop));
      break;
    }
    CycleComparison cc;
    cc.cycle = c;
    for (std::size_t i = 0; i < n; ++i) {
      check_word(cc, r.differing, m->memory[program_map().xy + 2 * i], model.x()[i], [i] { return fmt::format("x[{}]", i); });
      check_word(cc, r.differing, m->memory[program_map().xy + 2 * i + 1], model.y()[i], [i] { return fmt::format("y[{}]", i); });
      check_word(cc, r.differing, m->drum.words[2 * i], model.vx()[i], [i] { return fmt::format("vx[{}]", i); });
      check_word(cc, r.differing, m->drum.words[2 * i + 1], model.vy()[i], [i] { return fmt::format("vy[{}]", i); });
    }
    check_word(cc, r.differing, m->memory[e1_at], model.e1_word(), [] { return std::string("E1"); });
    check_word(cc, r.differing, m->memory[e2_at], model.e2_word(), [] { return std::string("E2"); });
    cc.e1 = m->memory[e1_at];
    cc.e2 = m->memory[e2_at];
    cc.e1_emulated = scaled(cc.e1, tight40::kEnergy);
    cc.e2_emulated = scaled(cc.e2, tight40::kEnergy);
    State ms;
    ms.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      ms.x[i] = scaled(m->memory[program_map().xy + 2 * i], tight40::kPosition);
      ms.y[i] = scaled(m->memory[program_map().xy + 2 * i + 1], tight40::kPosition);
      ms.vx[i] = scaled(m->drum.words[2 * i], tight40::kVelocity);
      ms.vy[i] = scaled(m->drum.words[2 * i + 1], tight40::kVelocity);
    }
    if (reference) {
      const Record rec = reference->record();
      cc.e1_double = rec.e1;
      cc.e2_double = rec.e2;
      const State ds = reference->state();
      for (std::size_t i = 0; i < n; ++i)
        cc.max_position_gap = std::max({cc.max_position_gap, std::fabs(ms.x[i] - ds.x[i]), std::fabs(ms.y[i] - ds.y[i])});
    }
    clock.close(*m, out.drum_words, cc);
    at_end = m->breakdown();
    out.cycles.push_back(cc);
    if (o.on_cycle) o.on_cycle(CycleView{c, ms, &model.chosen()});
    if (c == 0) {
      at_cycle0 = m->breakdown();
      r.setup_time = m->clock;
    } else {
      r.timed_cycles = c;
    }
  }
  r.timed = m->breakdown() - at_cycle0;
  r.timed_sections = time_by_section(r.timed, sections);
  r.timed_of = fmt::format("the mean of cycles 1-{}", r.timed_cycles);
  const double per = r.timed_cycles > 0 ? 1.0 / r.timed_cycles : 0.0;
  const auto runs = [&](const char* label) { return static_cast<double>(r.timed.slot_orders[program.slot(label)]) * per; };
  r.counters.push_back({"candidates", 8 * runs("lw_end") + runs("ox1") + runs("ox2") + runs("ox3"), "candidates looked at"});
  r.counters.push_back({"replacements", runs("acc"), "candidates nearer than the largest of the eight (each replaces it)"});
  r.counters.push_back({"forces", 8 * runs("lw_end"), "pair forces"});
  r.counters.push_back({"list words", runs("lw"), "list words read by the loop (the sentinel included)"});
  r.counters.push_back({"drift orders", static_cast<double>(drift_orders) * per, "orders of the drift and the walls (in the buffer section)"});
  r.counters.push_back({"drift seconds", static_cast<double>(drift_time) * 1e-9 * per, "machine time of the drift and the walls, its drum transfers included"});
  if (r.stopped.empty()) {
    m->clear_stops();
    const Stop stop = m->run({});
    if (stop.reason != StopReason::Halt) r.stopped = "the machine did not halt after the last cycle: " + describe_stop(*m, stop);
  }
  out.breakdown = m->breakdown();
  out.sections = time_by_section(out.breakdown, sections);
  out.read_around_failures = m->read_around.failures();
  out.read_around_report = m->read_around.report(5);
  if (r.stopped.empty()) {
    try {
      const NeighbourPrintout p = parse_neighbour_printout(m->printer.output);
      if (p.e1.size() != out.cycles.size()) r.stopped = fmt::format("the printout has {} energy lines for {} cycles", p.e1.size(), out.cycles.size());
      for (std::size_t c = 0; c < p.e1.size() && c < out.cycles.size() && r.stopped.empty(); ++c)
        if (p.e1[c] != out.cycles[c].e1 || p.e2[c] != out.cycles[c].e2) r.stopped = fmt::format("the printout's E at cycle {} is not E's word", c);
      if (r.stopped.empty() && (p.dump_x.size() != 1 || p.dump_x[0].size() != n)) r.stopped = "the final dump is not one of every point";
      for (std::size_t i = 0; r.stopped.empty() && i < n; ++i)
        if (p.dump_x[0][i] != model.x()[i] || p.dump_y[0][i] != model.y()[i]) r.stopped = fmt::format("the dump's point {} is not the model's", i);
    } catch (const std::exception& e) {
      r.stopped = e.what();
    }
  }
  return r;
}

}  // namespace

AssembledProgram assemble_tight() { return assemble_program("neighbour_tight.mas"); }

TightLayout tight_layout(const Scene& scene, const AssembledProgram& program) {
  check_scene(scene, make_lattice(scene).state.size());
  const Tight40Model model(scene);
  return build(scene, program, model).layout;
}

Tape tight_tape(const Scene& scene, const AssembledProgram& program, int cycles) {
  check_scene(scene, make_lattice(scene).state.size());
  const Tight40Model model(scene);
  return make_tape(scene, program, model, cycles);
}

const HistoricalProgram& neighbour_tight_program() {
  static const NeighbourTightProgram p;
  return p;
}

}  // namespace maniac::sim
