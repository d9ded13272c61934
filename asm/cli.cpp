// maniac asm and maniac disasm.
#include <fmt/core.h>

#include <filesystem>
#include <string>

#include "asm/assembler.hpp"
#include "asm/disassembler.hpp"
#include "asm/listing.hpp"
#include "emulator/files/atomic_file.hpp"
#include "emulator/cli.hpp"
#include "emulator/image.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/files/outputs.hpp"

namespace maniac {

namespace {

struct AsmOptions {
  std::string source;
  std::string image;
  std::string listing;
  bool xref = false;
  std::string tape;
  std::string drum;
};

std::string beside(const std::string& source, const char* extension) {
  return std::filesystem::path(source).replace_extension(extension).string();
}

void run_assembler(const AsmOptions& o) {
  const std::string image_path = o.image.empty() ? beside(o.source, ".img") : o.image;
  const std::string tape_path = o.tape.empty() ? beside(o.source, ".tape") : o.tape;
  const std::string drum_path = o.drum.empty() ? beside(o.source, ".drum") : o.drum;
  // Every output checked before the source is read: none may be the source
  // (`maniac asm prog.img` would write its image over it).
  Outputs outputs({o.source});
  try {
    outputs.check(image_path);
    if (o.listing != "-") outputs.check(o.listing);
    if (!o.tape.empty()) outputs.check(tape_path);
    if (!o.drum.empty()) outputs.check(drum_path);
  } catch (const std::exception& e) {
    say_error(fmt::format("maniac asm: {}\n", e.what()));
    exit_with(1);
  }
  // The assembler's own reader: it refuses a folder (which a stream would
  // open and read as an empty file).
  const assembly::FileReader reader = assembly::disk_reader();
  std::string contents, why;
  if (!reader(o.source, contents, why)) {
    say_error(fmt::format("maniac asm: cannot read {}: {}\n", o.source, why));
    exit_with(1);
  }
  const assembly::Assembly a = assembly::assemble(o.source, contents, reader);
  if (!a.ok()) {
    say_error(assembly::format_diagnostics(a));
    exit_with(1);
  }
  // Everything is formatted before anything is written, and written
  // together: all the files or, when one cannot be written, none.
  const std::string listing_text = o.listing.empty() ? "" : assembly::format_listing(a, o.xref);
  try {
    if (a.encoded.has_tape && o.tape.empty()) outputs.check(tape_path);
    if (a.encoded.has_drum && o.drum.empty()) outputs.check(drum_path);
    outputs.put(image_path, format_image(a.image()));
    if (!o.tape.empty() || a.encoded.has_tape) outputs.put(tape_path, assembly::format_tape_file(a));
    if (!o.drum.empty() || a.encoded.has_drum) outputs.put(drum_path, assembly::format_drum_file(a));
    if (o.listing != "-") outputs.put(o.listing, listing_text);
    outputs.commit();
  } catch (const std::exception& e) {
    say_error(fmt::format("maniac asm: {}\n", e.what()));
    exit_with(1);
  }
  if (o.listing == "-") fmt::print("{}", listing_text);
}

void run_disassembler(const std::string& image_path, const std::string& out) {
  std::string text;
  try {
    text = assembly::disassemble(load_image(image_path));
  } catch (const std::exception& e) {
    say_error(fmt::format("maniac disasm: {}\n", e.what()));
    exit_with(1);
  }
  if (out.empty() || out == "-") {
    fmt::print("{}", text);
    return;
  }
  try {
    Outputs outputs({image_path});
    outputs.check(out);
    outputs.put(out, text);
    outputs.commit();
  } catch (const std::exception& e) {
    say_error(fmt::format("maniac disasm: {}\n", e.what()));
    exit_with(1);
  }
}

}  // namespace

void register_annotate_command(CLI::App& app);  // asm/annotate_cli.cpp

void register_assembler_commands(CLI::App& app) {
  register_annotate_command(app);
  auto options = std::make_shared<AsmOptions>();
  CLI::App* as = app.add_subcommand("asm", "Assemble a MANIAC I program into a memory image (see docs/assembly.md)");
  as->add_option("FILE", options->source, "assembly source")->required();
  as->add_option("-o,--out,--output", options->image, "memory image to write (default: FILE with .img)");
  as->add_option("--listing", options->listing, "write a listing (- for standard output)");
  as->add_flag("--xref", options->xref, "add a cross-reference to the listing")->needs("--listing");
  as->add_option("--tape-out", options->tape, "input tape file to write (default: FILE with .tape, if the program has .tape data)");
  as->add_option("--drum-out", options->drum, "drum file to write (default: FILE with .drum, if the program has .drum data)");
  as->footer(
      "Errors are reported as file:line:col with the source line; with any error, nothing is written and the exit "
      "code is 1.");
  as->callback([options] { run_assembler(*options); });

  auto image = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* dis = app.add_subcommand("disasm", "Print a memory image as assembly source that assembles back to it");
  dis->add_option("IMAGE", *image, "memory image")->required();
  dis->add_option("-o,--out,--output", *out, "write the source here instead of standard output");
  dis->callback([image, out] { run_disassembler(*image, *out); });
}

}  // namespace maniac
