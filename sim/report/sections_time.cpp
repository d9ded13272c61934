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
  doc.table({"method", "scene", "profile", "cycles run", "min/cycle", "reported", "ratio", "total of the cycles run (min)",
             "100 cycles at this rate (h)"},
            "lllrrrrrr");
  for (const TimingRow& t : result.timing)
    doc.row({t.program, t.scene, t.profile, fmt::format("{}", t.cycles), num(t.minutes, 3), fmt::format("{:.0f}", t.reported),
             num(t.minutes / t.reported, 3), num(t.total_minutes, 1), num(t.minutes * 100 / 60, 2)});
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
  doc.paragraph("Seconds a cycle by order class (orders a cycle in brackets), over the cycles each program times (the tables below say "
                "which). \"fetch\" is the order-pair fetches.");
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
  doc.paragraph("By program section (the programs' `sec_` labels):");
  for (const Run& r : in.runs) {
    doc.paragraph(fmt::format("**{}**, {}:", r.label(), r.breakdown_of));
    doc.table({"section", "s/cycle", "orders/cycle", "share"}, "lrrr");
    const double per = 1.0 / std::max(1, r.timed_cycles), total = static_cast<double>(r.breakdown.total());
    for (const SectionTime& s : r.sections) {
      if (s.orders == 0) continue;
      doc.row({s.name, fmt::format("{:.3f}", static_cast<double>(s.time) * per / 1e9), fmt::format("{:.0f}", static_cast<double>(s.orders) * per),
               fmt::format("{:.1f}%", 100.0 * static_cast<double>(s.time) / total)});
    }
  }
}

}  // namespace maniac::report
