// The monitor driven as a user would: a debugging session on a small program
// (break, step, examine, deposit, watch, history, save/restore), the script
// files in monitor/, and the parser's answers to bad commands.
#include <gtest/gtest.h>
#include <cairo.h>
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "emulator/image.hpp"
#include "emulator/console/monitor.hpp"
#include "emulator/console/raster.hpp"
#include "emulator/files/text_lines.hpp"
#include "emulator/orders.hpp"
#include "emulator/trace.hpp"

namespace maniac::monitor {
namespace {

namespace fs = std::filesystem;

const std::string kDir = std::string(MANIAC_TEST_DATA) + "/monitor";

Word orders(Op l, std::uint32_t la, Op r, std::uint32_t ra) {
  return make_word({static_cast<std::uint8_t>(l), static_cast<std::uint16_t>(la)},
                   {static_cast<std::uint8_t>(r), static_cast<std::uint16_t>(ra)});
}

// Each test runs in a scratch directory of its own (saved states, traces).
class MonitorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("maniac-monitor-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    old_ = fs::current_path();
    fs::current_path(dir_);
  }
  void TearDown() override {
    fs::current_path(old_);
    fs::remove_all(dir_);
  }

  // Runs one command that must succeed; returns what it printed.
  std::string ok(const std::string& line) {
    out_.str("");
    const Outcome o = mon_.execute(line);
    EXPECT_EQ(o, Outcome::Ok) << line << "\n" << err_.str();
    err_.str("");
    return out_.str();
  }
  // Runs one command that must fail; returns the complaint.
  std::string bad(const std::string& line, Outcome expected = Outcome::Usage) {
    err_.str("");
    const Outcome o = mon_.execute(line);
    EXPECT_EQ(o, expected) << line;
    return err_.str();
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(name) << text; }

