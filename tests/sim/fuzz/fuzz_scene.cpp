// Any bytes as a scene file must give either a checked scene or an InputError
// naming the file: no crash, no hang, no other exception. A scene that reads
// must also lay out its lattice (or say why not), as every run does first,
// and a small one is set up: its candidates, from the cell list (double) and
// the grid of words (40-bit), must equal the brute-force search's (issue #20,
// D9), and the 40-bit set-up may end only in a reported overflow.
#include <cstdint>
#include <string>

#include "emulator/files/input_error.hpp"
#include "sim/cell_list.hpp"
#include "sim/fixed40.hpp"
#include "sim/neighbours.hpp"
#include "sim/scene.hpp"
#include "sim/state.hpp"

namespace {

void check_candidates(const maniac::sim::Scene& s) {
  using namespace maniac::sim;
  if (s.method != Method::Neighbour || s.precision == Precision::Modern) return;
  if (s.precision == Precision::Fixed40) {
    try {
      Fixed40Model model(s);
      if (model.candidates().sites != model.candidates_by_brute_force().sites) __builtin_trap();
    } catch (const Overflow40&) {
    }
    return;
  }
  const Geometry g = make_geometry(s);
  const State state = make_lattice(s).state;
  SiteLists grid;
  nearest_by_cell_list(g, state, s.candidates, grid, 1, 4.0 * s.spacing);
  if (grid.sites != nearest_by_brute_force(g, state, s.candidates).sites) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const maniac::sim::Scene s = maniac::sim::parse_scene(text, "fuzz.toml");
    // The reader allows up to 10^7 sites; laying out that many is correct but
    // slow, and a fuzzer wants thousands of inputs a second. The brute-force
    // search the set-up is checked against is O(N^2): a few hundred sites.
    const double sites = (s.right - s.left) / s.spacing * ((s.top - s.bottom) / s.spacing);
    if (sites <= 1e5) (void)maniac::sim::make_lattice(s);
    if (sites <= 300) check_candidates(s);
  } catch (const maniac::InputError& e) {
    if (e.where().file != "fuzz.toml") __builtin_trap();
  }
  return 0;
}
