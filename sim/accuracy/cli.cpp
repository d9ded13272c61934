// `maniac bench accuracy`: run time against error: work-precision diagrams, and the job list that runs sweeps.
#include "emulator/cli.hpp"

namespace maniac {

void register_accuracy_commands(CLI::App& bench) { (void)bench; }

}  // namespace maniac
