#include "sim/programs/trace.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/input_error.hpp"
#include "sim/fixed40.hpp"
#include "sim/programs/jacobian40.hpp"

namespace maniac::sim {

namespace {
// E1, E2 are words at the program's energy scale: 2^18 for the neighbour
// programs (sim/fixed40.hpp), 2^12 for the Jacobian program (jacobian40.hpp).
int energy_scale(const std::string& program) { return program == "jacobian" ? jac40::kEnergy : scale40::kEnergy; }
}

Trace make_trace(const ProgramComparison& pc) {
  Trace t{pc.program, pc.scene, pc.profile, {}};
  for (const CycleComparison& c : pc.cycles) t.lines.push_back({c.cycle, c.e1, c.e2, c.machine_time, c.orders, c.state_checksum});
  return t;
}

std::string format_trace(const Trace& t) {
  std::string out = "maniac-trace 1\n";
  out += fmt::format("program {}\nscene {}\nprofile {}\n", t.program, t.scene, t.profile);
  out += "; cycle  E1 (octal word)  E2 (octal word)  E1 (decimal)  E2 (decimal)  time (ns)  orders  checksum (hex)\n";
  const int scale = energy_scale(t.program);
  for (const TraceLine& l : t.lines)
    out += fmt::format("{} {:014o} {:014o} {:.17g} {:.17g} {} {} {:016x}\n", l.cycle, bits(l.e1), bits(l.e2),
                       std::ldexp(to_fraction(l.e1), scale), std::ldexp(to_fraction(l.e2), scale), l.time, l.orders, l.checksum);
  return out;
}

Trace parse_trace(const std::string& text, const std::string& file) {
  Trace t;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  auto fail = [&](const std::string& what) { throw InputError({file, n, 0}, what, "a line of maniac-trace 1 (traces/README.md)"); };
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    if (const auto semi = line.find(';'); semi != std::string::npos) line.erase(semi);
    std::istringstream f(line);
    std::string key;
    if (!(f >> key)) continue;
    if (!header) {
      std::string version;
      f >> version;
      if (key != "maniac-trace" || version != "1") fail("expected the header 'maniac-trace 1'");
      header = true;
      continue;
    }
    if (key == "program") {
      f >> t.program;
    } else if (key == "scene") {
      f >> t.scene;
    } else if (key == "profile") {
      f >> t.profile;
    } else {
      TraceLine l;
      std::string e1, e2, d1, d2, sum;
      double v1 = 0, v2 = 0;
      std::string extra;
      // Every field whole (std::sto* alone took "12x" as 12 and threw a bare "stod").
      const auto whole = [&](const std::string& s, auto& into, int base) {
        std::size_t used = 0;
        try {
          if constexpr (std::is_same_v<std::remove_reference_t<decltype(into)>, double>) into = std::stod(s, &used);
          else into = static_cast<std::remove_reference_t<decltype(into)>>(std::stoull(s, &used, base));
        } catch (const std::logic_error&) {
          used = 0;
        }
        if (used == 0 || used != s.size()) fail("cannot read '" + s + "' in '" + line + "'");
      };
      if (!(f >> e1 >> e2 >> d1 >> d2 >> l.time >> l.orders >> sum)) fail("expected 8 fields");
      if (f >> extra) fail("more than 8 fields ('" + extra + "')");
      std::uint64_t w1 = 0, w2 = 0;
      int cycle = 0;
      whole(key, cycle, 10);
      whole(e1, w1, 8);
      whole(e2, w2, 8);
      whole(sum, l.checksum, 16);
      whole(d1, v1, 10);
      whole(d2, v2, 10);
      l.cycle = cycle;
      l.e1 = from_bits(w1);
      l.e2 = from_bits(w2);
      // The decimals are for readers; they must say what the words say.
      const int scale = energy_scale(t.program);
      if (v1 != std::ldexp(to_fraction(l.e1), scale) || v2 != std::ldexp(to_fraction(l.e2), scale))
        fail("a decimal does not match its word");
      t.lines.push_back(l);
    }
  }
  if (!header) throw std::runtime_error(file + ": empty (expected 'maniac-trace 1')");
  return t;
}

Trace read_trace_file(const std::string& path) {
  return parse_trace(read_input_file(path, "a golden trace (maniac-trace 1)", {"a golden trace", 64 << 20}), path);
}

void write_trace_file(const std::string& path, const Trace& t) { write_file_atomically(path, format_trace(t)); }

std::string compare_traces(const Trace& golden, const Trace& run) {
  if (golden.program != run.program || golden.scene != run.scene || golden.profile != run.profile)
    return fmt::format("the trace is of {} / {} / {}, the run of {} / {} / {}", golden.program, golden.scene, golden.profile, run.program,
                       run.scene, run.profile);
  const std::size_t n = std::min(golden.lines.size(), run.lines.size());
  for (std::size_t i = 0; i < n; ++i) {
    const TraceLine &g = golden.lines[i], &r = run.lines[i];
    if (g == r) continue;
    std::string what;
    if (g.e1 != r.e1) what += fmt::format(" E1 {:014o} -> {:014o}", bits(g.e1), bits(r.e1));
    if (g.e2 != r.e2) what += fmt::format(" E2 {:014o} -> {:014o}", bits(g.e2), bits(r.e2));
    if (g.time != r.time) what += fmt::format(" time {} -> {} ns", g.time, r.time);
    if (g.orders != r.orders) what += fmt::format(" orders {} -> {}", g.orders, r.orders);
    if (g.checksum != r.checksum) what += fmt::format(" checksum {:016x} -> {:016x}", g.checksum, r.checksum);
    return fmt::format("cycle {}:{}", g.cycle, what);
  }
  if (golden.lines.size() != run.lines.size())
    return fmt::format("the trace has {} cycles, the run {}", golden.lines.size(), run.lines.size());
  return {};
}

}  // namespace maniac::sim
