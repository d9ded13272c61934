// `maniac reproduce`: the report of the 1953 computation.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <memory>

#include "emulator/cli.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/files/outputs.hpp"
#include "sim/report/necessary.hpp"
#include "sim/report/report.hpp"
#include "sim/scene_cli.hpp"

namespace maniac {

namespace {

// The build's version and commit as `maniac --version` prints them, given by
// main (sim/app/version.cmake makes them for the executable alone, so the
// library does not name them: a test linking it has none).
std::string build_version, build_commit;

// Now, as the front matter gives it: 2026-12-17 18:20 UTC.
std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &tm);
  return text;
}

}  // namespace

void set_report_build(const char* version, const char* commit) {
  build_version = version;
  build_commit = commit;
}

// What the job spent, part by part (--timings): each part's host CPU and its
// wall span, then the totals against the job's wall time.
void print_timings(const report::ReportResult& r, double wall, double cpu) {
  fmt::print("{:<72} {:>8} {:>8} {:>8} {:>6}\n", "part of the job", "CPU s", "from s", "to s", "thread");
  double sum = 0;
  for (const report::JobTime& t : r.work) {
    fmt::print("{:<72} {:8.3f} {:8.3f} {:8.3f} {:6}\n", t.what, t.cpu, t.start, t.end, t.thread);
    sum += t.cpu;
  }
  fmt::print("the parts: {:.2f} s of CPU; the process: {:.2f} s of CPU, {:.2f} s wall ({:.2f} cores busy)\n", sum, cpu, wall, cpu / wall);
}

// The job's necessary work, measured now, against what the job took.
void print_necessary(const report::ReportOptions& o, const report::ReportResult& r, double wall, double cpu) {
  const std::vector<report::NecessaryPart> parts = report::necessary_work(o, r);
  fmt::print("\n{:<72} {:>8}\n", "necessary work (measured after the job, on one thread)", "CPU s");
  double total = 0;
  for (const report::NecessaryPart& p : parts) {
    fmt::print("{:<72} {:8.3f}\n", p.what, p.cpu);
    total += p.cpu;
  }
  fmt::print("necessary work: {:.2f} s of CPU; the job: {:.2f} s of CPU ({:.2f}x the necessary), {:.2f} s wall ({:.2f}x the necessary over 2 cores)\n",
             total, cpu, cpu / total, wall, wall / (total / 2));
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void register_report_commands(CLI::App& app) {
  auto o = std::make_shared<report::ReportOptions>();
  auto timings = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "reproduce", "Run every historical program on its scenes under each profile and write DIR/report.md, DIR/report.html (the whole report, its pictures inline) and the pictures");
  cmd->add_option("-o,--out", o->out, "Output folder (default: out), replaced as a whole: it may hold only a report");
  cmd->add_option("--cycles", o->cycles, "Cycles of each run (default: 100)")->check(CLI::Range(1, 100000));
  cmd->add_option("--profile", o->profile, "Machine profile, or all (default)");
  cmd->add_option("-j,--jobs", o->jobs, "Runs at once (default: 2)")->check(CLI::Range(1, 64));
  cmd->add_option("--scene", o->scenes, "A scene of one's own (file, or a name in sim/scenes; repeatable): run by every program that takes it, "
                                        "with its pictures, their CSVs and its rows in the tables")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sim::add_set_option(cmd, o->sets);
  sim::add_snapshot_options(cmd, o->snapshots, o->snapshot_every, 100000,
                            "Write the points of every run under the first profile to DIR every --snapshot-every cycles and at the end "
                            "(DIR/SCENE-PROGRAM-PROFILE.csv, _CCCCCC.vtp and .pvd for ParaView)");
  cmd->add_flag("--timings", *timings, "After the summary line, each part of the job (every run, every reading of the robustness study, the pictures, "
                                       "the text) with its host CPU and wall span; then the job's necessary work, measured after it (each program on each scene once in the "
                                       "emulator's fast loop, its native models once, the readings and the drawing as timed), and the ratios");
  cmd->footer("Example: maniac reproduce --out out\n"
              "         maniac reproduce --out mine --cycles 20 --profile maniac --scene my.toml --set gas.prominence_height=7 --snapshots snap");
  cmd->callback([o, timings] {
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    report::ReportOptions options = *o;
    options.date = utc_now();
    options.version = build_version;
    options.commit = build_commit;
    // A progress bar with the time left, on the terminal only (stderr, so that
    // the summary line on stdout stays clean); redrawn at most ten times a second.
    const bool tty = isatty(STDERR_FILENO) != 0;
    double last_draw = -1;
    if (tty) {
      options.progress = [&](double share, const std::string& what) {
        const double t = elapsed();
        if (t - last_draw < 0.1 && share < 1) return;
        last_draw = t;
        constexpr int kWidth = 30;
        const int filled = static_cast<int>(share * kWidth + 0.5);
        const std::string left = share > 0.02 ? fmt::format("about {:.0f} s left", t / share * (1 - share)) : "estimating";
        say_error(fmt::format("\r\033[K[{}{}] {:3.0f}%  {:.0f} s, {}  ({})", std::string(static_cast<std::size_t>(filled), '#'),
                   std::string(static_cast<std::size_t>(kWidth - filled), '.'), 100 * share, t, left, what));
        std::fflush(stderr);
      };
      say_error(fmt::format("reproduce: starting ..."));
      std::fflush(stderr);
    }
    try {
      // The folder checked before the runs (replace_folder takes it at the end).
      check_replaceable_folder(options.out, report::is_report_file);
      const report::ReportResult r = report::make_report(options);
      if (tty) say_error(fmt::format("\r\033[K"));
      const double wall = elapsed();
      fmt::print("wrote {} and {} ({} files) in {:.1f} s; emulator against the 40-bit model: {} words differ\n", r.files[0], r.files[1], r.files.size(),
                 wall, r.differing_words);
      if (*timings) {
        const double cpu = process_cpu_seconds();
        print_timings(r, wall, cpu);
        print_necessary(options, r, wall, cpu);
      }
      if (r.differing_words != 0) exit_with(1);
      if (r.stopped) exit_with(3);
    } catch (const CLI::Error&) {
      throw;
    } catch (const InputError& e) {
      if (tty) say_error(fmt::format("\n"));
      say_error(fmt::format("{}\n", e.what()));
      exit_with(kExitBadInput);  // 1 for bad input and unwritable outputs
    } catch (const std::runtime_error& e) {
      if (tty) say_error(fmt::format("\n"));
      say_error(fmt::format("maniac reproduce: {}\n", e.what()));
      exit_with(kExitBadInput);  // 1 for bad input and unwritable outputs
    }
  });
}

}  // namespace maniac
