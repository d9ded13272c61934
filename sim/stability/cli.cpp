// `maniac bench stability`: numerical stability under stress: long runs, time step, close encounters, ensembles, faults.
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <sstream>

#include "emulator/files/atomic_file.hpp"
#include "emulator/cli.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/files/outputs.hpp"
#include "sim/report/robustness.hpp"
#include "sim/stability/report.hpp"

namespace maniac {

namespace {

struct StabilityArgs {
  bool quick = false;
  std::string out = "out/stability";
  std::string cases;
  int threads = 2;
  int emulated_cycles = -1;
};

std::vector<std::string> split_cases(const std::string& list) {
  if (list.empty()) return sim::stability::kCases;
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string c; std::getline(in, c, ',');) {
    if (std::find(sim::stability::kCases.begin(), sim::stability::kCases.end(), c) == sim::stability::kCases.end()) {
      std::string known;
      for (const auto& k : sim::stability::kCases) known += (known.empty() ? "" : ", ") + k;
      throw CLI::ValidationError("--cases", fmt::format("unknown case '{}' (expected some of: {})", c, known));
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace

// `maniac bench robustness`: LA-1557's statements over every plausible reading.
void register_robustness_command(CLI::App& bench) {
  struct Args {
    bool quick = false;
    std::string out = "out/robustness";
    int threads = 2;
    double flow_time = 0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = bench.add_subcommand("robustness", "LA-1557's statements over every plausible reading of the method: DIR/robustness.md");
  cmd->add_flag("--quick", a->quick, "The reduced version (each factor varied alone about the default, t = 6.25)");
  cmd->add_option("--out", a->out, "Output folder (default: out/robustness)");
  cmd->add_option("-j,--threads", a->threads, "Runs at once (default: 2)")->check(CLI::Range(1, 64));
  cmd->add_option("--flow-time", a->flow_time, "Flow time of every run (default: 12.5, --quick 6.25)")->check(CLI::Range(2.5, 100.0));
  cmd->callback([a, cmd] {
    report::RobustnessOptions o;
    o.full = !a->quick;
    o.threads = a->threads;
    o.flow_time = a->flow_time;
    o.command = "maniac bench robustness";
    if (a->quick) o.command += " --quick";
    if (a->flow_time > 0) o.command += fmt::format(" --flow-time {}", a->flow_time);
    guarded("bench robustness", [&] {
      // Checked before the study, written at its end (emulator/files/outputs.hpp).
      Outputs outputs;
      make_output_folder(a->out, cmd->count("--out") == 0);  // the default, out/..., with its parent
      outputs.check(a->out + "/robustness.md");
      const report::Robustness r = report::study_robustness(o);
      outputs.put(a->out + "/robustness.md", report::robustness_markdown(r));
      outputs.commit();
      fmt::print("wrote {}/robustness.md ({} readings)\n", a->out, r.runs.size());
    });
  });
}

void register_stability_commands(CLI::App& bench) {
  register_robustness_command(bench);
  auto a = std::make_shared<StabilityArgs>();
  CLI::App* cmd = bench.add_subcommand("stability", "Stability under stress: every case of docs/stability.md, written to DIR/stability.md with its plots");
  cmd->add_flag("--quick", a->quick, "The reduced version (CI): fewer cycles, members, rates");
  cmd->add_option("-o,--out", a->out, "Output folder (default: out/stability)");
  cmd->add_option("--cases", a->cases, "Comma-separated cases (default: all): long, step, encounter, sensitivity, symmetry, stale, jacobian, faults");
  cmd->add_option("-j,--jobs,--threads", a->threads, "Runs at once (default: 2)")->check(CLI::Range(1, 64));
  cmd->add_option("--emulated-cycles", a->emulated_cycles,
                  "Cycles of the long run on the emulator (default: 10000, --quick 20; 0: none)")
      ->check(CLI::Range(0, 1000000));
  cmd->callback([a, cmd] {
    const std::vector<std::string> cases = split_cases(a->cases);
    sim::stability::Options o;
    o.quick = a->quick;
    o.threads = a->threads;
    const int emulated = a->emulated_cycles >= 0 ? a->emulated_cycles : (a->quick ? 20 : 10000);
    std::string command = "maniac bench stability";
    if (a->quick) command += " --quick";
    if (!a->cases.empty()) command += " --cases " + a->cases;
    if (a->emulated_cycles >= 0) command += fmt::format(" --emulated-cycles {}", a->emulated_cycles);
    guarded("bench stability", [&] {
      // The folder and the report checked before the runs; the report and
      // its plots written together at the end (emulator/files/outputs.hpp).
      Outputs outputs;
      make_output_folder(a->out, cmd->count("--out") == 0);  // the default, out/..., with its parent
      outputs.check(a->out + "/stability.md");
      const sim::stability::StabilityReport r = sim::stability::make_stability_report(o, cases, command, emulated);
      for (const auto& [name, bytes] : r.files) {
        outputs.check(a->out + "/" + name);
        outputs.put(a->out + "/" + name, bytes);
      }
      outputs.put(a->out + "/stability.md", r.markdown);
      outputs.commit();
      fmt::print("wrote {}/stability.md and {} plots\n", a->out, r.files.size());
      for (const auto& f : r.failures) say_error(fmt::format("stability: {}\n", f));
      if (!r.failures.empty()) exit_with(1);
    });
  });
}

}  // namespace maniac
