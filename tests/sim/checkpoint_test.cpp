// Native checkpoints (sim/checkpoint.hpp): for each kind of run (double,
// 40-bit, modern, Jacobian) a run saved and taken up again at any cycle ends
// bit-identical to one that never stopped; `maniac native` killed with
// SIGKILL at a random moment after its first checkpoint and resumed writes the
// same final state and CSV; a file cut short, damaged, or of another scene is
// rejected with a located message.
#include "sim/checkpoint.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "emulator/atomic_file.hpp"
#include "emulator/home.hpp"
#include "emulator/input_error.hpp"
#include "emulator/sealed_file.hpp"
#include "tests/process.hpp"

namespace maniac::sim {
namespace {

namespace fs = std::filesystem;

struct Kind {
  const char* scene;
  const char* precision;
  int cycles;
};
void PrintTo(const Kind& k, std::ostream* os) { *os << k.scene << ' ' << k.precision << ' ' << k.cycles; }

std::string scene_path(const char* name) { return home_path(std::string("sim/scenes/") + name + ".toml"); }

NativeRun start(const Kind& k) { return start_native_run(scene_path(k.scene), read_file(scene_path(k.scene)), k.precision, 0, k.cycles); }

class EveryKind : public ::testing::TestWithParam<Kind> {};

TEST_P(EveryKind, SavedAndResumedAtAnyCycleEndsBitIdentical) {
  const Kind k = GetParam();
  NativeRun whole = start(k);
  continue_run(*whole.simulation, whole.summary, whole.cycles, {});
  const std::string expected = format_checkpoint(whole);
  for (const int at : {1, k.cycles / 2, k.cycles - 1}) {
    SCOPED_TRACE(at);
    NativeRun first = start(k);
    continue_run(*first.simulation, first.summary, at, {});
    NativeRun second = parse_checkpoint("at.native", format_checkpoint(first));
    continue_run(*second.simulation, second.summary, second.cycles, {});
    EXPECT_EQ(format_checkpoint(second), expected);
  }
}

INSTANTIATE_TEST_SUITE_P(Runs, EveryKind,
                         ::testing::Values(Kind{"problem1", "", 30}, Kind{"problem1", "fixed40", 30}, Kind{"problem1", "modern", 20},
                                           Kind{"jacobian", "", 30}),
                         [](const auto& info) { return std::string(info.param.scene) + (*info.param.precision ? "_" : "") + info.param.precision; });

std::string message(const std::string& contents) {
  try {
    parse_checkpoint("ck.native", contents);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(NativeCheckpoint, CutDamagedOrMisfittedFileIsRejected) {
  NativeRun run = start({"problem1", "", 3});
  continue_run(*run.simulation, run.summary, 2, {});
  const std::string good = format_checkpoint(run);
  ASSERT_EQ(message(good), "accepted");
  EXPECT_EQ(message(""), "ck.native: error: file is empty (expected a header line \"maniac-native 1\")");
  EXPECT_EQ(message(good.substr(0, good.size() - 30)).find("ck.native:"), 0u);
  EXPECT_NE(message(good.substr(0, good.size() - 30)).find("error: the file ends without its checksum line (cut short?)"),
            std::string::npos);
  std::string damaged = good;
  damaged[damaged.find("\nfield vx d ") + 40] ^= 1;
  EXPECT_NE(message(damaged).find("does not match the contents"), std::string::npos) << message(damaged);
  // Sealed again after an edit, the reader still checks each field against the scene.
  const std::string body = good.substr(0, good.rfind("checksum "));
  std::string fewer = body;
  const size_t x = fewer.find("field x d 256");
  fewer.replace(x, 13, "field x d 255");
  fewer.erase(fewer.find(' ', fewer.find('\n', x) + 1), 17);
  EXPECT_EQ(message(seal(fewer)).substr(message(seal(fewer)).find("error:")),
            "error: field \"x\" has 255 values (expected 256, as the scene gives)");
  EXPECT_NE(message(seal(body + "field extra i 1\n7\n")).find("field \"extra\" does not belong to this run"), std::string::npos);
}

// `maniac native` killed at a random moment and resumed, as a user would.
class NativeKill : public ::testing::TestWithParam<Kind> {};

TEST_P(NativeKill, KilledAtRandomAndResumedEndsByteIdentical) {
  const Kind k = GetParam();
  const fs::path dir = fs::path(::testing::TempDir()) / ("native-kill-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto maniac = [&](std::vector<std::string> args) {
    args.insert(args.begin(), MANIAC_BINARY);
    return testing::run_program(dir.string(), args);
  };
  std::vector<std::string> base{"native", "--scene", k.scene, "--cycles", std::to_string(k.cycles), "--quiet"};
  if (*k.precision) base.insert(base.end(), {"--precision", k.precision});
  auto with = [&](std::vector<std::string> more) {
    auto a = base;
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  const auto whole = maniac(with({"--save-state", "whole.native", "--csv", "whole.csv"}));
  ASSERT_EQ(whole.code, 0) << whole.err;

  const unsigned seed = std::random_device{}();
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 random(seed);
  std::vector<std::string> args = with({"--checkpoint", "ck.native", "--checkpoint-every", "1", "--csv", "never.csv"});
  args.insert(args.begin(), MANIAC_BINARY);
  testing::Program run(dir.string(), args);
  while (!fs::exists(dir / "ck.native") && run.running()) std::this_thread::sleep_for(std::chrono::microseconds(100));
  std::this_thread::sleep_for(std::chrono::microseconds(std::uniform_int_distribution<int>(0, 20000)(random)));
  run.signal(SIGKILL);
  const auto killed = run.wait();
  ASSERT_EQ(killed.signal, SIGKILL) << "the run ended before it was killed: give it more cycles";
  EXPECT_FALSE(fs::exists(dir / "never.csv"));

  const auto resumed = maniac({"native", "--resume", "ck.native", "--quiet", "--save-state", "resumed.native", "--csv", "resumed.csv"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(read_file((dir / "resumed.native").string()), read_file((dir / "whole.native").string()));
  EXPECT_EQ(read_file((dir / "resumed.csv").string()), read_file((dir / "whole.csv").string()));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Runs, NativeKill, ::testing::Values(Kind{"problem1", "", 400}, Kind{"problem1", "fixed40", 200}),
                         [](const auto& info) { return std::string(info.param.scene) + (*info.param.precision ? "_" : "") + info.param.precision; });

}  // namespace
}  // namespace maniac::sim
