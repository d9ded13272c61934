// `maniac printout`: a run's printer output read back in physical units, by
// the lines the program declares with `.printout` in its own source (kept in
// its image): no scale is written down twice.
#include <fmt/format.h>

#include <iostream>
#include <iterator>
#include <memory>

#include "asm/assembler.hpp"
#include "emulator/files/atomic_file.hpp"
#include "emulator/cli.hpp"
#include "emulator/image.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/printout.hpp"
#include "sim/programs/program.hpp"

namespace maniac {

namespace {

// The declarations of a program given as an image, a source, or a historical program's name.
std::vector<PrintoutShape> declared_lines(const std::string& program, const std::string& name) {
  if (!name.empty()) return sim::assemble_program(sim::historical_program(name).info().source).image.printout;
  if (program.ends_with(".mas")) {
    const assembly::Assembly a = assembly::assemble(program, read_file(program));
    if (!a.ok()) throw std::runtime_error(fmt::format("{} does not assemble:\n{}", program, assembly::format_diagnostics(a)));
    return a.image().printout;
  }
  return load_image(program).printout;
}

}  // namespace

void register_printout_command(CLI::App& app) {
  struct Options {
    std::vector<std::string> files;
    std::string program;
    int points = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "printout", "Decode a run's printer output by the scales its program declares (.printout lines in its source): a table in physical units");
  cmd->add_option("files", o->files, "PROGRAM PRINTOUT: the program's image (.img) or source (.mas), then the printer's output "
                                     "(- for standard input); with --program only PRINTOUT")
      ->expected(1, 2);
  cmd->add_option("--program", o->program, "A historical program by name (neighbour, neighbour-tight, jacobian, ...) instead of PROGRAM");
  CLI::Option* cmd_points = cmd->add_option("--points", o->points, "Rows of a dump the program does not mark (the Jacobian program's final positions): the run's points")
      ->check(CLI::Range(0, 1 << 20));
  cmd->footer("Example: maniac run neighbour.img --tape problem1.tape --printer-out problem1.out && "
              "maniac printout neighbour.img problem1.out");
  cmd->callback([o, cmd_points] {
    guarded("printout", [&] {
      if (o->files.size() != (o->program.empty() ? 2u : 1u))
        throw CLI::ValidationError("printout", o->program.empty() ? "give PROGRAM and PRINTOUT (or --program NAME and PRINTOUT)"
                                                                   : "with --program give only PRINTOUT");
      const std::string& printout = o->files.back();
      const std::vector<PrintoutShape> shapes = declared_lines(o->program.empty() ? o->files.front() : "", o->program);
      // An unmarked dump's rows are two or one bare words, as the cycle lines
      // are: without the count they would be read as more cycles, silently.
      for (const PrintoutShape& shape : shapes)
        if (shape.role == PrintoutShape::Role::Dump && shape.tag.empty() && cmd_points->count() == 0)
          throw CLI::ValidationError(
              "printout", fmt::format("the program's dump is not marked ({}): its rows look like cycle lines; give --points N, "
                                      "the run's points (maniac scene --scene S shows them), or --points 0 for a run "
                                      "that stopped before its dump",
                                      format_printout_shape(shape)));
      const std::string text = printout == "-" ? std::string(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()) : read_file(printout);
      const DecodedPrintout decoded = decode_printout(shapes, text, printout == "-" ? "<stdin>" : printout, o->points);
      fmt::print("{}", format_decoded_printout(decoded));
    });
  });
}

}  // namespace maniac
