#include "asm/assembler.hpp"

#include <fmt/format.h>

#include "asm/names.hpp"
#include "asm/reader.hpp"
#include "emulator/devices.hpp"
#include "emulator/files/text_lines.hpp"

namespace maniac::assembly {

Assembly assemble(const std::string& name, const std::string& contents, const FileReader& reader) {
  Assembly a;
  Reporter report(a.program.files, a.program.expansions);
  read_program(name, contents, reader, a.program, report);
  Names names(a.program, report);
  lay_out(a.program, names, report, a.layout);
  encode(a.program, names, a.layout, report, a.encoded);
  // A file of nothing but blank lines and comments is a mistake (the wrong
  // file, or one cut short); a file of directives alone is a legal, empty image.
  if (a.program.statements.empty() && !report.any())
    report.error_in_file(name, "nothing to assemble (expected at least one order, data word or directive)");
  a.diagnostics = report.diagnostics();
  return a;
}

std::string format_diagnostics(const Assembly& a) {
  std::string out;
  for (const Diagnostic& d : a.diagnostics) out += format_diagnostic(d);
  if (!a.diagnostics.empty())
    out += fmt::format("{} error{}\n", a.diagnostics.size(), a.diagnostics.size() == 1 ? "" : "s");
  return out;
}

std::string format_tape_file(const Assembly& a) { return format_tape(Tape{a.encoded.tape, 0}); }

std::string format_drum_file(const Assembly& a) {
  std::string out = "maniac-drum 1\n";
  for (const auto& [address, w] : a.encoded.drum) out += fmt::format("{} {}\n", octal(static_cast<std::uint64_t>(address), 6), octal_word(w));
  return out;
}

}  // namespace maniac::assembly
