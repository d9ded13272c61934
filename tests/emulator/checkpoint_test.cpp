// `maniac run --checkpoint-every N` as a user runs it: a run killed with
// SIGKILL at a random moment after its first checkpoint, resumed from that
// checkpoint, ends with a saved state byte-identical to a run that was never
// interrupted; a resumed run stops at the whole run's limits; a checkpoint
// cut short or damaged is rejected with its name and line, and nothing is
// written; a write that fails part-way leaves the old file. The program
// (checkpoint/churn.mas) depends on every order it runs.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "emulator/files/atomic_file.hpp"
#include "tests/process.hpp"

namespace maniac {
namespace {

namespace fs = std::filesystem;
using testing::Ended;
using testing::Program;
using testing::run_program;

class RunCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("run-checkpoint-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const Ended a = maniac({"asm", std::string(MANIAC_TEST_DATA) + "/checkpoint/churn.mas", "-o", "churn.img"});
    ASSERT_EQ(a.code, 0) << a.err;
  }
  void TearDown() override { fs::remove_all(dir_); }

  Ended maniac(std::vector<std::string> args) {
    args.insert(args.begin(), MANIAC_BINARY);
    return run_program(dir_.string(), args);
  }
  std::string read(const std::string& name) { return read_file((dir_ / name).string()); }
  bool exists(const std::string& name) { return fs::exists(dir_ / name); }

  fs::path dir_;
};

TEST_F(RunCheckpoint, KilledAtRandomAndResumedEndsByteIdentical) {
  const Ended whole = maniac({"run", "churn.img", "-q", "--save-state", "whole.state"});
  ASSERT_EQ(whole.code, 0) << whole.err;  // the program halts

  const unsigned seed = std::random_device{}();
  std::mt19937 random(seed);
  SCOPED_TRACE("seed " + std::to_string(seed));
  Program run(dir_.string(), {MANIAC_BINARY, "run", "churn.img", "-q", "--checkpoint", "ck.state", "--checkpoint-every",
                              "3000000", "--save-state", "never.state"});
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!exists("ck.state") && run.running() && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  ASSERT_TRUE(exists("ck.state")) << "no checkpoint was written";
  std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 150)(random)));
  run.signal(SIGKILL);
  const Ended killed = run.wait();
  ASSERT_EQ(killed.signal, SIGKILL) << "the run ended before it was killed: make churn.mas run longer";
  EXPECT_FALSE(exists("never.state"));

  const Ended resumed = maniac({"run", "--resume", "ck.state", "-q", "--save-state", "resumed.state"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(read("resumed.state"), read("whole.state"));
}

TEST_F(RunCheckpoint, ResumedRunStopsAtTheWholeRunsLimit) {
  // Checkpoints at 2, 4 million orders; the run stops at 5 million.
  const Ended limited = maniac({"run", "churn.img", "-q", "--max-orders", "5000000", "--checkpoint", "ck.state",
                                "--checkpoint-every", "2000000", "--save-state", "limited.state"});
  ASSERT_EQ(limited.code, 20) << limited.err;  // order limit
  EXPECT_NE(read("ck.state").find("\norders 4000000\n"), std::string::npos);
  const Ended resumed = maniac({"run", "--resume", "ck.state", "-q", "--max-orders", "5000000", "--save-state", "resumed.state"});
  ASSERT_EQ(resumed.code, 20) << resumed.err;
  EXPECT_EQ(read("resumed.state"), read("limited.state"));
  // --load-state counts the limit from the saved machine on.
  const Ended loaded = maniac({"run", "--load-state", "ck.state", "-q", "--max-orders", "1000000", "--save-state", "loaded.state"});
  ASSERT_EQ(loaded.code, 20) << loaded.err;
  EXPECT_EQ(read("loaded.state"), read("limited.state"));
}

TEST_F(RunCheckpoint, CutOrDamagedCheckpointIsRejectedAndNothingWritten) {
  ASSERT_EQ(maniac({"run", "churn.img", "-q", "--max-orders", "1000", "--checkpoint", "ck.state", "--checkpoint-every", "500"}).code, 20);
  const std::string good = read("ck.state");
  write_file_atomically((dir_ / "cut.state").string(), good.substr(0, good.size() / 2));
  std::string damaged = good;
  damaged[damaged.find("\nclock ") + 7] ^= 1;  // one digit of the clock
  write_file_atomically((dir_ / "damaged.state").string(), damaged);

  const Ended cut = maniac({"run", "--resume", "cut.state", "--save-state", "out.state"});
  EXPECT_EQ(cut.code, 1);
  EXPECT_NE(cut.err.find("cut.state:"), std::string::npos) << cut.err;
  EXPECT_NE(cut.err.find("error: the file ends without its checksum line (cut short?)"), std::string::npos) << cut.err;
  const Ended bad = maniac({"run", "--resume", "damaged.state", "--save-state", "out.state"});
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("damaged.state:"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("does not match the contents"), std::string::npos) << bad.err;
  EXPECT_FALSE(exists("out.state"));
}

TEST_F(RunCheckpoint, InterruptSavesWholeFilesOrNone) {
  // SIGINT stops the run between orders; the checkpoint and the saved state
  // are then written whole, and the state goes on to the same end.
  const Ended whole = maniac({"run", "churn.img", "-q", "--save-state", "whole.state"});
  ASSERT_EQ(whole.code, 0) << whole.err;
  Program run(dir_.string(), {MANIAC_BINARY, "run", "churn.img", "-q", "--checkpoint", "ck.state", "--checkpoint-every",
                              "3000000", "--save-state", "stopped.state"});
  while (!exists("ck.state") && run.running()) std::this_thread::sleep_for(std::chrono::microseconds(200));
  run.signal(SIGINT);
  const Ended stopped = run.wait();
  ASSERT_EQ(stopped.code, 130) << stopped.err;  // interrupted
  EXPECT_NE(stopped.out.find("stopped: interrupted"), std::string::npos) << stopped.out;
  EXPECT_EQ(read("stopped.state"), read("ck.state"));  // both saved at the interrupt
  const Ended resumed = maniac({"run", "--resume", "stopped.state", "-q", "--save-state", "resumed.state"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(read("resumed.state"), read("whole.state"));
}

TEST_F(RunCheckpoint, WriteThatFailsPartWayLeavesTheOldFile) {
  // The file-size limit stands in for a disk that fills up during the write:
  // the write into the temporary file fails, the temporary file is removed,
  // and the file that was there before is untouched.
  write_file_atomically((dir_ / "trace.txt").string(), "an earlier trace\n");
  const Ended e = run_program(dir_.string(), {"/bin/sh", "-c", "trap '' XFSZ; ulimit -f 8; exec \"$0\" \"$@\"", MANIAC_BINARY,
                                              "run", "churn.img", "-q", "--max-orders", "100000", "--trace", "trace.txt"});
  EXPECT_EQ(e.code, 1);
  EXPECT_EQ(e.err, "maniac: cannot write trace.txt: File too large\n");
  EXPECT_EQ(read("trace.txt"), "an earlier trace\n");
  for (const auto& f : fs::directory_iterator(dir_)) EXPECT_EQ(f.path().filename().string().find(".tmp."), std::string::npos) << f.path();
}

}  // namespace
}  // namespace maniac
