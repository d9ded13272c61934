// Every reader of the machine's files must turn any bytes into either a value
// or an InputError: no crash, no hang, no other exception. The first byte
// picks the format. A state is sealed first (format 3), so that the fuzzer
// reaches the entries behind the checksum; format 5 is the file as it comes.
// A state that parses is also run, within limits (a sealed file is untrusted
// input: issue #20, D1): the run must stop by them, and a hang is a finding.
#include <cstdint>
#include <string>

#include "emulator/devices.hpp"
#include "emulator/drum.hpp"
#include "emulator/image.hpp"
#include "emulator/machine.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/profile.hpp"
#include "emulator/files/sealed_file.hpp"
#include "emulator/state.hpp"

namespace {
// 20,000 orders or 20 ms of machine time, whichever comes first.
void run_within_limits(maniac::Machine m) {
  const std::uint64_t orders = m.orders;
  m.run({20'000, 20'000'000});
  if (m.orders > orders + 20'000) __builtin_trap();  // ran past its order limit
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 6) {
      case 0: {
        const maniac::Image im = maniac::parse_image("fuzz.img", text);
        if (!(maniac::parse_image("again.img", maniac::format_image(im)) == im)) __builtin_trap();
        break;
      }
      case 1: maniac::parse_tape("fuzz.tape", text); break;
      case 2: maniac::parse_drum("fuzz.drum", text, 4096); break;
      case 3: run_within_limits(maniac::parse_state("fuzz.state", maniac::seal(text))); break;
      case 4: maniac::parse_profile("fuzz.toml", text); break;
      case 5: run_within_limits(maniac::parse_state("fuzz.state", text)); break;
    }
  } catch (const maniac::InputError&) {
  }
  return 0;
}
