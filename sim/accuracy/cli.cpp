// `maniac bench accuracy` (run time against error: the work-precision sweep,
// its single runs, its report), `maniac bench jobs` (a job list on a local
// pool, and the merge of its results) and `maniac bench skip` (what each
// optional feature costs, on against off, in one run).
#include <fmt/core.h>

#include <filesystem>
#include <memory>

#include "emulator/files/atomic_file.hpp"
#include "emulator/cli.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/files/outputs.hpp"
#include "sim/accuracy/job.hpp"
#include "sim/accuracy/jobs.hpp"
#include "sim/accuracy/report.hpp"
#include "sim/accuracy/skip.hpp"
#include "sim/accuracy/sweep.hpp"
#include "sim/scene.hpp"

namespace maniac {

namespace {

jobs::PoolResult run_list(const std::string& list, int workers, bool resume) {
  const auto js = jobs::read_job_list(list);
  jobs::PoolOptions po;
  po.workers = workers;
  po.resume = resume;
  po.log = [&](const std::string& s) { say_error(fmt::format("{}\n", s)); };
  const auto r = jobs::run_jobs(js, po);
  say_error(fmt::format("{}: {} ran, {} skipped (result present), {} failed\n", list, r.ran, r.skipped, r.failed));
  for (const auto& f : r.failures) say_error(fmt::format("  {}: {}\n", list, f));
  return r;
}

// Every output checked before any work, written together at the end (emulator/files/outputs.hpp).
void merge_to(const std::string& dir, const std::string& out) {
  Outputs outputs;
  outputs.check(out);
  outputs.put(out, jobs::merge_results(dir, out));
  outputs.commit();
}

void register_jobs(CLI::App& bench) {
  CLI::App* jobs_cmd = bench.add_subcommand("jobs", "Run a job list on a local pool of processes, merge result files (docs/jobs.md)");
  jobs_cmd->require_subcommand(1);
  struct RunOpts {
    std::string list;
    int workers = 2;
    bool again = false;
  };
  auto ro = std::make_shared<RunOpts>();
  CLI::App* run = jobs_cmd->add_subcommand("run", "Run every line of LIST (skipping jobs whose result file exists)");
  run->add_option("list", ro->list, "The job list: one maniac command a line")->required();
  run->add_option("-j,--jobs", ro->workers, "Worker processes")->check(CLI::Range(1, 256));
  run->add_flag("--again", ro->again, "Run jobs whose result file exists too");
  run->callback([ro] {
    guarded("bench jobs run", [&] {
      const jobs::PoolResult r = run_list(ro->list, ro->workers, !ro->again);
      if (r.interrupted) {
        say_error(fmt::format("{}: interrupted: the running jobs were stopped; run the list again to go on\n", ro->list));
        exit_with(kExitInterrupted);
      }
      if (r.failed > 0) exit_with(1);
    });
  });
  auto mo = std::make_shared<std::pair<std::string, std::string>>();
  CLI::App* merge = jobs_cmd->add_subcommand("merge", "Merge the result files (*.jsonl) of DIR in name order");
  merge->add_option("dir", mo->first, "The folder of result files")->required();
  merge->add_option("-o,--out", mo->second, "The merged file")->required();
  merge->callback([mo] { guarded("bench jobs merge", [&] { merge_to(mo->first, mo->second); }); });
}

void register_accuracy(CLI::App& bench) {
  CLI::App* acc = bench.add_subcommand("accuracy", "Run time against error: work-precision diagrams and tables");
  struct AllOpts {
    std::string sweep = "full", dir = "out/accuracy";
    int workers = 2;
  };
  auto all = std::make_shared<AllOpts>();
  acc->add_option("--sweep", all->sweep, "full (minutes) or ci (the reduced sweep)")->check(CLI::IsMember({"full", "ci"}));
  acc->add_option("--dir", all->dir, "Where the job list, results, references and diagrams go");
  acc->add_option("-j,--jobs", all->workers, "Worker processes")->check(CLI::Range(1, 256));
  acc->callback([acc, all] {
    if (!acc->get_subcommands().empty()) return;
    guarded("bench accuracy", [&] {
      const std::string list = all->dir + "/jobs.txt", merged = all->dir + "/merged.jsonl";
      // The merged results and the report are checked before the sweep and
      // written together after it; the job list, results and references are
      // the sweep's own working files (each written whole, kept to resume).
      Outputs outputs;
      make_output_folder(all->dir, acc->count("--dir") == 0);  // the default, out/accuracy, with its parent
      accuracy::check_report_outputs(all->dir, outputs);
      outputs.check(merged);
      jobs::write_job_list(list, accuracy::sweep_jobs(all->sweep == "ci" ? accuracy::Sweep::Ci : accuracy::Sweep::Full, all->dir,
                                                      all->dir + "/ref"));
      if (run_list(list, all->workers, true).failed > 0) exit_with(1);
      const std::string results = jobs::merge_results(all->dir + "/results", merged);
      const std::string command = fmt::format("maniac bench accuracy --sweep {} --dir {} -j {}", all->sweep, all->dir, all->workers);
      accuracy::write_report(results, merged, all->dir, command, outputs);
      outputs.put(merged, results);
      outputs.commit();
      fmt::print("{}/report.md, {}/work-precision.csv and the diagrams in {}\n", all->dir, all->dir, all->dir);
    });
  });

  auto lo = std::make_shared<AllOpts>();
  auto list_out = std::make_shared<std::string>();
  CLI::App* list = acc->add_subcommand("list", "Write the sweep's job list (run it with bench jobs run, sbatch or parallel)");
  list->add_option("--sweep", lo->sweep, "full or ci")->check(CLI::IsMember({"full", "ci"}));
  list->add_option("--dir", lo->dir, "Where the jobs write results and references");
  list->add_option("-o,--out", *list_out, "The job list file")->required();
  list->callback([lo, list_out] {
    guarded("bench accuracy list", [&] {
      Outputs outputs;
      outputs.check(*list_out);
      jobs::write_job_list(*list_out, accuracy::sweep_jobs(lo->sweep == "ci" ? accuracy::Sweep::Ci : accuracy::Sweep::Full, lo->dir,
                                                           lo->dir + "/ref"));
    });
  });

  auto jo = std::make_shared<accuracy::JobOptions>();
  auto out = std::make_shared<std::string>();
  auto no_positions = std::make_shared<bool>(false);
  CLI::App* run = acc->add_subcommand("run", "One configuration: run it, time it, measure its error; one result line");
  run->add_option("--scene", jo->scene, "Scene file, or the name of one in sim/scenes");
  run->add_option("--set", jo->set, "Override a scene key, KEY=VALUE as in docs/scenes.md (repeatable)");
  run->add_option("--engine", jo->engine, "native (the scene's precision) or emulated (the 40-bit program)")
      ->check(CLI::IsMember({"native", "emulated"}));
  run->add_option("--reference", jo->reference, "same (the job's neighbour rule), exact (k nearest every cycle) or none")
      ->check(CLI::IsMember({"same", "exact", "none"}));
  run->add_option("--time-scale", jo->time_scale, "Sample times scaled by S (a vessel scaled S times)")->check(CLI::Range(1, 1000));
  run->add_option("--at", jo->at, "Base cycles of the E1/E2, centre, moment and front measures")->delimiter(',');
  run->add_option("--label", jo->label, "The point's label in the diagrams");
  run->add_option("--family", jo->family, "The point's family (one colour, one line)");
  run->add_option("--ref-dir", jo->ref_dir, "The reference cache (default: ref/ beside --out)");
  run->add_flag("--no-positions", *no_positions, "Keep no positions (no divergence time; for large N)");
  run->add_option("-o,--out", *out, "The result file (one JSON line)")->required();
  run->callback([jo, out, no_positions] {
    guarded("bench accuracy run", [&] {
      jo->positions = !*no_positions;
      // The result's folder made, parents and all (a job list names a
      // results/ folder of its own under its --dir, and its jobs run in any
      // order on any machine: Slurm, parallel; docs/jobs.md), and the result
      // checked before the run. The one output file whose folder is made.
      const auto parent = std::filesystem::path(*out).parent_path();
      if (!parent.empty()) make_output_folder(parent.string(), true);
      Outputs outputs({sim::resolve_scene_path(jo->scene)});
      outputs.check(*out);
      const auto r = accuracy::run_accuracy_job(*jo, *out);
      outputs.put(*out, accuracy::json_line(r));
      outputs.commit();
    });
  });

  auto rep = std::make_shared<std::pair<std::string, std::string>>();
  CLI::App* report = acc->add_subcommand("report", "Diagrams (PNG), CSV and tables from merged results");
  report->add_option("merged", rep->first, "The merged results (bench jobs merge)")->required();
  report->add_option("--dir", rep->second, "Where the diagrams, CSV and report.md go")->required();
  report->callback([rep] {
    guarded("bench accuracy report", [&] {
      Outputs outputs({rep->first});
      accuracy::check_report_outputs(rep->second, outputs);
      accuracy::write_report(read_file(rep->first), rep->first, rep->second,
                             fmt::format("maniac bench accuracy report {} --dir {}", rep->first, rep->second), outputs);
      outputs.commit();
    });
  });
}

}  // namespace

void register_accuracy_commands(CLI::App& bench) {
  register_accuracy(bench);
  register_jobs(bench);
  accuracy::register_skip_command(bench);
}

}  // namespace maniac
