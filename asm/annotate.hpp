// The source annotated with what a run spent on it, as callgrind_annotate
// annotates C: for each line its executions (orders run from the words it
// assembled) and machine time, then the program sections (sec_NAME). The
// counts are the run's ledger (Machine::breakdown), so they add up to the
// run's totals. A macro call's line carries its expansion's orders.
#pragma once

#include <string>

#include "asm/assembler.hpp"
#include "emulator/machine.hpp"

namespace maniac::assembly {

// `title`: what ran (the files, the profile), for the first line.
std::string annotate(const Assembly& a, const Breakdown& b, const std::string& title);

}  // namespace maniac::assembly
