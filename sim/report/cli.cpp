// `maniac reproduce`: the report of the 1953 computation.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "emulator/cli.hpp"
#include "emulator/files/input_error.hpp"
#include "sim/report/report.hpp"

namespace maniac {

void register_report_commands(CLI::App& app) {
  auto o = std::make_shared<report::ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce", "Run problem 1, problem 2 and the Jacobian scene on the emulator under each profile and write DIR/report.md, DIR/report.html and their figures");
  cmd->add_option("-o,--out", o->out, "Output folder (default: out), replaced as a whole: it may hold only a report");
  cmd->add_option("--cycles", o->cycles, "Cycles of each run (default: 100)")->check(CLI::Range(1, 100000));
  cmd->add_option("--profile", o->profile, "Machine profile, or all (default)");
  cmd->add_option("-j,--jobs", o->jobs, "Runs at once (default: 2)")->check(CLI::Range(1, 64));
  cmd->callback([o] {
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    report::ReportOptions options = *o;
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
        fmt::print(stderr, "\r\033[K[{}{}] {:3.0f}%  {:.0f} s, {}  ({})", std::string(static_cast<std::size_t>(filled), '#'),
                   std::string(static_cast<std::size_t>(kWidth - filled), '.'), 100 * share, t, left, what);
        std::fflush(stderr);
      };
      fmt::print(stderr, "reproduce: starting ...");
      std::fflush(stderr);
    }
    try {
      const report::ReportResult r = report::make_report(options);
      if (tty) fmt::print(stderr, "\r\033[K");
      fmt::print("wrote {} and {} ({} files) in {:.1f} s; emulator against the 40-bit model: {} words differ\n", r.files[0], r.files[1], r.files.size(),
                 elapsed(), r.differing_words);
      if (r.differing_words != 0) exit_with(1);
      if (r.stopped) exit_with(3);
    } catch (const CLI::Error&) {
      throw;
    } catch (const InputError& e) {
      if (tty) fmt::print(stderr, "\n");
      say_error(fmt::format("{}\n", e.what()));
      exit_with(kExitBadInput);  // 1 for bad input and unwritable outputs
    } catch (const std::runtime_error& e) {
      if (tty) fmt::print(stderr, "\n");
      say_error(fmt::format("{}\n", e.what()));
      exit_with(kExitBadInput);  // 1 for bad input and unwritable outputs
    }
  });
}

}  // namespace maniac
