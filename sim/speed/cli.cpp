// `maniac bench speed`: the emulator against the native 40-bit model of the same computation, timed in one run.
#include "emulator/cli.hpp"

namespace maniac {

void register_speed_commands(CLI::App& bench) { (void)bench; }

}  // namespace maniac
