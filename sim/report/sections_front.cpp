// The report's first screen (what was reproduced, from which text, when, by
// which build, and what it found) and its glossary. Every sentence of the
// findings is made from the sections' numbers: a number that changes changes
// the sentence, including its verdicts (inside or outside; fits, does not fit
// or is undecided over the readings).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "sim/report/robustness.hpp"
#include "sim/report/sections.hpp"
#include "sim/report/statements.hpp"

namespace maniac::report {

namespace {

// Where the reported figure sits against a band of emulated minutes.
std::string against_band(const TimingBand& b) {
  if (b.reported < b.low) return fmt::format("below the band (the tightest program is {} times the reported)", num(b.low / b.reported, 2));
  if (b.reported > b.high)
    return fmt::format("above the band (the reported is {} times the straightforward program)", num(b.reported / b.high, 2));
  const double at = b.high > b.low ? (b.reported - b.low) / (b.high - b.low) : 0;
  return fmt::format("inside the band, {:.0f}% of the way from its bottom to its top", 100 * at);
}

// "3.4 times less" / "1.2 times more": the reported against the emulated.
std::string times(double emulated, double reported) {
  if (!(emulated > 0) || !(reported > 0)) return "no ratio";
  return emulated < reported ? fmt::format("{} times less", num(reported / emulated, 1)) : fmt::format("{} times more", num(emulated / reported, 1));
}

// A description's verdict over the readings, and how far its rms moves over them.
std::string across(const FitVerdict& v) {
  if (v.readings == 0) return "";
  const std::string others = v.possible == v.readings ? "" : fmt::format(", {} where a term is not positive", v.readings - v.possible);
  if (v.possible == 0) return fmt::format("; fitting on 0 of {} readings{}", v.readings, others);
  return fmt::format("; {:.1f}% to {:.1f}%, fitting on {} of {} readings{}", 100 * v.low, 100 * v.high, v.fits, v.readings, others);
}

}  // namespace

std::vector<std::string> findings_lines(const ReportResult& r, const Robustness& rob, const std::string& profile) {
  std::vector<std::string> out;
  // The band of the first scene run by more than one program, under the first profile.
  const auto band = std::find_if(r.bands.begin(), r.bands.end(), [&](const TimingBand& b) { return b.profile == profile; });
  if (band != r.bands.end())
    out.push_back(fmt::format("**Machine time a neighbour cycle** ({}, profile {}): {} min ({}) to {} min ({}); the reported {:g} min is {}.",
                              band->scene, profile, num(band->low, 2), band->low_program, num(band->high, 2), band->high_program,
                              band->reported, against_band(*band)));
  // Every other program alone: its first scene under the first profile.
  std::vector<std::string> others, seen;
  for (const TimingRow& t : r.timing) {
    if (t.profile != profile || std::find(seen.begin(), seen.end(), t.program) != seen.end()) continue;
    seen.push_back(t.program);
    if (band != r.bands.end() && (t.program == band->low_program || t.program == band->high_program)) continue;
    others.push_back(fmt::format("{} ({}) {} min a cycle against the reported {:g} ({})", t.program, t.scene, num(t.minutes, 2), t.reported,
                                 times(t.minutes, t.reported)));
  }
  if (!others.empty()) out.push_back(fmt::format("**The other programs**, profile {}: {}.", profile, fmt::join(others, "; ")));
  const SpeedFit& f = r.fit;
  if (!f.points.empty())
    out.push_back(fmt::format("**What the reported minutes imply** ({} programs, profile {}): one speed factor for all {} (f = {}, rms "
                              "residual {:.1f}%{}); a factor with a cost a cycle shared by all {} (f = {}, C = {} min, rms residual {:.1f}%{}); "
                              "a description fits when its rms is within {:.0f}% on every reading, does not fit when on none, and is undecided between; "
                              "the readings: {}.",
                              f.points.size(), f.profile, f.alone.word(), num(f.f_alone, 2), 100 * f.rms_alone, across(f.alone),
                              f.shared.word(), num(f.f, 2), num(f.c / 60, 2), 100 * f.rms, across(f.shared), 100 * kFitTolerance,
                              f.readings.empty() ? "none" : f.readings));
  out.push_back(fmt::format("**The emulator against its 40-bit models**: {} words differ over {} runs{}.", r.differing_words, r.timing.size(),
                            r.stopped ? " (a run stopped early)" : ""));
  // The quantity that moves least over the readings (relative range), and the statements' tally.
  const Finding* steady = nullptr;
  double spread = 0;
  for (const Finding& q : rob.findings) {
    const double s = std::fabs(q.median) > 0 ? (q.high - q.low) / std::fabs(q.median) : kNaN;
    if (std::isfinite(s) && (steady == nullptr || s < spread)) steady = &q, spread = s;
  }
  int all = 0, some = 0, none = 0;
  std::vector<std::string> everywhere;  // the statements that hold on every reading, by their first words
  for (std::size_t k = 0; k < rob.overall.size(); ++k) {
    const Share& s = rob.overall[k];
    (s.pass == s.total && s.total > 0 ? all : s.pass > 0 ? some : none)++;
    if (s.pass == s.total && s.total > 0 && k < rob.statements.size() && !rob.statements[k].text.empty())
      everywhere.push_back("\"" + rob.statements[k].text.substr(0, rob.statements[k].text.find_first_of(":.")) + "\"");
  }
  if (steady != nullptr || !rob.overall.empty())
    out.push_back(fmt::format("**Over {} readings of what LA-1557 leaves open**: {}of its {} statements about E1/E2, {} {} on every "
                              "reading{}, {} on some and {} on none.",
                              rob.runs.size(),
                              steady == nullptr ? ""
                                                : fmt::format("{} is {} (from {} to {}, {:.0f}% of it); ", steady->quantity,
                                                              fmt::format("{:.3g}", steady->median), fmt::format("{:.3g}", steady->low),
                                                              fmt::format("{:.3g}", steady->high), 100 * spread),
                              rob.statements.size(), all, all == 1 ? "holds" : "hold",
                              everywhere.empty() ? "" : fmt::format(" ({})", fmt::join(everywhere, "; ")), some, none));
  return out;
}

void front_section(const ReportOptions& o, const std::vector<std::string>& findings, Document& doc) {
  doc.heading(1, doc.title);
  doc.paragraph(
      "A reproduction of section 2, \"Instability and Mixing\", of S. Ulam and J. Pasta, \"Heuristic Studies in Problems of Mathematical "
      "Physics on High Speed Computing Machines\", Los Alamos report LA-1557 (1953), reprinted in S. Ulam, Analogies Between Analogies "
      "(1990): a gas of points expanding into a vacuum past a triangular bump, computed on Los Alamos MANIAC I, here run again on an "
      "emulated machine.");
  doc.paragraph(fmt::format("Run {} with maniac {} (commit {}): `maniac reproduce --cycles {} --profile {}`. Terms are explained in the "
                            "[glossary](#glossary); machine time a cycle is in minutes throughout, except where a table says seconds.",
                            o.date.empty() ? "at an unrecorded time" : "on " + o.date, o.version.empty() ? "(version not given)" : o.version,
                            o.commit.empty() ? "not given" : o.commit, o.cycles, o.profile));
  doc.box("Findings", findings);
}

void glossary_section(Document& doc) {
  doc.heading(2, "Glossary");
  doc.list({
      "**cycle**: one time step of every point (LA-1557's word); the 1953 report gives the machine time of one cycle.",
      "**E1, E2**: the kinetic energies of the horizontal and the vertical motion, E1 = 1/2 sum m vx^2 and E2 = 1/2 sum m vy^2; "
      "LA-1557's Figure 1 plots E1/E2 over the first 36 cycles.",
      "**machine time**: the time the emulated machine would have taken, summed from each order's time in the profile (not the time "
      "this computer took).",
      "**profile**: a set of the machine's timing constants, each with its source (docs/machine.md): `maniac` for MANIAC I and `ias` "
      "for the IAS machine, each from the BRL survey of 1955 where it gives them.",
      "**order**: one instruction; a 40-bit word holds two (the left and the right order).",
      "**order class**: the orders grouped by what they cost: add-type, multiply, divide, transfer (jumps), store, address-store, "
      "shift, drum, tape, printer, halt.",
      "**add-type**: the orders timed as an addition: loads, adds, subtracts and moving R to A.",
      "**fetch**: reading a word of orders from memory before its left order runs (one fetch brings both orders).",
      "**section**: a stretch of a program's code named by a label `sec_NAME`; the time by section is what each part of the program costs.",
      "**tight / straightforward program**: two codings of the neighbour method, one tuned for speed, one written plainly; "
      "their times bound what a 1953 coding may have taken (the **band**).",
      "**40-bit model**: a native C++ computation with the machine's own fixed-point arithmetic, which every emulated run must match "
      "word for word; the **double reference** is the same method in double precision.",
      "**read-around**: the Williams tube's weakness: reading a spot of the memory disturbs the spots around it, and a spot disturbed "
      "too often between two regenerations loses its bit.",
      "**2J <= 0**: in the Jacobian (mesh) method, 2J is twice a cell's signed area; at zero or below the cell has turned inside out, "
      "the mesh has tangled and the program stops.",
      "**reading**: one way of filling in what LA-1557 leaves open (time step, walls, tie rule, candidates, ...); the robustness "
      "section runs the statements over many.",
      "**speed factor f, shared cost C**: the two descriptions fitted to the reported minutes: reported = f x emulated, or "
      "f x emulated + C (C a fixed cost a cycle outside the computation, such as printing); each is judged over the readings of the "
      "round 1953 figures and the profiles: it fits (on every reading), does not fit (on none), or is undecided.",
  });
}

}  // namespace maniac::report
