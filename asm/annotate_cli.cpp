// `maniac annotate PROGRAM [--state FILE]`: the program's source (or an
// image's disassembly) with the orders and machine time of a run on each
// line, from a saved state or from a run it makes itself.
#include <fmt/format.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "asm/annotate.hpp"
#include "asm/assembler.hpp"
#include "asm/disassembler.hpp"
#include "emulator/cli.hpp"
#include "emulator/devices.hpp"
#include "emulator/drum.hpp"
#include "emulator/image.hpp"
#include "emulator/files/outputs.hpp"
#include "emulator/run_report.hpp"
#include "emulator/state.hpp"

namespace maniac {

namespace {

struct AnnotateOptions {
  std::string program, state, tape, drum, out, profile = "maniac";
  std::uint64_t max_orders = 10'000'000'000ull;
};

constexpr Nanoseconds kMaxTime = 100LL * 3600 * 1'000'000'000;  // as `maniac run`'s default --max-time

void run_annotate(const AnnotateOptions& o) {
  Outputs outputs({o.program, o.state, o.tape, o.drum});
  if (!o.out.empty() && o.out != "-") outputs.check(o.out);
  const assembly::FileReader reader = assembly::disk_reader();
  std::string contents, why;
  if (!reader(o.program, contents, why)) throw std::runtime_error(fmt::format("cannot read {}: {}", o.program, why));
  // An image is annotated by its disassembly, which assembles back to it word for word.
  const bool image = contents.starts_with("maniac-image");
  std::string name = o.program;
  if (image) {
    contents = assembly::disassemble(parse_image(o.program, contents));
    name = o.program + " (disassembled)";
  }
  const assembly::Assembly a = assembly::assemble(name, contents, reader);
  if (!a.ok()) {
    say_error(assembly::format_diagnostics(a));
    exit_with(kExitBadInput);
  }

  std::unique_ptr<Machine> m;
  std::string title;
  if (!o.state.empty()) {
    if (!o.tape.empty() || !o.drum.empty()) throw CLI::ValidationError("--state", "a saved state brings its own tape and drum");
    m = std::make_unique<Machine>(load_state(o.state));
    title = fmt::format("{} with the saved state {} (profile {})", o.program, o.state, m->profile().name);
    std::size_t differ = 0;
    for (std::uint32_t w = 0; w < kMemoryWords; ++w) differ += a.image().present.test(w) && a.image().words[w] != m->memory[w];
    if (differ != 0)
      title += fmt::format("\n; note: {} of the program's words differ in the state's memory (rewritten by the run, or another program)", differ);
  } else {
    m = std::make_unique<Machine>(find_profile(o.profile));
    m->load(a.image());
    if (!o.tape.empty()) m->tape = load_tape(o.tape);
    else if (a.encoded.has_tape) m->tape.words = a.encoded.tape;
    if (!o.drum.empty()) m->drum = load_drum(o.drum, m->profile().drum_words);
    else if (a.encoded.has_drum) m->drum = parse_drum(o.program + " (its .drum data)", assembly::format_drum_file(a), m->profile().drum_words);
    const Stop stop = m->run({o.max_orders, kMaxTime});
    title = fmt::format("{} run on profile {}, {}", o.program, o.profile, describe_stop(*m, stop));
    if (title.ends_with('\n')) title.pop_back();
  }
  const std::string text = assembly::annotate(a, m->breakdown(), title);
  if (o.out.empty() || o.out == "-") {
    fmt::print("{}", text);
    return;
  }
  outputs.put(o.out, text);
  outputs.commit();
}

}  // namespace

void register_annotate_command(CLI::App& app) {
  auto o = std::make_shared<AnnotateOptions>();
  CLI::App* cmd = app.add_subcommand("annotate", "The source with each line's orders and machine time from a run (like callgrind_annotate)");
  cmd->add_option("PROGRAM", o->program, "assembly source (.mas) or memory image (annotated by its disassembly)")->required();
  cmd->add_option("--state", o->state, "take the counts from this saved state (maniac run --save-state) instead of running");
  cmd->add_option("--tape", o->tape, "input tape for the run (default: the program's own .tape data)");
  cmd->add_option("--drum", o->drum, "drum contents for the run (default: the program's own .drum data)");
  cmd->add_option("--profile", o->profile, "machine profile for the run")->capture_default_str();
  add_count(cmd, "--max-orders", o->max_orders, "stop the run after this many orders", 1, ~std::uint64_t{0} >> 1);
  cmd->add_option("-o,--out,--output", o->out, "write the annotated source here (default: standard output)");
  cmd->footer("Example: maniac annotate prog.mas            (runs prog.mas, then annotates it)\n"
              "         maniac run prog.img --save-state run.state && maniac annotate prog.mas --state run.state");
  cmd->callback([o] { guarded("annotate", [&] { run_annotate(*o); }); });
}

}  // namespace maniac
