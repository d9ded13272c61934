// Any bytes as a scene file must give either a checked scene or an InputError
// naming the file: no crash, no hang, no other exception. A scene that reads
// must also lay out its lattice (or say why not), as every run does first.
#include <cstdint>
#include <string>

#include "emulator/files/input_error.hpp"
#include "sim/scene.hpp"
#include "sim/state.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const maniac::sim::Scene s = maniac::sim::parse_scene(text, "fuzz.toml");
    // The reader allows up to 10^7 sites; laying out that many is correct but
    // slow, and a fuzzer wants thousands of inputs a second.
    const double sites = (s.right - s.left) / s.spacing * ((s.top - s.bottom) / s.spacing);
    if (sites <= 1e5) (void)maniac::sim::make_lattice(s);
  } catch (const maniac::InputError& e) {
    if (e.where().file != "fuzz.toml") __builtin_trap();
  }
  return 0;
}