  fs::path dir_, old_;
  std::ostringstream out_, err_;
  Monitor mon_{out_, err_};
};

TEST_F(MonitorTest, DebuggingSessionOnTheSumProgram) {
  ok("load " + kDir + "/sum.img");
  EXPECT_EQ(mon_.machine().control, 0u);

  // Break at the loop's test on its third pass.
  EXPECT_EQ(ok("break done count 3"), "breakpoint 1 at 0003\n");
  EXPECT_EQ(ok("run"), "stopped: breakpoint at 0003 L (JGEL   0000) [breakpoint 1, pass 3]\n");
  EXPECT_EQ(mon_.last_stop().reason, StopReason::Breakpoint);
  EXPECT_EQ(ok("examine n"), "0100: 00000000000002  +3.637978807091713e-12    HALT   0000 | HALT   0002  <sec_data, n>\n");
  EXPECT_EQ(ok("examine/i sum"), "0101: 9\n");
  EXPECT_EQ(ok("examine/o A"), "A: 00000000000002\n");
  EXPECT_EQ(ok("list"), "  1  break 0003         hits 3, stops from pass 3\n");

  // Step: each line shows the order, A, R, next control and the clock.
  const std::string steps = ok("step 2");
  EXPECT_NE(steps.find("0003 L  JGEL   0000  A 00000000000002 R 00000000000000  next 0000 L  clock"), std::string::npos)
      << steps;
  EXPECT_NE(steps.find("0000 L  LOAD   0101  A 00000000000011"), std::string::npos) << steps;
  EXPECT_EQ(mon_.machine().control, 1u);

  // The history holds the orders as trace lines, oldest first.
  const std::string hist = ok("history 2");
  EXPECT_EQ(hist.substr(0, 20), "0003 L  JGEL   0000 ");
  EXPECT_NE(hist.find("\n0000 L  LOAD   0101 "), std::string::npos);
  EXPECT_NE(ok("jumps").find("-1  0003 L  JGEL   0000 (loop)  -> 0000 L"), std::string::npos);

  // Deposit: a fraction, a word in octal, orders by mnemonic.
  ok("deposit R -0.5");
  EXPECT_EQ(mon_.machine().r, -(Word{1} << 38));
  EXPECT_EQ(ok("examine/f R"), "R: -0.5\n");
  ok("deposit x 0o12");
  EXPECT_EQ(mon_.machine().memory[0103], 012);
  ok("deposit 0004 PRC \"A\" HALT");
  EXPECT_EQ(ok("examine/s 0004"), "0004: PRC    0020 | HALT   0000\n");

  // Watch the sum being written: the stop comes after the store.
  ok("delete 1");
  ok("watch write sum");
  const std::string watched = ok("continue");
  EXPECT_NE(watched.find("stopped: watchpoint"), std::string::npos) << watched;
  EXPECT_NE(watched.find("write of 0101"), std::string::npos) << watched;
  EXPECT_EQ(mon_.machine().memory[0101], 9 + 012);
  EXPECT_EQ(mon_.machine().control, 3u);  // 0001 R, after the STOR

  // Save, finish; restore, finish again: the same machine at the end.
  ok("delete all");
  ok("save mid.state");
  ok("continue");
  EXPECT_EQ(mon_.last_stop().reason, StopReason::Halt);
  const Machine first = mon_.machine();
  ok("restore mid.state");
  EXPECT_EQ(mon_.machine().memory[0101], 9 + 012);
  EXPECT_TRUE(mon_.machine().printer.output.empty());
  ok("continue");
  EXPECT_TRUE(mon_.machine() == first);
  EXPECT_EQ(mon_.machine().printer.output, "00000000000047A");
  EXPECT_EQ(ok("show printer"), "00000000000047A\n");
}

TEST_F(MonitorTest, ScriptsInTheTreeRun) {
  for (const auto& [name, code] : std::vector<std::pair<std::string, int>>{
           {"session.mon", 0}, {"fails.mon", kExitAssert}, {"bad_command.mon", kExitUsage}}) {
    std::ostringstream out, err;
    Monitor mon(out, err);
    mon.load_file(kDir + "/sum.img");
    std::ifstream in(kDir + "/" + name);
    ASSERT_TRUE(in) << name;
    EXPECT_EQ(mon.run_script(in, name), code) << name << "\n" << err.str();
    EXPECT_EQ(out.str().find("never reached"), std::string::npos) << name;
    if (name == "fails.mon") {
      EXPECT_EQ(err.str(), "fails.mon:5: assertion failed: sum is 00000000000022, expected == 00000000000023\n");
    }
    if (name == "bad_command.mon") {
      EXPECT_EQ(err.str(), "bad_command.mon:3: error: step: expected a number of orders to step (decimal, at least 1), "
                           "got \"two\"; usage: step [N]\n");
    }
  }
}

TEST_F(MonitorTest, BadCommandsGetOneLineSayingWhatWasExpected) {
  ok("load " + kDir + "/sum.img");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"frobnicate", "error: unknown command \"frobnicate\" (expected a command; \"help\" lists them)\n"},
      {"examine", "error: examine: expected a register (A, R, control, clock, ...) or an address; usage: examine[/o|/f|/i|/s] [-o|-d|-f|-m] WHAT...\n"},
      {"examine 2000", "error: examine: expected a register (A, R, control, clock, orders, overflow, tape), an address or a range, "
                       "got address 2000 is outside the memory (0000-1777); usage: examine[/o|/f|/i|/s] [-o|-d|-f|-m] WHAT...\n"},
      {"examine nosuch+1", "error: examine: expected a register (A, R, control, clock, orders, overflow, tape), an address or a "
                           "range, got unknown symbol \"nosuch\"; usage: examine[/o|/f|/i|/s] [-o|-d|-f|-m] WHAT...\n"},
      {"examine/q A", "error: examine: unknown format /q (expected /o octal, /f fraction, /i integer or /s symbolic); usage: "
                      "examine[/o|/f|/i|/s] [-o|-d|-f|-m] WHAT...\n"},
      {"step/o", "error: step: takes no /o format (only examine does); usage: step [N]\n"},
      {"step 0", "error: step: expected a number of orders to step (decimal, at least 1), got \"0\"; usage: step [N]\n"},
      {"step 1 2", "error: step: unexpected \"2\"; usage: step [N]\n"},
      {"deposit A 1.5", "error: deposit: expected a word (octal such as 0o17, a fraction such as -0.5, or an expression), got "
                        "fraction 1.5 is outside -1 <= x < 1; usage: deposit [-o|-d|-f] WHAT VALUE | LOCATION ORDER [ADDRESS] [ORDER "
                        "[ADDRESS]]\n"},
      {"deposit 0012 LOAD 0100", "error: deposit: expected a second order for the right half of 0012 (or name one half: "
                                 "0012L); usage: deposit [-o|-d|-f] WHAT VALUE | LOCATION ORDER [ADDRESS] [ORDER [ADDRESS]]\n"},
      {"deposit 0012L FOO 1", "error: deposit: a half-word takes an order (MNEMONIC ADDRESS), not a word; to set the word "
                              "write 0012; usage: deposit [-o|-d|-f] WHAT VALUE | LOCATION ORDER [ADDRESS] [ORDER [ADDRESS]]\n"},
      {"deposit clock 5", "error: deposit: clock cannot be deposited (the clock and the counters are the machine's; reset "
                          "clears them); usage: deposit [-o|-d|-f] WHAT VALUE | LOCATION ORDER [ADDRESS] [ORDER [ADDRESS]]\n"},
      {"break", "error: break: expected a location (0012, loop, 0012R, loop:R) or code ORDER; usage: break LOCATION|code "
                "ORDER [count N] [do COMMAND; ...]\n"},
      {"break code FOO", "error: break: expected an order code (a mnemonic such as MUL, or an octal code below 400), got "
                         "\"FOO\"; usage: break LOCATION|code ORDER [count N] [do COMMAND; ...]\n"},
      {"break loop do step", "error: break: \"step\" cannot be run by a breakpoint (only a final continue); usage: break "
                             "LOCATION|code ORDER [count N] [do COMMAND; ...]\n"},
      {"watch 0100..0077", "error: watch: expected an address or a range FROM..TO, got a range that runs backwards "
                           "(0100..0077); usage: watch [read|write|access] ADDRESS|FROM..TO\n"},
      {"delete 9", "error: delete: there is no breakpoint or watchpoint 9 (list shows them); usage: delete N... | all\n"},
      {"run 5 parsecs", "error: run: unexpected \"parsecs\"; usage: run [N | TIME]\n"},
      {"run 3 fortnights", "error: run: unexpected \"fortnights\"; usage: run [N | TIME]\n"},
      {"continue 3weeks", "error: continue: expected a number of orders (decimal) or a machine time with a unit (250us, "
                          "90s, 3min), got \"3weeks\"; usage: continue [N | TIME]\n"},
      {"assert A = 1", "error: assert: expected a comparison (==, !=, <, <=, >, >= or contains), got \"=\"; usage: assert "
                       "WHAT OP VALUE\n"},
      {"assert stop == stopped", "error: assert: expected a stop name (halt, breakpoint, watchpoint, order-limit, "
                                 "time-limit, ...), got \"stopped\"; usage: assert WHAT OP VALUE\n"},
      {"echo \"open", "error: unterminated string (expected a closing \")\n"},
      {"show everything", "error: show: cannot show \"everything\"; usage: show "
                          "clock|registers|breakdown|readaround [N]|raster [BIT] [png FILE]|drum|printer|stop|symbols|profile|points|version|devices\n"},
      {"set readaround sometimes", "error: set: expected a read-around policy (off, count, warn, stop or inject), got "
                                   "\"sometimes\"; usage: set readaround POLICY [RATE [SEED]] | set overflow-stop on|off "
                                   "| set profile NAME | set echo on|off | set throttle RATE|1953|off\n"},
      {"throttle maybe", "error: throttle: expected on or off, got \"maybe\"; usage: throttle [on|off]\n"},
  };
  for (const auto& [line, message] : cases) EXPECT_EQ(bad(line), message) << line;
  EXPECT_EQ(bad("load /nonexistent/file.img", Outcome::Failed).substr(0, 7), "error: ");
  EXPECT_EQ(bad("assert A == 1", Outcome::AssertFailed),
            "assertion failed: A is 00000000000000, expected == 00000000000001\n");
  // Nothing of that changed the machine.
  EXPECT_EQ(mon_.machine().orders, 0u);
  EXPECT_EQ(mon_.machine().control, 0u);
}

