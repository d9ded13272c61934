// Saved machine state: everything a run needs to go on exactly as if it had
// never stopped — memory, registers, control, clock, counters, drum, tape and
// its position, printer output, read-around counters and their random state,
// and the time ledger. The format ("maniac-state 3", sealed with a checksum:
// emulator/files/sealed_file.hpp) is in docs/machine.md.
#pragma once

#include <string>

#include "emulator/machine.hpp"

namespace maniac {

std::string format_state(const Machine& machine);
// The profile is found by the name the state records (find_profile).
Machine parse_state(const std::string& file_name, std::string contents);
void save_state(const std::string& path, const Machine& machine);  // atomic
Machine load_state(const std::string& path);

}  // namespace maniac
