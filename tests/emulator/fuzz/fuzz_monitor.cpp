// Any bytes as monitor command lines, run one by one on a small program
// (tests/emulator/monitor/sum.img, which has symbols): every line must end in
// output or a complaint, never a crash, a hang or a sanitizer report.
//
// Two kinds of line are left out. Those naming files (load, save, restore,
// trace, set profile PATH) would read or write the host's files, and throttle
// sleeps in real time. A run must carry a small limit, because the fuzzer
// deposits its own endless loops and wants thousands of inputs a second.
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "emulator/files/home.hpp"
#include "emulator/console/monitor.hpp"

namespace {

using namespace maniac::monitor;

bool touches_host(std::string_view line) {
  std::string lower(line);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* word : {"load", "save", "restore", "trace", "throttle"})
    if (lower.find(word) != std::string::npos) return true;
  return lower.find("profile") != std::string::npos && lower.find('/') != std::string::npos;
}

constexpr std::uint64_t kMaxOrders = 2000;
constexpr maniac::Nanoseconds kMaxTime = 20'000'000;  // 20 ms of machine time
constexpr int kMaxRuns = 16;                            // runs in one input

// Empty when the line does not run the machine; else whether its limit is small enough.
std::optional<bool> run_within_limit(std::string_view line) {
  std::vector<Token> t;
  try {
    t = tokenize(line);
  } catch (const CommandError&) {
    return std::nullopt;  // the monitor complains about it, which is worth fuzzing
  }
  if (t.empty()) return std::nullopt;
  const std::string name = t[0].text.substr(0, t[0].text.find('/'));
  const bool step = same_word(name, "step") || same_word(name, "s");
  bool runs = step;
  for (const char* r : {"run", "continue", "c", "cont", "go"}) runs = runs || same_word(name, r);
  if (!runs) return std::nullopt;
  if (t.size() < 2) return step;  // step alone is one order
  if (const auto ns = parse_time(t[1].text, false)) return *ns <= kMaxTime;
  if (const auto n = parse_number(t[1].text, 10)) return *n <= kMaxOrders;
  return true;  // not a limit: the monitor complains, which is worth fuzzing
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string image = maniac::home_path("tests/emulator/monitor/sum.img");
  std::ostringstream out, err;
  Monitor monitor(out, err);
  monitor.load_file(image);
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  int runs = 0;
  for (std::size_t at = 0; at < input.size();) {
    const std::size_t end = std::min(input.find('\n', at), input.size());
    const std::string_view line = input.substr(at, end - at);
    at = end + 1;
    const std::optional<bool> run = run_within_limit(line);
    if (touches_host(line) || (run && (!*run || ++runs > kMaxRuns))) continue;
    if (monitor.execute(line) == Outcome::Quit) break;
  }
  return 0;
}
