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

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/home.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/files/sealed_file.hpp"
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

// The first value of field `name` in a checkpoint's body replaced by `value`.
std::string with_value(std::string body, const std::string& name, const std::string& value) {
  const size_t header = body.find("\nfield " + name + " ");
  const size_t first = body.find('\n', header + 1) + 1;
  body.replace(first, body.find_first_of(" \n", first) - first, value);
  return seal(body);
}

// A file sealed again after a hand edit reads whole, so its values must be
// checked against what a run can hold before the run takes them up.
TEST(NativeCheckpoint, ValuesNoRunHoldsAreRejected) {
  for (const char* precision : {"", "fixed40"}) {
    SCOPED_TRACE(precision);
    NativeRun run = start({"problem1", precision, 3});
    continue_run(*run.simulation, run.summary, 2, {});
    const std::string good = format_checkpoint(run);
    const std::string body = good.substr(0, good.rfind("checksum "));
    ASSERT_EQ(message(seal(body)), "accepted");
    const auto error = [](const std::string& m) { return m.substr(m.find("error:")); };
    EXPECT_EQ(error(message(with_value(body, "cycle", "-1"))),
              "error: value \"-1\" of field \"cycle\" is -1 (expected a cycle from 0 to 3 (the run's cycles))");
    EXPECT_EQ(error(message(with_value(body, "cycle", "4"))),
              "error: value \"4\" of field \"cycle\" is 4 (expected a cycle from 0 to 3 (the run's cycles))");
    EXPECT_EQ(error(message(with_value(body, "cycle", "1"))),
              "error: records 3, but the run is at cycle 1 (expected one record a cycle from cycle 0: records 2)");
    EXPECT_EQ(error(message(with_value(body, "chosen", "-2"))).find("error: value \"-2\" of field \"chosen\" is -2 (expected a site from 0 to "),
              0u);
    EXPECT_EQ(error(message(with_value(body, "bounces", "-1"))),
              "error: value \"-1\" of field \"bounces\" is -1 (expected a count, at least 0)");
    if (*precision) {
      EXPECT_EQ(error(message(with_value(body, "x", "549755813888"))),
                "error: value \"549755813888\" of field \"x\" is 549755813888 (expected a 40-bit word, -549755813888 to "
                "549755813887)");
      EXPECT_EQ(message(with_value(body, "x", "-549755813888")), "accepted");
    } else {
      EXPECT_EQ(error(message(with_value(body, "x", "7ff8000000000000"))),
                "error: value \"7ff8000000000000\" of field \"x\" is nan (expected a finite number)");
      EXPECT_EQ(error(message(with_value(body, "vy", "fff0000000000000"))),
                "error: value \"fff0000000000000\" of field \"vy\" is -inf (expected a finite number)");
      // A record's diagnostics may be nan by design (min-jacobian outside the mesh method).
      EXPECT_EQ(message(with_value(body, "record.energy", "7ff8000000000000")), "accepted");
    }
  }
  NativeRun mesh = start({"jacobian", "", 3});
  continue_run(*mesh.simulation, mesh.summary, 1, {});
  const std::string good = format_checkpoint(mesh);
  const std::string body = good.substr(0, good.rfind("checksum "));
  EXPECT_NE(message(with_value(body, "tangled-cell", "-2")).find("(expected -1 (the mesh holds) or at least 0)"), std::string::npos);
  EXPECT_EQ(message(with_value(body, "tangled-cell", "-1")), "accepted");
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