TEST_F(MonitorTest, BreakOnAnOrderCodeSeesCodeTheProgramWrites) {
  // 0000: LOAD 0010 | STOR 0001 ; 0001 is HALT|HALT until the STOR puts PRW 0011 | HALT there.
  Image image;
  image.set(0, orders(Op::Load, 010, Op::Store, 1));
  image.set(1, 0);
  image.set(010, orders(Op::PrintWord, 011, Op::Halt, 0));
  image.set(011, 077);
  save_image("self.img", image);
  ok("load self.img");
  ok("break code PRW");
  EXPECT_EQ(ok("run"), "stopped: breakpoint at 0001 L (PRW    0011) [breakpoint 1, pass 1]\n");
  ok("continue");
  EXPECT_EQ(mon_.last_stop().reason, StopReason::Halt);
  EXPECT_EQ(mon_.machine().printer.output, "00000000000077");
  ok("break code MUL");  // no MUL anywhere: a run goes through
  ok("load self.img");
  EXPECT_EQ(ok("list"), "  1  break code PRW     hits 1\n  2  break code MUL     hits 0\n");
}

TEST_F(MonitorTest, BreakpointCommandsRunAndAFinalContinueGoesOn) {
  ok("load " + kDir + "/sum.img");
  ok("break done do examine/i n; continue");
  const std::string out = ok("run");
  EXPECT_EQ(mon_.last_stop().reason, StopReason::Halt);
  for (const char* n : {"0100: 4\n", "0100: 3\n", "0100: 0\n", "0100: -1\n"})
    EXPECT_NE(out.find(n), std::string::npos) << n << out;
  // A failing assertion among them stops the run and is the command's outcome.
  ok("delete all");
  ok("load " + kDir + "/sum.img");
  ok("break done do assert n > 2");
  EXPECT_EQ(mon_.execute("run"), Outcome::Ok);
  EXPECT_EQ(mon_.execute("continue"), Outcome::Ok);
  EXPECT_EQ(mon_.execute("continue"), Outcome::AssertFailed);
  EXPECT_EQ(mon_.machine().memory[0100], 2);
}

