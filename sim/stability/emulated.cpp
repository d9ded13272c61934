#include "sim/stability/emulated.hpp"

#include <cstdlib>
#include <stdexcept>

#include "emulator/run_report.hpp"
#include "sim/programs/neighbour_program.hpp"

namespace maniac::sim::stability {

namespace {

constexpr int kBlock = 4;  // points a drum block (lib/neighbour_defs.mas)
constexpr std::uint32_t kEnergyOrders = 6;  // p2_end: E1 = m/2 sum, E2 likewise

// The printout line by line, as far as it reads: a run hit by bit errors may
// print garbage after good lines, and the good lines are still its result.
void read_printout(const std::string& text, EmulatedRun& out) {
  NeighbourPrintout p;
  try {
    p = parse_neighbour_printout(text);
  } catch (const std::runtime_error& e) {
    // "printout line N: ...": keep the N - 1 lines before it.
    out.printout_readable = false;
    const int bad = std::atoi(std::string(e.what()).substr(std::string("printout line ").size()).c_str());
    std::size_t end = 0;
    for (int line = 1; line < bad && end != std::string::npos; ++line) end = text.find('\n', end) + 1;
    if (bad > 1 && end != std::string::npos && end > 0) p = parse_neighbour_printout(text.substr(0, end));
  }
  out.e1 = p.e1;
  out.e2 = p.e2;
  out.dump_x = p.dump_x;
  out.dump_y = p.dump_y;
}

}  // namespace

EmulatedRun run_neighbour_program(const Scene& scene, const EmulatedOptions& o) {
  const NeighbourImage program = assemble_neighbour();
  const Profile profile = neighbour_profile(o.profile, scene);
  Machine m(profile);
  m.load(program.image);
  m.tape = neighbour_tape(scene, program, o.cycles, o.dump_every);
  m.stop_on_overflow = o.stop_on_overflow;
  m.read_around = ReadAround(profile, o.policy, o.error_rate, o.seed);

  EmulatedRun out;
  out.stop = m.run({o.max_orders, 0});
  out.stop_text = describe_stop(m, out.stop);
  while (!out.stop_text.empty() && (out.stop_text.back() == '\n' || out.stop_text.back() == ' ')) out.stop_text.pop_back();
  out.stop_cycle = static_cast<int>(m.memory[program.symbol("cyc")]);
  const int ipt = static_cast<int>(m.memory[program.symbol("ipt")]);
  const std::uint32_t second_kick = program.slot("p2_v"), sums = program.slot("p2_end");
  if (out.stop.slot >= second_kick && out.stop.slot < sums)
    out.stop_point = ipt - kBlock + static_cast<int>(m.memory[program.symbol("ii")]);
  else if (out.stop.slot >= sums && out.stop.slot < sums + kEnergyOrders)
    out.stop_point = -1;
  else
    out.stop_point = ipt;
  out.orders = m.orders;
  out.clock = m.clock;
  out.injected = m.read_around.injected();
  out.overflows = m.overflows;
  read_printout(m.printer.output, out);
  return out;
}

}  // namespace maniac::sim::stability
