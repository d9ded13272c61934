// `maniac run`'s watch: the passes through a label counted exactly however the
// run is cut into stretches (checkpoints, heartbeats), and the run itself the
// same as an unwatched one.
#include <gtest/gtest.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "emulator/console/run_watch.hpp"
#include "tests/emulator/machine_fixture.hpp"

namespace maniac::test {
namespace {

// 0: LOAD k | LSH 0 (set-up, 2 orders); 1: SUB one | JGEL 1 (the loop, 2
// orders a pass); 2: HALT. A runs k, k-1, ..., -1: k + 1 passes through 0001 L.
std::unique_ptr<Machine> countdown(std::int64_t k) {
  return load({{0, W(O(Op::Load, 3), O(Op::ShiftLeft, 0))}, {1, W(O(Op::Sub, 4), O(Op::JumpPlusLeft, 1))}, {2, W(O(Op::Halt))},
               {3, k}, {4, 1}},
              L(0));
}

TEST(RunWatch, TablesThePassesThroughALabel) {
  auto m = countdown(5);
  RunWatch watch;
  watch.count_passes(*m, L(1), "loop");
  EXPECT_EQ(watch.run_to_limits(*m, 0, 0, 0, "").reason, StopReason::Halt);
  EXPECT_EQ(watch.passes(), 6u);
  EXPECT_EQ(m->orders, 15u);
  const std::string table = watch.describe_passes(*m);
  const Nanoseconds pass = ias().fetch + ias().add_type + ias().transfer;
  EXPECT_NE(table.find("passes through loop (0001 L): 6\n"), std::string::npos) << table;
  auto row = [](const char* name, int orders, Nanoseconds t) { return fmt::format("  {:<18} {:>14} {:>18.6f}\n", name, orders, t / 1e9); };
  EXPECT_NE(table.find(row("set-up", 2, ias().fetch + ias().add_type + ias().shift)), std::string::npos) << table;
  EXPECT_NE(table.find(row("pass 5", 2, pass)), std::string::npos) << table;
  EXPECT_EQ(table.find("pass 6 "), std::string::npos) << table;
  EXPECT_NE(table.find(fmt::format("  {:<18} {:>14} ", "after the last", 3)), std::string::npos) << table;
  EXPECT_NE(table.find("a pass: 2.0 orders"), std::string::npos) << table;
  // The stop cell is the machine's own: nothing charged, so the clock is an unwatched run's.
  auto plain = countdown(5);
  ASSERT_EQ(run_all(*plain).reason, StopReason::Halt);
  EXPECT_EQ(m->clock, plain->clock);
}

TEST(RunWatch, ARunStartingAtTheLabelPassesItFirst) {
  auto m = countdown(5);
  m->control = L(1);
  m->a = 5;
  RunWatch watch;
  watch.count_passes(*m, L(1), "loop");
  EXPECT_EQ(watch.run_to_limits(*m, 0, 0, 0, "").reason, StopReason::Halt);
  EXPECT_EQ(watch.passes(), 6u);
}

TEST(RunWatch, StretchesOfAnyLengthCountEveryPassOnce) {
  const auto dir = std::filesystem::temp_directory_path() / ("maniac-run-watch-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  for (std::uint64_t every : {1, 2, 3, 7}) {
    auto m = countdown(20);
    RunWatch watch;
    watch.count_passes(*m, L(1), "loop");
    EXPECT_EQ(watch.run_to_limits(*m, 0, 0, every, (dir / "c.state").string()).reason, StopReason::Halt);
    EXPECT_EQ(watch.passes(), 21u) << every;
  }
  std::filesystem::remove_all(dir);
}

TEST(RunWatch, HeartbeatsChangeNothingInTheRun) {
  // Enough passes for many beats a millisecond apart on any host: each pass is
  // a stop at the label and a resume (about 3 us in Release; 20 million of
  // them took 54 s, and 550 s under the sanitizers).
  constexpr std::int64_t k = 300'000;
  auto plain = countdown(k);
  ASSERT_EQ(run_all(*plain, 0).reason, StopReason::Halt);
  auto m = countdown(k);
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  {
    RunWatch watch;
    watch.count_passes(*m, L(1), "loop");
    watch.beat_every(*m, 0.001, out);
    EXPECT_EQ(watch.run_to_limits(*m, 0, 0, 0, "").reason, StopReason::Halt);
    EXPECT_EQ(watch.passes(), static_cast<std::size_t>(k + 1));
  }
  EXPECT_EQ(m->orders, plain->orders);
  EXPECT_EQ(m->clock, plain->clock);
  EXPECT_EQ(m->a, plain->a);
  std::rewind(out);
  char line[256] = {};
  ASSERT_NE(std::fgets(line, sizeof line, out), nullptr) << "no heartbeat in the whole run";
  EXPECT_EQ(std::string(line).find("maniac run: "), 0u) << line;
  EXPECT_NE(std::string(line).find("passes through loop"), std::string::npos) << line;
  std::fclose(out);
}

}  // namespace
}  // namespace maniac::test
