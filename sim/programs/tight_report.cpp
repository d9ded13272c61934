// tight_report [SCENE] [CYCLES]: the tight neighbour program's machine time
// per cycle under each profile, by order class and by program section, its
// counts (candidates, replacements, forces) and orders per candidate, per
// force and per point, beside the 40-bit model check (docs/programs.md,
// "The tight neighbour program"). `maniac compare --program neighbour-tight`
// prints the same once compare takes --program.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>

#include "emulator/files/home.hpp"
#include "sim/programs/program.hpp"

using namespace maniac;
using namespace maniac::sim;

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "problem1";
  const int cycles = argc > 2 ? std::atoi(argv[2]) : 100;
  const Scene scene = load_scene(home_path("sim/scenes/" + name + ".toml"));
  const HistoricalProgram& program = historical_program("neighbour-tight");
  int status = 0;
  for (const char* profile : {"ias", "maniac"}) {
    RunOptions o;
    o.cycles = cycles;
    o.with_double = true;
    const ProgramRun r = program.run(scene, profile, o);
    std::size_t differing = 0;
    for (const CycleComparison& c : r.comparison.cycles) differing += c.differing_words;
    if (!r.stopped.empty() || differing != 0) status = 1;
    const double per = r.timed_cycles > 0 ? 1.0 / r.timed_cycles : 0.0;
    const auto sec = [](Nanoseconds t) { return static_cast<double>(t) / 1e9; };
    fmt::print("# neighbour-tight, {} , profile {}: {} cycles compared, {} state words differ{}{}\n", name, r.comparison.profile,
               r.comparison.cycles.size(), differing, r.stopped.empty() ? "" : "; STOPPED: " + r.stopped,
               r.note.empty() ? "" : "; " + r.note);
    double de1 = 0, de2 = 0, gap = 0;
    for (const CycleComparison& c : r.comparison.cycles) {
      de1 = std::max(de1, std::fabs(c.e1_emulated - c.e1_double));
      de2 = std::max(de2, std::fabs(c.e2_emulated - c.e2_double));
      gap = std::max(gap, c.max_position_gap);
      if (std::getenv("TIGHT_VERBOSE"))
        fmt::print("  cycle {:3d}: E1 {:.6f} (double {:.6f}) E2 {:.6f} (double {:.6f}) gap {:.3g}\n", c.cycle, c.e1_emulated, c.e1_double,
                   c.e2_emulated, c.e2_double, c.max_position_gap);
    }
    for (const std::string& d : r.differing) fmt::print("# differs: {}\n", d);
    fmt::print("# against double: max |dE1| {:.3g}, max |dE2| {:.3g}, max position gap {:.3g} spacings\n", de1, de2, gap);
    std::uint64_t most = 0;
    Nanoseconds longest = 0;
    int most_at = 0;
    for (std::size_t c = 1; c < r.comparison.cycles.size(); ++c) {
      const CycleComparison& cc = r.comparison.cycles[c];
      if (cc.orders > most) most = cc.orders, most_at = cc.cycle;
      longest = std::max(longest, cc.machine_time);
    }
    fmt::print("# the longest cycle: {:.2f} s; the most orders: {} (cycle {}); cycle 1: {} orders, {:.2f} s\n", sec(longest), most, most_at,
               r.comparison.cycles.size() > 1 ? r.comparison.cycles[1].orders : 0,
               r.comparison.cycles.size() > 1 ? sec(r.comparison.cycles[1].machine_time) : 0.0);
    fmt::print("# set-up (tape, drum loading, cycle 0): {:.1f} s; drum words {}\n", sec(r.setup_time), r.comparison.drum_words);
    const Breakdown& b = r.timed;
    std::uint64_t orders = 0;
    for (std::size_t k = 0; k < b.class_orders.size(); ++k) orders += b.class_orders[k];
    fmt::print("# {}: {:.2f} s = {:.3f} min a cycle, {:.0f} orders a cycle\n", r.timed_of, sec(b.total()) * per, r.minutes_per_cycle(),
               static_cast<double>(orders) * per);
    fmt::print("  {:<14} {:>9} {:>12}\n", "order class", "s/cycle", "orders/cycle");
    for (std::size_t k = 0; k < b.class_time.size(); ++k)
      if (b.class_orders[k] > 0)
        fmt::print("  {:<14} {:>9.3f} {:>12.0f}\n", time_class_name(static_cast<TimeClass>(k)), sec(b.class_time[k]) * per,
                   static_cast<double>(b.class_orders[k]) * per);
    fmt::print("  {:<14} {:>9.3f} {:>12.0f}\n", "fetch", sec(b.fetch_time) * per, static_cast<double>(b.fetches) * per);
    fmt::print("  {:<14} {:>9} {:>12}\n", "section", "s/cycle", "orders/cycle");
    std::map<std::string, double> sections;
    for (const SectionTime& s : r.timed_sections) {
      sections[s.name] = static_cast<double>(s.orders) * per;
      fmt::print("  {:<14} {:>9.3f} {:>12.0f}\n", s.name, sec(s.time) * per, static_cast<double>(s.orders) * per);
    }
    std::map<std::string, double> counts;
    for (const Counter& c : r.counters) {
      counts[c.name] = c.per_cycle;
      fmt::print("  {:<14} {:>12.1f} a cycle: {}\n", c.name, c.per_cycle, c.what);
    }
    const double n = static_cast<double>(counts["forces"]) / 8, later = counts["candidates"] - 8 * n;
    fmt::print("# orders: {:.1f} a point; {:.2f} a later candidate (loop, 42 a point); {:.2f} a first-eight candidate (fill);\n",
               static_cast<double>(orders) * per / n, sections["loop"] / later, sections["fill"] / (8 * n));
    fmt::print("#         {:.1f} a replacement (replace: store and rescan); {:.2f} a force; {:.1f} a point's set-up + images (buffer less the drift)\n",
               counts["replacements"] > 0 ? sections["replace"] / counts["replacements"] : 0.0, sections["forces"] / counts["forces"],
               (sections["point"] + sections["buffer"] - counts["drift orders"]) / n);
  }
  return status;
}
