#include "sim/report/report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iterator>
#include <map>
#include <mutex>
#include <thread>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/outputs.hpp"
#include "emulator/orders.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/profile.hpp"
#include "sim/snapshots.hpp"
#include "sim/report/figure_data.hpp"
#include "sim/report/gas.hpp"
#include "sim/report/own_scenes.hpp"
#include "sim/report/pool.hpp"
#include "sim/report/robustness.hpp"
#include "sim/report/sections.hpp"

namespace maniac::report {

namespace {

using namespace maniac::sim;

// A run stopped because another failed (or the caller's progress threw).
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

// A double-precision cycle of problem 1 or 2 (a robustness reading's step)
// against a cycle of the straightforward neighbour program on the emulator,
// run_cost's unit: a reading's CPU over its cycles against a neighbour run's
// over its 101 (`maniac reproduce --timings`) was 0.012 on 738a6bb and 0.005
// once the double model's search got cheaper; it grows again as the emulated
// run gets cheaper. Only the order of the jobs depends on it.
constexpr double kDoubleCycleCost = 0.012;

// The output folder can be made or replaced: checked before any run, so that
// a bad --out costs nothing. The new report is made beside it (replace_folder),
// so its parent must take a new folder: one is made there and removed.
void check_out_folder(const std::string& out) {
  namespace fs = std::filesystem;
  const auto fail = [&](const std::string& why) { throw std::runtime_error(fmt::format("--out {}: {}", out, why)); };
  fs::path dir = fs::path(out).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  std::error_code ec;
  const auto status = fs::symlink_status(dir, ec);
  if (fs::exists(status) && !fs::is_directory(status)) fail("it is a file, not a folder (expected a folder the report can make or replace)");
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  if (!fs::exists(parent, ec)) fail(fmt::format("the folder {} does not exist (expected the report's folder in one that does)", parent.string()));
  if (!fs::is_directory(parent, ec)) fail(fmt::format("{} is not a folder (expected the report's folder in one)", parent.string()));
  std::string probe = (parent / ".maniac-check-XXXXXX").string();
  if (::mkdtemp(probe.data()) == nullptr)
    fail(fmt::format("cannot make a folder in {}: {} (expected a folder this user can write)", parent.string(), std::strerror(errno)));
  ::rmdir(probe.c_str());
}

}  // namespace

const Run& ReportInput::find(const std::string& scene, const std::string& profile) const {
  for (const Run& r : runs)
    if (r.scene_name == scene && r.profile == profile) return r;
  throw std::logic_error("the report has no run of " + scene + " under " + profile);
}

bool is_report_file(const std::string& name) {
  const auto ends = [&](const char* tail) { return name.size() > 4 && name.compare(name.size() - 4, 4, tail) == 0; };
  return name == "report.md" || name == "report.html" || ends(".png") || ends(".csv");
}

std::vector<int> snapshot_cycles(int cycles) {
  std::vector<int> out;
  for (int c : {0, 12, 24, 36, 100})
    if (c <= cycles) out.push_back(c);
  if ((out.empty() || out.back() != cycles) && cycles >= 0 && cycles < 100) out.push_back(cycles);  // and the last, once
  return out;
}

ReportResult make_report(const ReportOptions& o) {
  // Each part of the job timed: the pool's jobs by their threads, the rest by this one.
  ReportResult result;
  const double origin = steady_seconds();
  double cpu = thread_cpu_seconds(), wall = 0;
  const auto part = [&](const char* what) {
    const double c = thread_cpu_seconds(), w = steady_seconds() - origin;
    result.work.push_back({what, c - cpu, wall, w, 0});
    cpu = c, wall = w;
  };
  ReportInput in{o, profile_list(o.profile), {}, {}};  // a bad profile name fails before any work
  check_out_folder(o.out);                            // so does a folder that cannot be written
  in.snapshot_cycles = snapshot_cycles(o.cycles);
  std::vector<RunRequest> work;
  for (const std::string& p : in.profiles)
    for (const HistoricalProgram* program : historical_programs())
      for (const std::string& s : program->info().scenes) {
        RunRequest q;
        q.program = program->info().name;
        q.scene = s;
        q.profile = p;
        q.cycles = o.cycles;
        // The gas is the same under every profile (the words match the model's): pictures from the first.
        if (p == in.profiles.front()) q.snapshot_cycles = in.snapshot_cycles;
        work.push_back(q);
      }
  std::vector<OwnScene> own = own_scene_runs(o, in.profiles, in.snapshot_cycles, work);
  // A snapshot series for each run under the first profile, its files checked before any run.
  Outputs snapshot_files({o.out});
  std::deque<SnapshotSeries> series;
  if (!o.snapshots.empty() && std::filesystem::path(o.snapshots).lexically_normal() == std::filesystem::path(o.out).lexically_normal())
    throw std::runtime_error("cannot write the snapshots to " + o.snapshots + ": it is the report's folder, which is replaced whole (expected another folder)");
  if (!o.snapshots.empty())
    for (RunRequest& q : work) {
      if (q.profile != in.profiles.front()) continue;
      const Scene scene = load_scene(resolve_scene_path(q.scene), q.sets);
      series.emplace_back(snapshot_files, o.snapshots, o.snapshot_every, fmt::format("{}-{}-{}", scene.name, q.program, q.profile),
                          snapshot_time_step(scene), 0, o.cycles);
      q.series = &series.back();
    }
  const std::size_t first_native = series.size();
  for (const OwnScene& s : own)
    if (s.native && !o.snapshots.empty())
      series.emplace_back(snapshot_files, o.snapshots, o.snapshot_every, s.scene.name + "-native", snapshot_time_step(s.scene), 0, o.cycles);
  // Every run and every reading of the robustness study (reduced) are
  // independent jobs: one pool, the costliest first.
  RobustnessOptions ro;
  ro.command = "maniac reproduce (reduced; maniac bench robustness for the full study)";
  RobustnessStudy study(ro);
  in.runs.resize(work.size());
  std::vector<Job> jobs;
  std::atomic<bool> cancel{false};
  std::mutex progress_mutex;
  double total = 0, done = 0;
  for (std::size_t i = 0; i < work.size(); ++i) {
    const std::string what = fmt::format("{} ({})", work[i].scene, work[i].profile);
    const double cost = run_cost(work[i]);
    total += cost;
    jobs.push_back({work[i].program.empty() ? what : fmt::format("{}: {}", work[i].program, what), cost, [&, i, what] {
                      RunRequest q = work[i];
                      q.advance = [&](double units) {
                        if (cancel) throw Cancelled();
                        std::lock_guard<std::mutex> lock(progress_mutex);
                        done += units;
                        if (o.progress) o.progress(std::min(1.0, done / total), what);
                      };
                      in.runs[i] = execute(q);
                    }});
  }
  for (std::size_t k = 0; k < study.readings(); ++k)
    jobs.push_back({fmt::format("robustness reading {}", k + 1), kDoubleCycleCost * study.cycles(k), [&study, k] { study.run(k); }});
  part("setting up the runs");
  const std::vector<JobTime> ran = run_jobs(std::move(jobs), o.jobs, cancel, origin, holds<Cancelled>);
  result.work.insert(result.work.end(), ran.begin(), ran.end());
  cpu = thread_cpu_seconds(), wall = steady_seconds() - origin;
  const Robustness robustness = study.finish();
  // A scene no program runs: its picture from the native reference.
  std::vector<Picture> native;
  std::vector<std::string> native_keys;  // what each native picture's sides, lines and colours mean
  std::size_t next_series = first_native;
  for (OwnScene& s : own) {
    if (!s.native) continue;
    SnapshotSeries* ss = o.snapshots.empty() ? nullptr : &series[next_series++];
    const std::vector<Snapshot> snaps = native_snapshots(s, o.cycles, in.snapshot_cycles, ss);
    if (snaps.empty()) continue;
    const PictureFrame frame = program_for(s.scene).frame(s.scene);
    const GasPicture g = render_gas(s.scene, frame, {}, snaps, fmt::format("{}: the native reference's points (no historical program runs it)", s.scene.name));
    native.push_back({fmt::format("gas-{}.png", s.scene.name), g.png, g.width, g.height, figure_csv(snaps)});
    native_keys.push_back(gas_key(frame));
  }
  for (SnapshotSeries& s : series) s.finish();
  part("the robustness study's summary, the native pictures and the snapshots");

  // The pictures, then the text that shows them.
  // Each picture is independent of the others: jobs again (a scene's gas
  // picture is the costliest), put together in the report's order.
  const std::vector<const Run*> shown = gas_scenes(in);
  std::vector<Picture> figure1, time, plots, gas(shown.size());
  std::vector<int> tangles(shown.size(), -1);
  std::vector<Job> drawing = {{"the pictures: Figure 1", 2, [&] { figure1 = figure1_pictures(in, robustness); }},
                              {"the pictures: machine time", 2, [&] { time = time_pictures(in); }},
                              {"the pictures: neighbour changes and deviation", 1, [&] { plots = gas_plots(in); }}};
  for (std::size_t k = 0; k < shown.size(); ++k)
    drawing.push_back({fmt::format("the pictures: the gas of {}", shown[k]->scene_name), 4, [&, k] { gas[k] = gas_picture(*shown[k], tangles[k]); }});
  std::atomic<bool> no_cancel{false};
  const std::vector<JobTime> drawn = run_jobs(std::move(drawing), o.jobs, no_cancel, origin, [](const std::exception_ptr&) { return false; });
  result.work.insert(result.work.end(), drawn.begin(), drawn.end());
  cpu = thread_cpu_seconds(), wall = steady_seconds() - origin;
  std::vector<Picture> pictures = figure1;
  pictures.insert(pictures.end(), native.begin(), native.end());
  pictures.insert(pictures.end(), time.begin(), time.end());
  std::map<std::string, int> tangled;
  for (std::size_t k = 0; k < shown.size(); ++k) {
    pictures.push_back(std::move(gas[k]));
    if (tangles[k] >= 0) tangled[shown[k]->scene_name] = tangles[k];
  }
  pictures.insert(pictures.end(), plots.begin(), plots.end());

  // The sections first, into the body: the front matter's findings are made from their numbers.
  Document body;
  std::vector<std::string> programs;
  for (const HistoricalProgram* p : historical_programs())
    programs.push_back(fmt::format("the {} (asm/programs/{}) on {}", p->info().title, p->info().source, fmt::join(p->info().scenes, ", ")));
  body.heading(2, "What was run");
  body.paragraph(fmt::format("{}; each run on the emulator under each profile ({}) for {} cycles, beside the native 40-bit model (word for "
                             "word) and the double-precision reference.",
                             fmt::join(programs, "; "), fmt::join(in.profiles, ", "), o.cycles));
  if (!own.empty()) {
    body.paragraph("Scenes given with `--scene`, beside the report's own (their rows and pictures follow the report's):");
    std::vector<std::string> notes;
    for (const OwnScene& s : own) notes.push_back(s.note);
    body.list(notes);
    for (std::size_t k = 0; k < native.size(); ++k)
      body.figure(fmt::format("{}: the native reference's points at cycles {}; {}", native[k].name, fmt::join(in.snapshot_cycles, ", "), native_keys[k]),
                  native[k].name);
  }
  machine_time_section(in, body, result);
  inference_section(in, body, result);
  figure1_section(in, body, pictures, robustness, result);
  robustness_section(robustness, body);
  gas_section(in, body, tangled);
  comparison_section(in, body, result);
  memory_section(in, body);
  glossary_section(body);
  body.heading(2, "Files");
  std::vector<std::string> listed = {"report.md, and report.html: the same, with every picture inline (report.html alone is the whole report)"};
  for (const Picture& p : pictures)
    listed.push_back(fmt::format("[{}]({}) ({} x {}), its numbers [{}]({})", p.name, p.name, p.width, p.height, csv_name(p.name), csv_name(p.name)));
  body.list(listed);

  Document doc;
  doc.title = "The 1953 Ulam-Pasta gas computation on an emulated MANIAC I";
  result.findings = findings_lines(result, robustness, in.profiles.front());
  front_section(o, result.findings, doc);
  doc.blocks.insert(doc.blocks.end(), std::make_move_iterator(body.blocks.begin()), std::make_move_iterator(body.blocks.end()));

  std::map<std::string, std::string> by_name;
  for (const Picture& p : pictures) by_name[p.name] = p.png;
  const std::string md = to_markdown(doc), html = to_html(doc, by_name);
  part("the text (sections, report.md, report.html)");

  // Everything is made; now the folder, as a whole: written beside the old
  // one and swapped in, so that a kill leaves the old report or the new one
  // (emulator/files/outputs.hpp, replace_folder).
  const auto path = [&](const std::string& name) { return (std::filesystem::path(o.out) / name).string(); };
  std::vector<std::pair<std::string, std::string>> files;
  for (const Picture& p : pictures) {
    files.emplace_back(p.name, p.png);
    files.emplace_back(csv_name(p.name), p.csv);
    result.files.push_back(path(p.name));
    result.files.push_back(path(csv_name(p.name)));
    result.images.push_back({p.name, p.width, p.height});
  }
  files.emplace_back("report.html", html);
  files.emplace_back("report.md", md);
  replace_folder(o.out, files, is_report_file);
  snapshot_files.commit();
  part("writing the files");
  result.files.insert(result.files.begin(), {path("report.md"), path("report.html")});
  result.markdown = md;
  result.document = std::move(doc);
  return result;
}

}  // namespace maniac::report
