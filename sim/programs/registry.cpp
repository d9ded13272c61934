// The historical programs, in the report's order. Adding one: its source in
// asm/programs/, a class implementing HistoricalProgram in its own file, a
// line here (docs/architecture.md, "Adding a program").
#include <fmt/format.h>

#include "emulator/files/input_error.hpp"
#include "sim/programs/program.hpp"

namespace maniac::sim {

// Each defined in the program's own file.
const HistoricalProgram& neighbour_program();
const HistoricalProgram& jacobian_program();
const HistoricalProgram& neighbour_tight_program();
const HistoricalProgram& metropolis_program();

const std::vector<const HistoricalProgram*>& historical_programs() {
  static const std::vector<const HistoricalProgram*> all = {&neighbour_program(), &neighbour_tight_program(), &jacobian_program(),
                                                            &metropolis_program()};
  return all;
}

namespace {
std::string names() {
  std::string out;
  for (const HistoricalProgram* p : historical_programs()) out += (out.empty() ? "" : ", ") + p->info().name;
  return out;
}
}  // namespace

const HistoricalProgram& historical_program(const std::string& name) {
  for (const HistoricalProgram* p : historical_programs())
    if (p->info().name == name) return *p;
  throw InputError({}, fmt::format("no historical program is named '{}'", name), names());
}

std::vector<const HistoricalProgram*> programs_of(Method method) {
  std::vector<const HistoricalProgram*> out;
  for (const HistoricalProgram* p : historical_programs())
    if (p->info().method == method) out.push_back(p);
  return out;
}

const HistoricalProgram& program_for(const Scene& scene) {
  if (!scene.program.empty()) {
    for (const HistoricalProgram* p : historical_programs())
      if (p->info().name == scene.program) return *p;
    throw InputError({scene.file, 0, 0}, fmt::format("program = \"{}\" names no historical program", scene.program), names());
  }
  if (const auto of = programs_of(scene.method); !of.empty()) return *of.front();
  throw InputError({scene.file, 0, 0}, "no historical program runs this scene's method", names());
}

}  // namespace maniac::sim
