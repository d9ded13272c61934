// libFuzzer target: any bytes as assembly source must give either an image or
// located errors, never a crash, a hang or a sanitizer report. When the input
// assembles, its image must survive the disassembler and the image file
// format unchanged; that check turns the fuzzer into a round-trip test.
// How to build and run it: docs/reliability.md.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "asm/assembler.hpp"
#include "asm/disassembler.hpp"
#include "asm/listing.hpp"
#include "emulator/image.hpp"

namespace {

using maniac::assembly::Assembly;

// The input may include itself (a loop), a small library, or a missing file.
maniac::assembly::FileReader reader_for(const std::string& input) {
  return [input](const std::string& path, std::string& contents, std::string& error) {
    static const std::map<std::string, std::string> library{
        {"lib.mas", ".macro TWICE a\n        ADD a\n        ADD a\n.endm\nlib_x: .word 1\n"},
        {"sub/deep.mas", ".include \"../lib.mas\"\n"},
    };
    if (path == "fuzz.mas") {
      contents = input;
      return true;
    }
    const auto it = library.find(path);
    if (it == library.end()) {
      error = "No such file or directory";
      return false;
    }
    contents = it->second;
    return true;
  };
}

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_assembler: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;  // far beyond any real program; keeps each run short
  const std::string input(reinterpret_cast<const char*>(data), size);
  const Assembly a = maniac::assembly::assemble("fuzz.mas", input, reader_for(input));
  if (!a.ok()) {
    const std::string text = maniac::assembly::format_diagnostics(a);
    if (text.find(": error: ") == std::string::npos) fail("errors without a message", text);
    return 0;
  }
  (void)maniac::assembly::format_listing(a, true);
  (void)maniac::assembly::format_tape_file(a);
  (void)maniac::assembly::format_drum_file(a);
  const std::string image_text = maniac::format_image(a.image());
  if (!(maniac::parse_image("fuzz.img", image_text) == a.image())) fail("image file does not read back", image_text);
  const std::string source = maniac::assembly::disassemble(a.image());
  const Assembly back = maniac::assembly::assemble("disassembled.mas", source, reader_for(""));
  if (!back.ok()) fail("disassembly does not assemble", maniac::assembly::format_diagnostics(back) + source);
  if (!(back.image() == a.image())) fail("disassembly assembles to another image", source);
  return 0;
}