TEST_F(MonitorTest, WordBreakpointStopsOnceAPassAndHalfBreakpointAtItsHalf) {
  ok("load " + kDir + "/sum.img");
  ok("break loop");
  ok("run");  // stops before the first order: run checks it, continue goes past it
  EXPECT_EQ(mon_.machine().orders, 0u);
  ok("continue");  // through 0000 R (fall-through: no second stop), round to 0000 L again
  EXPECT_EQ(mon_.machine().control, 0u);
  EXPECT_EQ(mon_.machine().memory[0101], 3);
  ok("delete all");
  ok("break 0002R");
  ok("continue");
  EXPECT_EQ(mon_.machine().control, 5u);
  ok("step");  // the first order runs even where the breakpoint is
  EXPECT_EQ(mon_.machine().control, 6u);
}

// A label on a right order (image version 2: `sym NAME VALUE R`) names that
// order: `break ptens` stops at 0001 R, not at the left order of its word.
TEST_F(MonitorTest, ARightOrderLabelStopsAtItsHalf) {
  write("half.img", "maniac-image 2\nsym top 0000\nsym ptens 0001 R\nsym n 0003\n"
                    "0000 00040014240000\n0001 00240014050003\n0002 00000000000000\n0003 00000000000001\n");
  ok("load half.img");
  ok("break ptens");
  ok("run");
  EXPECT_EQ(mon_.machine().control, 3u);  // 0001 R
  EXPECT_EQ(mon_.machine().orders, 3u);   // LOAD n, LSH 0, ADD n
  EXPECT_NE(ok("show symbols").find("ptens                0001 R"), std::string::npos);
  ok("deposit control 0");
  ok("deposit control ptens");
  EXPECT_EQ(mon_.machine().control, 3u);
  ok("deposit ptens LOAD n");  // the label's half takes an order
  EXPECT_EQ(order_at(mon_.machine().memory[1], true).code, static_cast<unsigned>(Op::Load));
  EXPECT_EQ(order_at(mon_.machine().memory[1], false).code, static_cast<unsigned>(Op::Add));
  ok("deposit ptens 0.5");  // and a whole word still goes in its word
  EXPECT_EQ(mon_.machine().memory[1], Word{1} << 38);
}

