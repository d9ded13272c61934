// "Machine time per cycle", "Where the time goes" and the inference from the
// two reported figures.
#include <fmt/format.h>

#include <algorithm>

#include "emulator/orders.hpp"
#include "sim/report/figure_data.hpp"
#include "sim/report/plot.hpp"
#include "sim/report/sections.hpp"
#include "sim/report/statements.hpp"

using maniac::sim::HistoricalProgram;
using maniac::sim::historical_programs;

namespace maniac::report {

namespace {

std::string class_label(int c) { return std::string(time_class_name(static_cast<TimeClass>(c))); }

double reported(const Run& r) { return r.program->info().reported_minutes; }

Picture picture(const std::string& name, const StackedBars& c) { return {name, render_png(c), c.width, c.height, figure_csv(c)}; }

}  // namespace

std::vector<TimingRow> timing_rows(const std::vector<Run>& runs) {
  std::vector<TimingRow> out;
  for (const Run& r : runs)
    out.push_back({r.pc.program, r.scene_name, r.profile, r.cycles_counted, r.minutes_per_cycle(), reported(r),
                   static_cast<double>(r.cycles_time) / 60e9});
  return out;
}

std::vector<TimingBand> timing_bands(const std::vector<TimingRow>& rows) {
  std::vector<TimingBand> out;
  for (const TimingRow& t : rows) {
    auto it = std::find_if(out.begin(), out.end(), [&](const TimingBand& b) { return b.scene == t.scene && b.profile == t.profile; });
    if (it == out.end()) {
      out.push_back({t.scene, t.profile, t.program, t.program, t.minutes, t.minutes, t.reported, 1});
      continue;
    }
    ++it->programs;
    if (t.minutes < it->low) it->low = t.minutes, it->low_program = t.program;
    if (t.minutes > it->high) it->high = t.minutes, it->high_program = t.program;
  }
  std::erase_if(out, [](const TimingBand& b) { return b.programs < 2; });
  return out;
}

std::vector<ClassColumn> class_columns(const std::vector<Run>& runs) {
  std::vector<ClassColumn> out;
  for (const Run& r : runs) {
    ClassColumn col;
    col.run = r.label();
    const double per = r.timed_cycles > 0 ? 1.0 / r.timed_cycles : 0;
    for (int c = 0; c <= kTimeClassCount; ++c) {
      const std::uint64_t n = c < kTimeClassCount ? r.breakdown.class_orders[c] : r.breakdown.fetches;
      const Nanoseconds t = c < kTimeClassCount ? r.breakdown.class_time[c] : r.breakdown.fetch_time;
      col.seconds.push_back(static_cast<double>(t) * per / 1e9);
      col.orders.push_back(static_cast<double>(n) * per);
    }
    col.total_seconds = static_cast<double>(r.breakdown.total()) / std::max(1, r.timed_cycles) / 1e9;
    out.push_back(std::move(col));
  }
  return out;
}

std::vector<Picture> time_pictures(const ReportInput& in) {
  std::vector<Picture> out;
  {
    StackedBars chart;
    chart.title = "Machine time per cycle by order class (the cycles each program times)";
    chart.y_label = "minutes a cycle";
    for (int c = 0; c < kTimeClassCount; ++c) chart.segments.push_back(class_label(c));
    chart.segments.push_back("fetch");
    chart.reference_label = "reported (1953)";
    for (const Run& r : in.runs) {
      Bar b;
      b.label = r.label();
      const double per = r.timed_cycles > 0 ? 1.0 / r.timed_cycles / 60e9 : 0;
      for (int c = 0; c < kTimeClassCount; ++c) b.values.push_back(static_cast<double>(r.breakdown.class_time[c]) * per);
      b.values.push_back(static_cast<double>(r.breakdown.fetch_time) * per);
      b.reference = reported(r);
      chart.bars.push_back(std::move(b));
    }
    out.push_back(picture("time-by-class.png", chart));
  }
  {
    StackedBars chart;
    chart.title = "Machine time per cycle by program section (the cycles each program times)";
    chart.y_label = "minutes a cycle";
    chart.reference_label = "reported (1953)";
    for (const Run& r : in.runs)
      for (const SectionTime& s : r.sections)
        if (s.orders > 0 && std::find(chart.segments.begin(), chart.segments.end(), s.name) == chart.segments.end())
          chart.segments.push_back(s.name);
    for (const Run& r : in.runs) {
      Bar b;
      b.label = r.label();
      b.values.assign(chart.segments.size(), 0.0);
      const double per = r.timed_cycles > 0 ? 1.0 / r.timed_cycles / 60e9 : 0;
      for (const SectionTime& s : r.sections)
        for (std::size_t k = 0; k < chart.segments.size(); ++k)
          if (chart.segments[k] == s.name) b.values[k] += static_cast<double>(s.time) * per;
      b.reference = reported(r);
      chart.bars.push_back(std::move(b));
    }
    out.push_back(picture("time-by-section.png", chart));
  }
  return out;
}

void machine_time_section(const ReportInput& in, Document& doc, ReportResult& result) {
  result.timing = timing_rows(in.runs);
  result.classes = class_columns(in.runs);
  doc.heading(2, "Machine time per cycle");
  std::vector<std::string> reported;
  for (const HistoricalProgram* p : historical_programs())
    reported.push_back(fmt::format("{} (asm/programs/{}): {:g} minutes, {}", p->info().title, p->info().source, p->info().reported_minutes,
                                   p->info().reported_by));
  doc.paragraph(fmt::format("The reported times a cycle: {}. The measured time a cycle is the mean of the machine time of cycles 1-N (cycle 0 "
                            "holds the tape and the first forces; a program whose cycles differ only in their data times one); the total is "
                            "of those cycles.",
                            fmt::join(reported, "; ")));
  // One row a program and scene, the profiles side by side.
  {
    std::vector<std::string> head = {"method", "scene", "cycles run", "reported (min)"};
    std::string align = "llrr";
    for (const std::string& p : in.profiles)
      for (const char* what : {"min a cycle", "/ reported", "total (min)"}) head.push_back(fmt::format("{}: {}", p, what)), align += 'r';
    doc.table(head, align);
    for (const TimingRow& first : result.timing) {
      if (first.profile != in.profiles.front()) continue;
      std::vector<std::string> row = {first.program, first.scene, fmt::format("{}", first.cycles), fmt::format("{:g}", first.reported)};
      for (const std::string& p : in.profiles) {
        const auto t = std::find_if(result.timing.begin(), result.timing.end(), [&](const TimingRow& r) {
          return r.program == first.program && r.scene == first.scene && r.profile == p;
        });
        if (t == result.timing.end()) {
          row.insert(row.end(), {"-", "-", "-"});
          continue;
        }
        if (t->cycles != first.cycles) row[2] += fmt::format(" ({}: {})", p, t->cycles);
        row.insert(row.end(), {num(t->minutes, 3), num(t->minutes / t->reported, 3), num(t->total_minutes, 1)});
      }
      doc.row(row);
    }
  }
  result.bands = timing_bands(result.timing);
  if (!result.bands.empty()) {
    doc.paragraph("**The estimate as a band.** Where more than one program runs a scene, the most tightly coded one is the central "
                  "estimate of a 1953 cycle and the straightforward one an upper bound (docs/programs.md says how each is written):");
    std::vector<std::string> items;
    for (const TimingBand& b : result.bands)
      items.push_back(fmt::format("{} under {}: **{} to {} minutes a cycle** ({} to {}), against the reported {:g}", b.scene, b.profile,
                                  num(b.low, 2), num(b.high, 2), b.low_program, b.high_program, b.reported));
    doc.list(items);
  }
  for (const Run& r : in.runs)
    if (!r.ended.empty()) doc.paragraph(fmt::format("{}: the program {} (the machine and the 40-bit model stop at the same sweep).", r.label(), r.ended));
  doc.figure("Machine time per cycle by order class, against the reported 3 and 2 minutes (dashed)", "time-by-class.png");
  doc.figure("Machine time per cycle by program section, against the reported 3 and 2 minutes (dashed)", "time-by-section.png");

  doc.heading(2, "Where the time goes");
  doc.paragraph("Seconds a cycle by order class (orders a cycle in brackets), over the cycles each program times (the table below says "
                "which); in seconds, not minutes, because most classes take a small part of a minute. \"fetch\" is the order-pair fetches.");
  {
    std::vector<std::string> head = {"class"};
    std::string align = "l";
    for (const ClassColumn& c : result.classes) head.push_back(c.run), align += 'r';
    doc.table(head, align);
    for (int c = 0; c <= kTimeClassCount; ++c) {
      bool any = false;
      std::vector<std::string> row = {c < kTimeClassCount ? class_label(c) : std::string("fetch")};
      for (const ClassColumn& col : result.classes) {
        const auto k = static_cast<std::size_t>(c);
        any = any || col.orders[k] > 0;
        row.push_back(fmt::format("{:.3f} ({:.0f})", col.seconds[k], col.orders[k]));
      }
      if (any) doc.row(row);
    }
    std::vector<std::string> total = {"total"};
    for (const ClassColumn& col : result.classes) total.push_back(fmt::format("{:.3f}", col.total_seconds));
    doc.row(total);
  }
  // One row a program, scene and section, the profiles side by side (the
  // orders a cycle are the profile's only when the runs differ: their words match).
  doc.paragraph("By program section (the programs' `sec_` labels), seconds a cycle and the section's share of the cycle, likewise in "
                "seconds:");
  {
    std::vector<std::string> head = {"method", "scene", "cycles timed", "section", "orders a cycle"};
    std::string align = "llllr";
    for (const std::string& p : in.profiles) head.push_back(fmt::format("{}: s a cycle", p)), head.push_back(fmt::format("{}: share", p)), align += "rr";
    doc.table(head, align);
    for (const Run& r : in.runs) {
      if (r.profile != in.profiles.front()) continue;
      std::vector<const Run*> by_profile;
      for (const std::string& p : in.profiles) {
        const auto it = std::find_if(in.runs.begin(), in.runs.end(),
                                     [&](const Run& o) { return o.pc.program == r.pc.program && o.scene_name == r.scene_name && o.profile == p; });
        by_profile.push_back(it == in.runs.end() ? nullptr : &*it);
      }
      for (const SectionTime& s : r.sections) {
        if (s.orders == 0) continue;
        const double orders = static_cast<double>(s.orders) / std::max(1, r.timed_cycles);
        std::string orders_cell = fmt::format("{:.0f}", orders);
        std::vector<std::string> row = {r.pc.program, r.scene_name, r.breakdown_of, s.name, ""};
        for (const Run* o : by_profile) {
          const auto t = o == nullptr ? r.sections.end()
                                      : std::find_if(o->sections.begin(), o->sections.end(), [&](const SectionTime& x) { return x.name == s.name; });
          if (o == nullptr || t == o->sections.end()) {
            row.insert(row.end(), {"-", "-"});
            continue;
          }
          const double per = 1.0 / std::max(1, o->timed_cycles);
          const double o_orders = static_cast<double>(t->orders) * per;
          if (fmt::format("{:.0f}", o_orders) != fmt::format("{:.0f}", orders)) orders_cell += fmt::format(" ({}: {:.0f})", o->profile, o_orders);
          row.push_back(fmt::format("{:.3f}", static_cast<double>(t->time) * per / 1e9));
          row.push_back(fmt::format("{:.1f}%", 100.0 * static_cast<double>(t->time) / static_cast<double>(o->breakdown.total())));
        }
        row[4] = orders_cell;
        doc.row(row);
      }
    }
  }
}

}  // namespace maniac::report
