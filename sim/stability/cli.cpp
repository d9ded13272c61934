// `maniac bench stability`: numerical stability under stress: long runs, time step, close encounters, ensembles, faults.
#include "emulator/cli.hpp"

namespace maniac {

void register_stability_commands(CLI::App& bench) { (void)bench; }

}  // namespace maniac
