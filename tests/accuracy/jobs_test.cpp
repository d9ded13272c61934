// The job list: reading, quoting, the local pool (resume, failures) and the merge.
#include "sim/accuracy/jobs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "emulator/files/atomic_file.hpp"

namespace maniac::jobs {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("maniac-jobs-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(JobList, SplitsLikeTheShell) {
  const Location at{"l", 1, 0};
  EXPECT_EQ(split_command("maniac  a 'b c' \"d \\\"e\\\"\" f'g'h", at),
            (std::vector<std::string>{"maniac", "a", "b c", "d \"e\"", "fgh"}));
  const std::vector<std::string> words = {"maniac", "--set", "neighbours.metric=\"euclidean\"", "--label", "it's 1/16", "x[0]"};
  EXPECT_EQ(split_command(format_command(words), at), words);
}

TEST(JobList, RefusesWhatAShellWouldExpand) {
  for (const char* bad : {"maniac $HOME --out x", "maniac a; rm x --out y", "maniac \"$X\" --out y", "maniac 'open --out x"}) {
    try {
      split_command(bad, {"list", 3, 0});
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().line, 3);
      EXPECT_GT(e.where().column, 0) << bad;
    }
  }
}

TEST(JobList, EveryLineIsAJobWithItsOwnResultFile) {
  const auto jobs = parse_job_list("maniac a --out r/1.jsonl\nmaniac b --out=r/2.jsonl\n", "list");
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[1].line, 2);
  EXPECT_EQ(jobs[1].out, "r/2.jsonl");
  auto line_of_error = [](const std::string& text) {
    try {
      parse_job_list(text, "list");
    } catch (const InputError& e) {
      return e.where().line;
    }
    return 0;
  };
  EXPECT_EQ(line_of_error("maniac a --out x\n\nmaniac b --out y\n"), 2);           // blank: line N must be task N
  EXPECT_EQ(line_of_error("maniac a --out x\nls --out y\n"), 2);                    // not maniac
  EXPECT_EQ(line_of_error("maniac a\n"), 1);                                        // no result file
  EXPECT_EQ(line_of_error("maniac a --out x\nmaniac b --out y\nmaniac c --out x\n"), 3);  // one file, two jobs
}

// The pool runs cheap jobs of the real binary: each merges a folder with one
// file into its result.
TEST(JobPool, RunsResumesAndReportsFailures) {
  const fs::path d = fresh_dir("pool");
  fs::create_directories(d / "in");
  write_file_atomically((d / "in" / "a.jsonl").string(), "{\"x\":1}\n");
  std::vector<std::vector<std::string>> cmds;
  for (int i = 0; i < 5; ++i)
    cmds.push_back({"maniac", "bench", "jobs", "merge", (d / "in").string(), "--out", (d / "out" / (std::to_string(i) + ".jsonl")).string()});
  cmds.push_back({"maniac", "bench", "jobs", "merge", (d / "missing").string(), "--out", (d / "out" / "bad.jsonl").string()});
  write_job_list((d / "list").string(), cmds);
  const auto jobs = read_job_list((d / "list").string());
  PoolOptions po;
  po.workers = 3;
  po.program = MANIAC_BINARY;
  const PoolResult first = run_jobs(jobs, po);
  EXPECT_EQ(first.ran, 5);
  EXPECT_EQ(first.failed, 1);
  ASSERT_EQ(first.failures.size(), 1u);
  EXPECT_NE(first.failures[0].find("line 6"), std::string::npos) << first.failures[0];
  EXPECT_EQ(read_file((d / "out" / "3.jsonl").string()), "{\"x\":1}\n");
  const PoolResult again = run_jobs(jobs, po);  // a rerun resumes: only the failed job runs again
  EXPECT_EQ(again.skipped, 5);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.failed, 1);
  EXPECT_EQ(run_job(jobs[5], MANIAC_BINARY), 1);
  fs::remove_all(d);
}

TEST(JobMerge, InNameOrderWhateverTheWritingOrder) {
  const fs::path d = fresh_dir("merge");
  write_file_atomically((d / "b.jsonl").string(), "B\n");
  write_file_atomically((d / "a.jsonl").string(), "A1\nA2\n");
  write_file_atomically((d / "c.txt").string(), "not a result\n");
  EXPECT_EQ(merge_results(d.string()), "A1\nA2\nB\n");
  write_file_atomically((d / "all.jsonl").string(), merge_results(d.string()));
  EXPECT_EQ(merge_results(d.string(), (d / "all.jsonl").string()), "A1\nA2\nB\n");  // the merged file is not merged again
  write_file_atomically((d / "d.jsonl").string(), "half");
  EXPECT_THROW(merge_results(d.string()), std::runtime_error);
  fs::remove_all(d);
}

}  // namespace
}  // namespace maniac::jobs