// SIMH's console habits: LO-HI and LO/N ranges, unique prefixes, -o -d -f -m
// switches, do FILE with %1, show version and devices, set throttle RATE.
TEST_F(MonitorTest, SimhRangesPrefixesAndSwitches) {
  ok("load " + kDir + "/sum.img");
  const std::string dotted = ok("examine 0..3");
  EXPECT_EQ(ok("examine 0-3"), dotted);
  EXPECT_EQ(ok("e 0/4"), dotted);
  EXPECT_EQ(ok("ex 0100/1"), ok("examine 0100"));
  EXPECT_EQ(std::count(dotted.begin(), dotted.end(), '\n'), 4);
  EXPECT_NE(bad("e 3-0").find("runs backwards (0003-0000)"), std::string::npos);
  EXPECT_NE(bad("e 0/0").find("LO/N: N words from LO"), std::string::npos);
  EXPECT_NE(bad("e 1777/2").find("within the memory"), std::string::npos);
  EXPECT_EQ(ok("examine n-1"), ok("examine 0077"));  // with a symbol, '-' is still subtraction
  // Unique prefixes: dep, exa, cont; "de" could be delete or deposit.
  EXPECT_EQ(ok("dep A 5"), "A: 00000000000005\n");
  EXPECT_EQ(ok("exa/o A"), "A: 00000000000005\n");
  EXPECT_EQ(bad("de A 5"), "error: command \"de\" is ambiguous (expected more of one of: delete, deposit, detach)\n");
  EXPECT_EQ(bad("zz"), "error: unknown command \"zz\" (expected a command; \"help\" lists them)\n");
  // Switches: -m orders, -o octal, -d integer, -f fraction; deposit -d, -f, -o.
  EXPECT_EQ(ok("e -m 0"), ok("e/s 0"));
  EXPECT_EQ(ok("e -o 0100"), ok("e/o 0100"));
  EXPECT_EQ(ok("e -d 0100"), "0100: 5\n");
  EXPECT_EQ(ok("e -f A"), ok("e/f A"));
  ok("dep -d A -15");
  EXPECT_EQ(mon_.machine().a, -15);
  ok("dep -f R 0.5");
  EXPECT_EQ(mon_.machine().r, Word{1} << 38);
  ok("dep -o 0100 17");
  EXPECT_EQ(mon_.machine().memory[0100], 017);
  ok("dep -d 0-1 7");
  EXPECT_EQ(mon_.machine().memory[0], 7);
  EXPECT_EQ(mon_.machine().memory[1], 7);
  EXPECT_NE(bad("e -q 0").find("unknown switch -q"), std::string::npos);
  EXPECT_NE(bad("dep -d A 0.5").find("expected a decimal integer"), std::string::npos);
}

TEST_F(MonitorTest, SimhDoFilesShowAndThrottle) {
  ok("load " + kDir + "/sum.img");
  write("set.mon", "# %0 sets %1 to %2\ndeposit %1 %2\nassert %1 == %2\necho 100%%\n");
  EXPECT_EQ(ok("do set.mon A 0o17"), "A: 00000000000017\n100%\n");
  EXPECT_EQ(mon_.machine().a, 017);
  write("fails.mon", "deposit A 1\nassert A == 2\ndeposit A 3\n");
  EXPECT_EQ(bad("do fails.mon", Outcome::AssertFailed),
            "fails.mon:2: assertion failed: A is 00000000000001, expected == 00000000000002\n"
            "error: do fails.mon: stopped at line 2 (an assertion failed)\n");
  EXPECT_EQ(mon_.machine().a, 1);  // line 3 did not run
  EXPECT_NE(bad("do no-such.mon", Outcome::Failed).find("no-such.mon"), std::string::npos);
  mon_.set_version("9.9 (commit abc)");
  EXPECT_EQ(ok("show version"), "maniac 9.9 (commit abc): an emulator of the IAS-family machine MANIAC I, profile maniac\n");
  const std::string devices = ok("sh devices");
  EXPECT_NE(devices.find("memory   Williams tubes, 1024 words of 40 bits, loaded from"), std::string::npos) << devices;
  EXPECT_NE(devices.find("tape     0 words, next 0 (at the end)"), std::string::npos) << devices;
  EXPECT_EQ(ok("set throttle 50k"), "throttle: at most 50000 orders a second\n");
  EXPECT_EQ(ok("set throttle 1953"), "throttle 1953: runs take the machine's own time\n");
  EXPECT_EQ(ok("set throttle off"), "throttle off: runs go at full speed\n");
  EXPECT_NE(bad("set throttle fast").find("expected a rate in orders a second"), std::string::npos);
  // 300 orders at 2,000 a second take at least 0.15 s of wall-clock time (a bound the sleep guarantees, not a speed).
  write("loop.img", "maniac-image 2\n0000 00640000240000\n");
  ok("load loop.img");
  ok("set throttle 2000");
  const auto start = std::chrono::steady_clock::now();
  ok("run 300");
  EXPECT_EQ(mon_.machine().orders, 300u);
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(145));
}

