#include "sim/programs/trace.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "emulator/atomic_file.hpp"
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
  auto fail = [&](const std::string& what) { throw std::runtime_error(fmt::format("{}:{}: {}", file, n, what)); };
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
      try {
        l.cycle = std::stoi(key);
        if (!(f >> e1 >> e2 >> d1 >> d2 >> l.time >> l.orders >> sum)) fail("expected 8 fields");
        l.e1 = from_bits(std::stoull(e1, nullptr, 8));
        l.e2 = from_bits(std::stoull(e2, nullptr, 8));
        l.checksum = std::stoull(sum, nullptr, 16);
      } catch (const std::logic_error&) {
        fail("cannot read '" + line + "'");
      }
      // The decimals are for readers; they must say what the words say.
      const int scale = energy_scale(t.program);
      if (std::stod(d1) != std::ldexp(to_fraction(l.e1), scale) || std::stod(d2) != std::ldexp(to_fraction(l.e2), scale))
        fail("a decimal does not match its word");
      t.lines.push_back(l);
    }
  }
  if (!header) throw std::runtime_error(file + ": empty (expected 'maniac-trace 1')");
  return t;
}

Trace read_trace_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return parse_trace(s.str(), path);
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
