// What the reported minutes imply. Each program's machine time a cycle is an
// exact linear function of the profile's constants (emulator/sensitivity.hpp);
// across the programs with a reported time, two descriptions of the gap
// between the emulated and the reported minutes are fitted: one uniform speed
// factor f (the machine, or every program, f times slower than modelled), and
// f with a per-cycle cost C shared by all (output, operator, tape). Nothing
// here feeds back into a profile: the profiles' constants are their sources'.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "emulator/profile.hpp"
#include "emulator/sensitivity.hpp"
#include "sim/report/sections.hpp"
#include "sim/report/statements.hpp"

namespace maniac::report {

namespace {

using namespace maniac::sim;

// The sourced speed of the family's printers: characters a second (docs/machine.md).
double printer_chars_per_second(const Profile& p) { return p.printer_char > 0 ? 1e9 / static_cast<double>(p.printer_char) : 0; }

}  // namespace

namespace {

// Fits (a) and (b) to the points as they stand, their residuals and rms.
void solve(SpeedFit& fit) {
  // Relative residuals (R - f T - C) / R: the reported figures are round ("about three minutes").
  double stt = 0, st = 0, s1 = 0, str = 0, sr = 0;
  for (const SpeedFit::Point& p : fit.points) {
    const double t = p.emulated / p.reported, one = 1 / p.reported;
    stt += t * t, st += t * one, s1 += one * one, str += t, sr += one;
  }
  fit.f_alone = stt > 0 ? str / stt : kNaN;
  const double det = stt * s1 - st * st;
  if (fit.points.size() >= 2 && std::fabs(det) > 1e-300) {
    fit.f = (str * s1 - sr * st) / det;
    fit.c = (stt * sr - st * str) / det;
  } else {
    fit.f = fit.c = kNaN;
  }
  fit.rms_alone = fit.rms = 0;
  for (SpeedFit::Point& p : fit.points) {
    p.residual_alone = (p.reported - fit.f_alone * p.emulated) / p.reported;
    p.residual = (p.reported - fit.f * p.emulated - fit.c) / p.reported;
    fit.rms_alone += p.residual_alone * p.residual_alone;
    fit.rms += p.residual * p.residual;
  }
  if (!fit.points.empty()) {
    fit.rms_alone = std::sqrt(fit.rms_alone / static_cast<double>(fit.points.size()));
    fit.rms = std::sqrt(fit.rms / static_cast<double>(fit.points.size()));
  }
}

// Half the last unit a figure is written in, in seconds: "three minutes" is
// 2.5 to 3.5 min, a figure of 2.5 min would be 2.45 to 2.55.
double rounding(double reported_seconds) {
  const double minutes = reported_seconds / 60;
  double unit = 1;
  while (unit > 1e-3 && std::fabs(minutes / unit - std::round(minutes / unit)) > 1e-9) unit /= 10;
  return 60 * unit / 2;
}

// One reading of a description: `possible` false when it cannot describe the
// figures there (fewer than three programs, or a term not positive); its rms
// is then no part of the range.
void count(FitVerdict& v, double rms, bool possible) {
  ++v.readings;
  if (!possible) return;
  v.low = v.possible == 0 ? rms : std::min(v.low, rms);
  v.high = v.possible == 0 ? rms : std::max(v.high, rms);
  ++v.possible;
  v.fits += rms <= kFitTolerance ? 1 : 0;
}

}  // namespace

std::string FitVerdict::word() const {
  if (readings == 0) return "is not judged";
  return fits == readings ? "fits" : fits == 0 ? "does not fit" : "is undecided";
}

SpeedFit fit_speed(const std::vector<Run>& runs, const std::string& profile) {
  SpeedFit fit;
  fit.profile = profile;
  for (const Run& r : runs) {
    if (r.profile != profile || r.timed_cycles == 0) continue;
    // Each program once: its first scene.
    if (std::any_of(fit.points.begin(), fit.points.end(), [&](const SpeedFit::Point& p) { return p.program == r.pc.program; })) continue;
    const sim::ProgramInfo& info = r.program->info();
    fit.points.push_back({r.pc.program, r.scene_name, r.minutes_per_cycle() * 60, info.reported_minutes * 60, 0, 0, info.reported_by});
  }
  solve(fit);
  return fit;
}

void fit_readings(const std::vector<Run>& runs, const std::vector<std::string>& profiles, SpeedFit& fit) {
  fit.alone = fit.shared = {};
  std::vector<std::string> run;
  for (const std::string& profile : profiles) {
    SpeedFit base = fit_speed(runs, profile);
    if (base.points.empty()) continue;
    run.push_back(profile);
    // The figures: programs given the same figure by the same source move together.
    std::vector<std::size_t> figure(base.points.size());
    std::vector<double> half;
    for (std::size_t i = 0; i < base.points.size(); ++i) {
      const SpeedFit::Point& p = base.points[i];
      std::size_t k = 0;
      while (k < i && (base.points[k].reported_by != p.reported_by || base.points[k].reported != p.reported)) ++k;
      figure[i] = k < i ? figure[k] : half.size();
      if (k == i) half.push_back(rounding(p.reported));
    }
    // Each figure at five places across its rounding (both ends, the middle and the quarters).
    constexpr int kPlaces = 5;
    std::size_t combinations = 1;
    for (std::size_t g = 0; g < half.size(); ++g) combinations *= kPlaces;
    for (std::size_t n = 0; n < combinations; ++n) {
      SpeedFit reading = base;
      std::size_t code = n;
      std::vector<double> offset(half.size());
      for (std::size_t g = 0; g < half.size(); ++g, code /= kPlaces)
        offset[g] = half[g] * (2.0 * static_cast<double>(code % kPlaces) / (kPlaces - 1) - 1);
      for (std::size_t i = 0; i < reading.points.size(); ++i) reading.points[i].reported = base.points[i].reported + offset[figure[i]];
      solve(reading);
      // Three programs at least; (b) with both terms positive (f above
      // round-off: where every figure is the same, f = 0 and C is the lot).
      const bool enough = reading.points.size() >= 3;
      count(fit.alone, reading.rms_alone, enough && reading.f_alone > 0);
      count(fit.shared, reading.rms, enough && reading.f > 1e-9 && reading.c > 0);
    }
  }
  fit.readings = fmt::format("profile{} {}, each reported figure anywhere within the rounding it is written to (half its last unit "
                             "either way: half a minute for a figure in whole minutes), at five places",
                             run.size() == 1 ? "" : "s", fmt::join(run, " and "));
}

void inference_section(const ReportInput& in, Document& doc, ReportResult& result) {
  const std::string& profile = in.profiles.front();
  const Profile prof = find_profile(profile);
  doc.heading(2, "What the reported minutes imply (an inference, not a measurement)");

  doc.paragraph(fmt::format(
      "Each program's machine time a cycle is an exact linear function of the profile's constants: the seconds a cycle that one more "
      "microsecond of each constant adds (the orders, fetches, shift places, characters and drum words that charge it, from the run's "
      "ledger; the drum's rotational waits depend on every constant and are kept apart). Profile {}; the cycles timed as in the tables "
      "above. A constant no program charges is left out.",
      profile));
  std::vector<const Run*> shown;
  for (const Run& r : in.runs)
    if (r.profile == profile &&
        std::none_of(shown.begin(), shown.end(), [&](const Run* o) { return o->pc.program == r.pc.program; }))
      shown.push_back(&r);
  std::vector<Sensitivity> sens;
  for (const Run* r : shown) sens.push_back(sensitivity(r->breakdown, prof));
  {
    std::vector<std::string> head = {"constant", "value (us)"};
    std::string align = "lr";
    for (const Run* r : shown) head.push_back(fmt::format("{} ({})", r->pc.program, r->scene_name)), align += 'r';
    doc.table(head, align);
    for (std::size_t k = 0; k < sensitivity_keys().size(); ++k) {
      const std::string& key = sensitivity_keys()[k];
      bool any = false;
      std::vector<std::string> row = {"`" + key + "`", fmt::format("{:g}", static_cast<double>(sens.front().term(key).value) / 1e3)};
      for (std::size_t i = 0; i < shown.size(); ++i) {
        const double per = sens[i].term(key).seconds_per_microsecond() / std::max(1, shown[i]->timed_cycles);
        any = any || per > 0;
        row.push_back(per > 0 ? fmt::format("{:.4g}", per) : "0");
      }
      if (any) doc.row(row);
    }
    std::vector<std::string> waits = {"drum waits (s a cycle)", "-"};
    for (std::size_t i = 0; i < shown.size(); ++i)
      waits.push_back(fmt::format("{:.3g}", static_cast<double>(sens[i].drum_wait) / 1e9 / std::max(1, shown[i]->timed_cycles)));
    doc.row(waits);
  }
  doc.paragraph("Each cell is seconds of machine time a cycle per microsecond of the constant; times the constant's value they add up, "
                "with the drum waits, to the program's time a cycle exactly.");

  SpeedFit fit = fit_speed(in.runs, profile);
  fit_readings(in.runs, in.profiles, fit);
  result.fit = fit;
  const double cps = printer_chars_per_second(prof);
  doc.paragraph(fmt::format(
      "Across the programs with a reported time, two descriptions of the gap (least squares in relative terms, since the reported "
      "figures are round numbers): (a) one speed factor f for all, reported = f x emulated; (b) f and a cost C a cycle shared by all "
      "(printing, tape, the operator), reported = f x emulated + C. Profile {}.",
      profile));
  doc.table({"program", "scene", "emulated s/cycle", "reported s/cycle", "reported / emulated", "residual (a)", "residual (b)"}, "llrrrrr");
  for (const SpeedFit::Point& p : fit.points)
    doc.row({p.program, p.scene, fmt::format("{:.1f}", p.emulated), fmt::format("{:.0f}", p.reported), fmt::format("{:.2f}", p.reported / p.emulated),
             fmt::format("{:+.0f}%", 100 * p.residual_alone), fmt::format("{:+.0f}%", 100 * p.residual)});
  doc.paragraph(fmt::format("(a) f = {}, rms residual {:.0f}%. (b) f = {}, C = {} s a cycle, rms residual {:.0f}%. C at the profile's "
                            "printer speed ({:.3g} characters a second) is {} characters a cycle.",
                            num(fit.f_alone, 3), 100 * fit.rms_alone, num(fit.f, 3), num(fit.c, 1), 100 * fit.rms, cps,
                            cps > 0 && fit.c > 0 ? num(fit.c * cps, 0) : "-"));
  // The verdicts are the readings' (fit_readings), never the stated figures' alone.
  const auto across = [&](const FitVerdict& v) {
    const std::string others = v.possible == v.readings ? "" : fmt::format(", a term not positive on {}", v.readings - v.possible);
    if (v.possible == 0) return fmt::format("within {:.0f}% on 0 of {} readings{}", 100 * kFitTolerance, v.readings, others);
    return fmt::format("rms {:.0f}% to {:.0f}%, within {:.0f}% on {} of {} readings{}", 100 * v.low, 100 * v.high, 100 * kFitTolerance, v.fits,
                       v.readings, others);
  };
  doc.paragraph(fmt::format("The readings of the fit: {}; {} in all. A description fits when it fits on every reading, does not fit "
                            "when it fits on none, and is undecided between; a reading on which a term comes out zero or negative is one it does not "
                            "fit.",
                            fit.readings, fit.shared.readings));
  std::string verdict;
  const std::string a = fit.alone.word(), b = fit.shared.word();
  if (fit.points.size() < 3) {
    verdict = "With fewer than three programs the two descriptions cannot be told apart.";
  } else if (a == "fits") {
    verdict = fmt::format("One speed factor fits every program on every reading ({}): the reported minutes are consistent with the machine "
                          "being {} times as slow as the profile, or the profile right and every 1953 program as much slower than ours.",
                          across(fit.alone), num(fit.f_alone, 2));
  } else if (a == "does not fit" && b == "fits") {
    verdict = fmt::format("One speed factor fits on no reading ({}), but a factor with a shared cost a cycle fits on every one ({}; on the "
                          "stated figures f = {}, C = {} s): the programs support a fixed per-cycle cost outside the computation, such as "
                          "{} characters of output a cycle at the printer's speed.",
                          across(fit.alone), across(fit.shared), num(fit.f, 2), num(fit.c, 0), cps > 0 ? num(fit.c * cps, 0) : "-");
  } else if (a == "does not fit" && b == "does not fit") {
    verdict = fmt::format("Neither description fits on any reading ({}; {}): the programs as written do not all do the work the 1953 "
                          "programs did, or the reported figures are not comparable with each other.",
                          across(fit.alone), across(fit.shared));
  } else {
    verdict = fmt::format("Undecided: one speed factor for all {} ({}), a factor with a shared cost a cycle {} ({}). Within the rounding "
                          "of the 1953 figures{}, the reported minutes of {} programs do not tell whether a fixed per-cycle cost (on the "
                          "stated figures f = {}, C = {} s, {} characters of output a cycle at the printer's speed) describes them.",
                          a, across(fit.alone), b, across(fit.shared), fit.readings.find(" and ") != std::string::npos ? " and across the profiles" : "",
                          fit.points.size(), num(fit.f, 2), num(fit.c, 0), cps > 0 && fit.c > 0 ? num(fit.c * cps, 0) : "-");
  }
  doc.paragraph("**" + verdict + "**");
}

}  // namespace maniac::report
