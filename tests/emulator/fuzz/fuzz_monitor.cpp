// Any bytes as monitor command lines, run one by one on a small program
// (tests/emulator/monitor/sum.img, which has symbols): every line must end in
// output or a complaint, never a crash, a hang or a sanitizer report.
//
// The monitor's own order budget bounds the runs, whatever form they take
// (run, a prefix such as `co`, a breakpoint's `reset; continue`): the fuzzer
// deposits its own endless loops and wants thousands of inputs a second.
// Commands that reach the host are left out: those naming files (load, save,
// restore, trace, do, set profile PATH), and throttle, which sleeps in real
// time. The monitor says which command a word names, prefixes included.
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "emulator/files/home.hpp"
#include "emulator/console/monitor.hpp"

namespace {

using maniac::monitor::Monitor;

std::string lower(std::string_view text) {
  std::string s(text);
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Whether a command (a line, or one of a breakpoint's commands) reaches the host.
bool touches_host(std::string_view command) {
  const std::size_t start = command.find_first_not_of(" \t");
  if (start == std::string_view::npos) return false;
  command.remove_prefix(start);
  std::string_view word = command.substr(0, command.find_first_of(" \t/"));
  const std::string_view name = Monitor::command_named(word);
  for (const char* host : {"load", "save", "restore", "trace", "do", "throttle", "attach", "detach"})
    if (name == host) return true;
  const std::string text = lower(command);
  if (name == "set") return text.find("throttle") != std::string::npos || text.find('/') != std::string::npos;
  if (name == "show" || name == "registers") return text.find("png") != std::string::npos;  // show raster ... png FILE writes a file
  return false;
}

// A breakpoint's commands follow `do`, separated by `;`: each is checked too.
bool line_touches_host(std::string_view line) {
  if (touches_host(line)) return true;
  const std::string text = lower(line);
  const std::size_t actions = text.find(" do ");
  if (actions == std::string::npos) return false;
  for (std::size_t at = actions + 4; at <= line.size();) {
    const std::size_t end = std::min(line.find(';', at), line.size());
    if (touches_host(line.substr(at, end - at))) return true;
    at = end + 1;
  }
  return false;
}

constexpr std::uint64_t kOrdersPerInput = 40'000;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string image = maniac::home_path("tests/emulator/monitor/sum.img");
  std::ostringstream out, err;
  Monitor monitor(out, err);
  monitor.load_file(image);
  monitor.limit_orders(kOrdersPerInput);
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  for (std::size_t at = 0; at < input.size();) {
    const std::size_t end = std::min(input.find('\n', at), input.size());
    const std::string_view line = input.substr(at, end - at);
    at = end + 1;
    if (line_touches_host(line)) continue;
    if (monitor.execute(line) == maniac::monitor::Outcome::Quit) break;
  }
  return 0;
}