// show raster: a tube's 32 x 32 spots, its bits or the read-around record.
TEST_F(MonitorTest, ShowRasterDrawsATubesSpots) {
  ok("load " + kDir + "/sum.img");
  // Tube 39 holds the low bit of every word: lit at the words whose value is odd.
  unsigned odd = 0;
  for (Word w : mon_.machine().memory) odd += (bits(w) & 1) != 0;
  const std::string tube = ok("show raster 39");
  EXPECT_NE(tube.find(fmt::format("{} of 1024 spots lit", odd)), std::string::npos) << tube;
  EXPECT_EQ(std::count(tube.begin(), tube.end(), '\n'), 1 + 1 + 32);
  EXPECT_NE(tube.find("\n0040 |"), std::string::npos) << tube;  // row 1 starts at word 0040
  const std::string row2 = tube.substr(tube.find("\n0100 |") + 7, 4);  // words 0100-0103: 5, 0, 1, 3
  EXPECT_EQ(row2, "#.##") << tube;
  EXPECT_NE(ok("show raster").find("read-around accounting is off"), std::string::npos);
  ok("set readaround count");
  ok("run");
  const std::string ra = ok("show raster");
  EXPECT_NE(ra.find("X failed (0 spots)"), std::string::npos) << ra;
  EXPECT_EQ(std::count(ra.begin(), ra.end(), '|'), 64);
  EXPECT_NE(bad("show raster 40").find("a machine bit 0-39"), std::string::npos);
}

// SIMH's attach and detach: the tape read from a file, the printer's output
// to a file that appears whole at detach or at the session's end, the drum
// loaded from a file and written back to it.
std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Reads one word of the tape and prints it, then halts.
void write_echo_program(const std::string& path) {
  std::ofstream(path) << "maniac-image 2\n"
                      << fmt::format("0000 {}\n", octal_word(orders(Op::TapeRead, 0100, Op::PrintWord, 0100)))
                      << fmt::format("0001 {}\n", octal_word(orders(Op::Halt, 0, Op::Halt, 0)));
}

TEST_F(MonitorTest, AttachTapeAndPrinter) {
  write_echo_program("echo.img");
  write("five.tape", "maniac-tape 1\n5\n");
  ok("load echo.img");
  EXPECT_EQ(ok("attach tape five.tape"), "loaded tape five.tape: 1 words\n");
  EXPECT_EQ(mon_.machine().tape.words.size(), 1u);
  EXPECT_NE(ok("attach printer out.txt").find("attached the printer to out.txt"), std::string::npos);
  const std::string devices = ok("show devices");
  EXPECT_NE(devices.find("tape     1 words, next 0; attached to five.tape"), std::string::npos) << devices;
  EXPECT_NE(devices.find("printer  0 characters printed; attached to out.txt"), std::string::npos) << devices;
  ok("run");
  EXPECT_EQ(mon_.machine().printer.output, "00000000000005");
  // Whole or absent: nothing at out.txt until detach, even though the run printed.
  EXPECT_FALSE(fs::exists("out.txt"));
  ok("run");  // the run resets the printer; the file keeps what was printed before
  EXPECT_EQ(ok("detach printer"), "detached the printer: out.txt written\n");
  EXPECT_EQ(read_text("out.txt"), "0000000000000500000000000005");
  EXPECT_EQ(ok("detach tape"), "detached the tape (five.tape): the reader is empty\n");
  EXPECT_TRUE(mon_.machine().tape.words.empty());
  EXPECT_NE(ok("show devices").find("(at the end)\n"), std::string::npos);
  EXPECT_NE(bad("detach printer").find("the printer is not attached to a file"), std::string::npos);
  EXPECT_NE(bad("attach punch x").find("expected a device (tape, printer or drum)"), std::string::npos);
  EXPECT_NE(bad("attach -r tape five.tape").find("-r (read only) applies to the drum"), std::string::npos);
  EXPECT_NE(bad("attach printer no-such-folder/out.txt", Outcome::Failed).find("no-such-folder"), std::string::npos);
  // What was printed before the attach is not in the file; the session's end commits it.
  ok("attach tape five.tape");
  ok("run");
  {
    std::ostringstream out, err;
    Monitor mon(out, err);
    mon.execute("load echo.img");
    mon.execute("attach tape five.tape");
    mon.execute("run");
    mon.execute("attach printer late.txt");
    mon.execute("run");
    EXPECT_FALSE(fs::exists("late.txt"));
    EXPECT_EQ(mon.end_session(0), 0) << err.str();
    EXPECT_NE(out.str().find("detached the printer: late.txt written"), std::string::npos) << out.str();
  }
  EXPECT_EQ(read_text("late.txt"), "00000000000005");
}

