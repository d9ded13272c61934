#include "sim/report/report.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/outputs.hpp"
#include "emulator/orders.hpp"
#include "emulator/profile.hpp"
#include "sim/report/robustness.hpp"
#include "sim/report/sections.hpp"

namespace maniac::report {

namespace {

using namespace maniac::sim;

const std::vector<int> kSnapshotCycles = {0, 12, 24, 36, 100};

// A run stopped because another failed (or the caller's progress threw).
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

// The runs, `jobs` at a time (each run is independent). The first failure
// cancels the rest at their next cycle and is rethrown.
std::vector<Run> run_all(const std::vector<RunRequest>& work, const ReportOptions& o) {
  std::vector<Run> runs(work.size());
  std::vector<std::exception_ptr> errors(work.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> cancel{false};
  std::mutex progress_mutex;
  double total = 0, done = 0;
  for (const RunRequest& q : work) total += run_cost(q);
  const auto worker = [&] {
    for (std::size_t i; (i = next++) < work.size() && !cancel;) {
      RunRequest q = work[i];
      const std::string what = fmt::format("{} ({})", q.scene, q.profile);
      q.advance = [&](double units) {
        if (cancel) throw Cancelled();
        std::lock_guard<std::mutex> lock(progress_mutex);
        done += units;
        if (o.progress) o.progress(std::min(1.0, done / total), what);
      };
      try {
        runs[i] = execute(q);
      } catch (...) {
        errors[i] = std::current_exception();
        cancel = true;
      }
    }
  };
  std::vector<std::thread> pool;
  const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(work.size())));
  for (int t = 1; t < jobs; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  // The first real failure, not a run cancelled because of it.
  for (const auto& e : errors) {
    if (!e) continue;
    try {
      std::rethrow_exception(e);
    } catch (const Cancelled&) {
    } catch (...) {
      throw;
    }
  }
  return runs;
}

}  // namespace

const Run& ReportInput::find(const std::string& scene, const std::string& profile) const {
  for (const Run& r : runs)
    if (r.scene_name == scene && r.profile == profile) return r;
  throw std::logic_error("the report has no run of " + scene + " under " + profile);
}

ReportResult make_report(const ReportOptions& o) {
  ReportInput in{o, profile_list(o.profile), {}, {}};  // a bad profile name fails before any work
  for (int c : kSnapshotCycles)
    if (c <= o.cycles) in.snapshot_cycles.push_back(c);
  if (o.cycles < kSnapshotCycles.back()) in.snapshot_cycles.push_back(o.cycles);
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
  in.runs = run_all(work, o);

  // The pictures, then the text that shows them.
  std::vector<Picture> pictures = figure1_pictures(in);
  const std::vector<Picture> time = time_pictures(in);
  pictures.insert(pictures.end(), time.begin(), time.end());
  std::map<std::string, int> tangled;
  const std::vector<Picture> gas = gas_pictures(in, tangled);
  pictures.insert(pictures.end(), gas.begin(), gas.end());

  ReportResult result;
  Document doc;
  doc.title = "The 1953 computation on an emulated MANIAC I";
  doc.heading(1, doc.title);
  std::vector<std::string> programs;
  for (const HistoricalProgram* p : historical_programs())
    programs.push_back(fmt::format("the {} (asm/programs/{}) on {}", p->info().title, p->info().source, fmt::join(p->info().scenes, ", ")));
  doc.paragraph(fmt::format("Produced by `maniac reproduce --cycles {} --profile {}`: {}; each run on the emulator under each profile ({}) for "
                            "{} cycles, beside the native 40-bit model (word for word) and the double-precision reference.",
                            o.cycles, o.profile, fmt::join(programs, "; "), fmt::join(in.profiles, ", "), o.cycles));
  machine_time_section(in, doc, result);
  inference_section(in, doc, result);
  figure1_section(in, doc, pictures, result);
  {
    RobustnessOptions ro;
    ro.threads = std::max(1, o.jobs);
    ro.command = "maniac reproduce (reduced; maniac bench robustness for the full study)";
    robustness_section(study_robustness(ro), doc);
  }
  gas_section(in, doc, tangled);
  comparison_section(in, doc, result);
  memory_section(in, doc);
  doc.heading(2, "Files");
  std::vector<std::string> listed = {"report.md, and report.html: the same, the pictures inline"};
  for (const Picture& p : pictures) listed.push_back(fmt::format("[{}]({}) ({} x {})", p.name, p.name, p.width, p.height));
  doc.list(listed);

  std::map<std::string, std::string> by_name;
  for (const Picture& p : pictures) by_name[p.name] = p.png;
  const std::string md = to_markdown(doc), html = to_html(doc, by_name);

  // Everything is made; now the folder, as a whole: written beside the old
  // one and swapped in, so that a kill leaves the old report or the new one
  // (emulator/files/outputs.hpp, replace_folder).
  const auto path = [&](const std::string& name) { return (std::filesystem::path(o.out) / name).string(); };
  std::vector<std::pair<std::string, std::string>> files;
  for (const Picture& p : pictures) {
    files.emplace_back(p.name, p.png);
    result.files.push_back(path(p.name));
    result.images.push_back({p.name, p.width, p.height});
  }
  files.emplace_back("report.html", html);
  files.emplace_back("report.md", md);
  replace_folder(o.out, files);
  result.files.insert(result.files.begin(), {path("report.md"), path("report.html")});
  result.markdown = md;
  return result;
}

}  // namespace maniac::report
