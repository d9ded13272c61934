// A job list: sweeps and ensembles written as many independent runs, one
// `maniac ...` command line a line, each writing one result file named by its
// --out option. The same list runs on a local pool of worker processes
// (`maniac bench jobs run LIST -j N`), as a Slurm job array (task N runs line
// N: sim/accuracy/jobs.sbatch) or under GNU parallel (`parallel < LIST`), and
// `maniac bench jobs merge DIR` gives the same merged file whichever ran it.
// docs/jobs.md describes it for users.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "emulator/files/input_error.hpp"

namespace maniac::jobs {

// One line of a job list.
struct Job {
  int line = 0;                   // 1-based: the Slurm array task that runs it
  std::string text;               // the line as written
  std::vector<std::string> args;  // its words: args[0] is "maniac"
  std::string out;                // the value of its --out option: the result file
};

// Splits a command line as a POSIX shell splits plain words: blanks separate,
// '...' and "..." quote (with \" and \\ inside double quotes). Nothing is
// expanded: a line that needs $, `, *, ?, ;, |, &, <, >, ( or ) unquoted is an
// error, so the shell (Slurm, parallel) and the pool see the same words.
std::vector<std::string> split_command(const std::string& line, const Location& where);
// The inverse: words quoted where the shell needs it.
std::string format_command(const std::vector<std::string>& args);

// Reads a list. Every line is a job (no blank or comment lines, so that line N
// is array task N). Throws InputError naming the file, line and column for bad
// quoting, a line that is not a `maniac` command, a missing --out, or two jobs
// writing one result file.
std::vector<Job> parse_job_list(const std::string& text, const std::string& file);
std::vector<Job> read_job_list(const std::string& path);
// Writes a list (what a sweep's generator produces), atomically.
void write_job_list(const std::string& path, const std::vector<std::vector<std::string>>& commands);

struct PoolOptions {
  int workers = 2;
  std::string program;  // the executable for "maniac"; empty: this process's own binary
  bool resume = true;   // a job whose result file exists is skipped (a rerun resumes)
  std::function<void(const std::string&)> log;  // one line per finished job; may be empty
};

struct PoolResult {
  int ran = 0, skipped = 0, failed = 0;
  bool interrupted = false;  // SIGINT or SIGTERM: the running jobs were stopped, no more started
  std::vector<std::string> failures;  // "LIST:LINE: exit code C: COMMAND"
};

// Runs the jobs on `workers` child processes, taking them in list order as
// workers become free. A failed job is reported and the others still run.
PoolResult run_jobs(const std::vector<Job>& jobs, const PoolOptions& options);

// Runs one job as a child process and waits for it; returns its exit code
// (128 + signal when it was killed).
int run_job(const Job& job, const std::string& program);

// The path of this process's own binary (/proc/self/exe resolved).
std::string own_program();

// Every result file (*.jsonl) directly in `dir`, in byte order of their names,
// except `skip` (the merged file itself when it is written there).
std::vector<std::string> result_files(const std::string& dir, const std::string& skip = {});
// Their lines, concatenated in that order: the same files give the same text,
// however the jobs were run and in whatever order they finished. A file that
// does not end in a newline is an error (a half-written result).
std::string merge_results(const std::string& dir, const std::string& skip = {});

}  // namespace maniac::jobs