TEST_F(MonitorTest, AttachDrumIsWrittenBack) {
  write("seed.drum", "maniac-drum 1\n000040 00000000000007\n");
  const std::string seed = read_text("seed.drum");
  // A file that does not exist yet: a blank drum, the file made at detach.
  EXPECT_EQ(ok("attach drum work.drum"), "a blank drum, written to the new file work.drum at detach\n");
  EXPECT_NE(ok("show devices").find("attached to work.drum (written back at detach)"), std::string::npos);
  EXPECT_FALSE(fs::exists("work.drum"));
  ok("load drum seed.drum");  // what the drum holds at detach is what the file gets
  EXPECT_EQ(ok("detach drum"), "detached the drum: work.drum written (1 nonzero words)\n");
  ok("attach drum work.drum");
  EXPECT_EQ(mon_.machine().drum.words[040], 7);
  ok("detach drum");
  // Read only: the file is left as it was, whatever the drum holds at detach.
  ok("attach -r drum seed.drum");
  ok("load drum work.drum");
  mon_.machine().drum.words[1] = 3;
  EXPECT_EQ(ok("detach all"), "detached the drum (seed.drum, read only: the file is unchanged)\n");
  EXPECT_EQ(read_text("seed.drum"), seed);
  EXPECT_NE(bad("attach -r drum none.drum").find("no file none.drum"), std::string::npos);
  EXPECT_EQ(ok("detach all"), "nothing is attached\n");
  // The session's end writes an attached drum back.
  {
    std::ostringstream out, err;
    Monitor mon(out, err);
    mon.execute("attach drum end.drum");
    mon.machine().drum.words[2] = 5;
  }
  EXPECT_NE(read_text("end.drum").find("000002 00000000000005"), std::string::npos) << read_text("end.drum");
}

// show raster ... png FILE: the same face as a picture, written atomically.
std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

// The pixel at a point of a PNG, as 0xRRGGBB (read back with cairo).
std::uint32_t pixel(const std::string& path, PixelPoint p) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  cairo_surface_flush(s);
  const unsigned char* row = cairo_image_surface_get_data(s) + p.y * cairo_image_surface_get_stride(s);
  std::uint32_t v = 0;
  std::memcpy(&v, row + 4 * p.x, 4);
  cairo_surface_destroy(s);
  return v & 0xffffff;
}

TEST_F(MonitorTest, ShowRasterAsAPicture) {
  ok("load " + kDir + "/sum.img");
  EXPECT_EQ(ok("show raster 39 png tube.png"), "drew the raster (32 x 32 spots) in tube.png\n");
  const std::string png = read_text("tube.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(big_endian(png, 16), static_cast<std::uint32_t>(raster_png_size().width));
  EXPECT_EQ(big_endian(png, 20), static_cast<std::uint32_t>(raster_png_size().height));
  EXPECT_GE(raster_png_size().width, 32 * 8);
  // Tube 39: word 0100 holds 5 (lit), 0101 sum's 0 (dark).
  ASSERT_EQ(mon_.machine().memory[0101], 0);
  EXPECT_NE(pixel("tube.png", raster_png_spot(0100)), pixel("tube.png", raster_png_spot(0101)));
  EXPECT_EQ(pixel("tube.png", raster_png_spot(0101)), pixel("tube.png", raster_png_spot(0777)));  // both 0
  // The read-around record: a word the program reads (x, 0103) is disturbed, one it never touches is not.
  EXPECT_NE(bad("show raster png ra.png").find("read-around accounting is off"), std::string::npos);
  EXPECT_FALSE(fs::exists("ra.png"));
  ok("set readaround count");
  ok("run");
  ok("show raster png ra.png");
  const std::optional<RasterFace> face = raster_face(mon_.machine(), std::nullopt);
  ASSERT_TRUE(face);
  const auto* begin = face->spot.begin();
  const auto disturbed = std::find_if(begin, face->spot.end(), [](double v) { return v > 0; });
  const auto quiet = std::find(begin, face->spot.end(), 0.0);
  ASSERT_NE(disturbed, face->spot.end());
  ASSERT_NE(quiet, face->spot.end());
  EXPECT_NE(pixel("ra.png", raster_png_spot(static_cast<unsigned>(disturbed - begin))),
            pixel("ra.png", raster_png_spot(static_cast<unsigned>(quiet - begin))));
  // An unwritable target leaves nothing behind.
  EXPECT_NE(bad("show raster png no-such-folder/ra.png", Outcome::Failed).find("no-such-folder"), std::string::npos);
  EXPECT_FALSE(fs::exists("no-such-folder"));
}

TEST_F(MonitorTest, LimitsTraceAndReports) {
  ok("load " + kDir + "/sum.img");
  ok("run 10");
  EXPECT_EQ(mon_.machine().orders, 10u);
  EXPECT_EQ(mon_.last_stop().reason, StopReason::OrderLimit);
  ok("continue 1ms");
  EXPECT_EQ(mon_.last_stop().reason, StopReason::TimeLimit);
  EXPECT_GE(mon_.machine().clock, 1'000'000 + 0);

  // A trace of the loop's first word only, in trace_line's format.
  ok("load " + kDir + "/sum.img");  // run and reset keep the memory as the program left it
  ok("trace loop.trace loop..loop");
  ok("continue");
  ok("trace off");
  std::ifstream in("loop.trace");
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "0000 L  LOAD   0101 | A 00000000000000 R 00000000000000 | 0.000");
  int lines = 1;
  for (std::string l; std::getline(in, l);) ++lines;
  EXPECT_EQ(lines, 12);  // six passes, two orders each

  EXPECT_NE(ok("show breakdown").find("  main                             44"), std::string::npos);
  EXPECT_NE(ok("show drum").find("drum: word "), std::string::npos);
  EXPECT_EQ(ok("show readaround"), "read-around accounting is off (set readaround count)\n");
  ok("set readaround count");
  ok("load " + kDir + "/sum.img");
  ok("run");
  EXPECT_NE(ok("show readaround").find("read-around"), std::string::npos);
  EXPECT_NE(ok("help break").find("break loop do examine A; history 3; continue"), std::string::npos);
  EXPECT_NE(ok("show stop").find("stopped: halt"), std::string::npos);
  ok("assert clock == 2336.833338ms");  // 1,403.5 ms at 10 characters a second, a PRW (14) slower at 6
  ok("assert clock > 1s");
  ok("assert printer contains \"22\"");
}

