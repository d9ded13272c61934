#include "asm/annotate.hpp"

#include <fmt/format.h>

#include <map>
#include <utility>

#include "emulator/run_report.hpp"

namespace maniac::assembly {

namespace {

struct Cost {
  std::uint64_t orders = 0;
  Nanoseconds time = 0;
  bool code = false;  // the line assembled words in memory
};

// The line a programmer reads for a logical line: a macro expansion's
// outermost call, or the line itself.
Origin shown_origin(const Program& p, int line) {
  const LogicalLine& l = p.lines[static_cast<std::size_t>(line)];
  if (l.expansion < 0) return l.origin;
  const Expansion* x = &p.expansions[static_cast<std::size_t>(l.expansion)];
  for (int depth = 0; x->parent >= 0 && depth < 64; ++depth) x = &p.expansions[static_cast<std::size_t>(x->parent)];
  return x->call;
}

std::string cost_columns(const Cost& c, double total) {
  if (!c.code && c.orders == 0) return fmt::format("{:>12} {:>14} {:>6}", ".", ".", "");
  return fmt::format("{:>12} {:>14.6f} {:>5.1f}%", c.orders, static_cast<double>(c.time) / 1e9,
                     100.0 * static_cast<double>(c.time) / total);
}

}  // namespace

std::string annotate(const Assembly& a, const Breakdown& b, const std::string& title) {
  const Program& p = a.program;
  std::map<std::pair<int, int>, Cost> by_line;  // (file, line)
  Cost unowned;                                  // slots no statement assembled (code stored there by the run)
  for (std::uint32_t s = 0; s < kSlots; ++s) {
    const int owner = a.layout.owner[s];
    if (owner < 0) {
      unowned.orders += b.slot_orders[s];
      unowned.time += b.slot_time[s];
      continue;
    }
    const Origin o = shown_origin(p, p.statements[static_cast<std::size_t>(owner)].line);
    Cost& c = by_line[{o.file, o.line}];
    c.orders += b.slot_orders[s];
    c.time += b.slot_time[s];
    c.code = true;
  }
  const double total = std::max<double>(1, static_cast<double>(b.total()));
  std::uint64_t orders = 0;
  for (std::uint32_t s = 0; s <= kSlots; ++s) orders += b.slot_orders[s];

  std::string out = fmt::format("; maniac annotate: {}\n; {} orders, {:.6f} s of machine time\n;\n", title, orders,
                                static_cast<double>(b.total()) / 1e9);
  out += fmt::format("; {:>10} {:>14} {:>6}  {:>5}  SOURCE\n", "ORDERS", "SECONDS", "SHARE", "LINE");
  for (std::size_t f = 0; f < p.files.size(); ++f) {
    const SourceFile& file = p.files[f];
    bool any = false;  // a file that assembled nothing in memory (a macro library's definitions) is left out
    for (const auto& [key, cost] : by_line) any = any || key.first == static_cast<int>(f);
    if (!any) continue;
    out += fmt::format("; file {}\n", file.name);
    for (std::size_t i = 0; i < file.lines.size(); ++i) {
      const auto it = by_line.find({static_cast<int>(f), static_cast<int>(i + 1)});
      out += fmt::format("{}  {:>5}  {}\n", cost_columns(it == by_line.end() ? Cost{} : it->second, total), i + 1, file.lines[i]);
    }
  }
  if (unowned.orders != 0 || unowned.time != 0)
    out += fmt::format("{}         (words the program did not assemble: code the run stored there)\n", cost_columns(unowned, total));
  if (b.slot_orders[kSlots] != 0 || b.slot_time[kSlots] != 0)
    out += fmt::format("{}         (control past the last word)\n", cost_columns({b.slot_orders[kSlots], b.slot_time[kSlots], true}, total));

  const auto sections = ::maniac::sections_of(a.image().symbols);
  if (!sections.empty()) {
    out += ";\n; by program section (sec_NAME, each from its word to the next section's):\n";
    for (const SectionTime& t : time_by_section(b, sections))
      out += fmt::format("{}         {}\n", cost_columns({t.orders, t.time, true}, total),
                         t.name.starts_with("(") ? t.name : "sec_" + t.name);
  }
  return out;
}

}  // namespace maniac::assembly