// A run's limit counts the orders it ran, not the machine's count, which a
// breakpoint's `reset` sets back to 0; and the session's budget
// (`--max-orders`) ends every run once spent, whatever names the run.
TEST_F(MonitorTest, LimitsCountWhatTheRunRanAndTheBudgetEndsEveryRun) {
  ok("load " + kDir + "/sum.img");
  ok("break done do reset; continue");  // endless without a limit: done, reset, the loop, done ...
  ok("run 200");
  EXPECT_EQ(mon_.last_stop().reason, StopReason::OrderLimit);
  EXPECT_LT(mon_.machine().orders, 200u);  // the count was reset on the way

  ok("load " + kDir + "/sum.img");  // the run left the loop's count spent
  mon_.limit_orders(30);
  ok("run");  // the same endless breakpoint, no limit but the budget
  EXPECT_EQ(mon_.last_stop().reason, StopReason::OrderLimit);
  const std::uint64_t spent = mon_.machine().orders;
  ok("co");  // a prefix of continue: the same budget, spent
  EXPECT_EQ(mon_.last_stop().reason, StopReason::OrderLimit);
  ok("step 5");
  EXPECT_EQ(mon_.machine().orders, spent);
}

TEST_F(MonitorTest, CtrlCStopsARunBetweenOrdersWithTheStateIntact) {
  Image image;
  image.set(0, orders(Op::Add, 1, Op::JumpLeft, 0));  // forever: A += 1
  image.set(1, 1);
  save_image("forever.img", image);
  ok("load forever.img");
  std::thread ctrl_c([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    std::raise(SIGINT);
  });
  const Outcome o = mon_.execute("run");
  ctrl_c.join();
  EXPECT_EQ(o, Outcome::Interrupted);  // a script stops here (exit code 130)
  EXPECT_EQ(mon_.last_stop().reason, StopReason::Interrupted);
  const Machine& m = mon_.machine();
  EXPECT_GT(m.orders, 0u);
  EXPECT_EQ(m.a, static_cast<Word>((m.orders + 1) / 2));  // each ADD counted, nothing half done
  const std::uint64_t before = m.orders;
  ok("step 2");
  EXPECT_EQ(mon_.machine().orders, before + 2);
}

TEST_F(MonitorTest, QuitGivesItsCodeOrTheStopsCode) {
  std::istringstream script("load " + kDir + "/sum.img\nrun 3\nquit stop\necho no\n");
  EXPECT_EQ(mon_.run_script(script, "q"), exit_code(StopReason::OrderLimit));
  std::istringstream script2("quit 7\n");
  EXPECT_EQ(mon_.run_script(script2, "q"), 7);
}

}  // namespace
}  // namespace maniac::monitor
