// `maniac run`: load an image (or a saved state), run it to a stop, and say
// why it stopped, what it printed and where the machine time went.
#include <fmt/format.h>

#include <csignal>
#include <cstdio>
#include <unistd.h>
#include <memory>
#include <optional>

#include "emulator/files/atomic_file.hpp"
#include "emulator/cli.hpp"
#include "emulator/machine.hpp"
#include "emulator/files/outputs.hpp"
#include "emulator/run_report.hpp"
#include "emulator/console/monitor_parse.hpp"
#include "emulator/console/run_watch.hpp"
#include "emulator/state.hpp"
#include "emulator/trace.hpp"

namespace maniac {

namespace {

// Machine time given as a number and a unit (90s, 3min, 2h, 500ms, 100us): the
// monitor's grammar (monitor_parse.hpp), one for the whole console; a bare
// number is seconds here. At least one nanosecond.
std::optional<Nanoseconds> parse_machine_time(const std::string& text) {
  const bool bare = !text.empty() && text.find_first_not_of("0123456789.") == std::string::npos;
  const auto t = monitor::parse_time(bare ? text + "s" : text, false);
  if (!t || *t <= 0) return std::nullopt;
  return t;
}

struct RunOptions {
  std::string image, tape, drum, profile = "maniac", trace, save_state, load_state, printer_out, drum_out;
  std::string checkpoint, resume;
  std::string per_pass;  // a label (or location) whose passes are tabled
  std::string read_around, max_time = "100h";  // read_around empty: as loaded (off for an image)
  std::uint64_t max_orders = 10'000'000'000ull;
  std::uint64_t checkpoint_every = 0;
  double fault_rate = 0;
  std::uint64_t seed = 1;
  bool stop_on_overflow = false, show_profile = false, quiet = false;
};

constexpr double kHeartbeatSeconds = 3;  // host seconds between the terminal's progress lines

Machine* running = nullptr;
extern "C" void on_interrupt(int) {
  RunWatch::user_interrupt();
  if (running != nullptr) running->interrupt = true;
}

// Ctrl-C (and a batch system's SIGTERM) stop the run between orders; the
// handler stays in place while the outputs are written, so a second signal
// cannot cut a write short (each output is whole or absent either way).
class InterruptScope {
 public:
  explicit InterruptScope(Machine& m) {
    running = &m;
    int_ = std::signal(SIGINT, on_interrupt);
    term_ = std::signal(SIGTERM, on_interrupt);
  }
  ~InterruptScope() {
    std::signal(SIGINT, int_);
    std::signal(SIGTERM, term_);
    running = nullptr;
  }
  void run_over() { running = nullptr; }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  void (*int_)(int);
  void (*term_)(int);
};

int run_command(const RunOptions& o) {
  if (o.show_profile) {
    fmt::print("{}", describe_profile(find_profile(o.profile)));
    if (o.image.empty() && o.load_state.empty() && o.resume.empty()) return 0;
  }
  const std::string& state_file = o.resume.empty() ? o.load_state : o.resume;
  if (o.image.empty() + o.load_state.empty() + o.resume.empty() != 2)
    throw CLI::ValidationError("run", "give exactly one of IMAGE, --load-state or --resume");
  if ((o.checkpoint_every == 0) != o.checkpoint.empty())
    throw CLI::ValidationError("--checkpoint-every", "give --checkpoint-every N (orders, at least 1) with --checkpoint FILE");
  const auto policy = parse_read_around_policy(o.read_around.empty() ? "off" : o.read_around);
  if (!policy) throw CLI::ValidationError("--read-around", "expected off, count, warn, stop or inject");
  const auto max_time = parse_machine_time(o.max_time);
  if (!max_time) throw CLI::ValidationError("--max-time", "expected a machine time such as 90s, 3min, 2h, 500ms");
  if (!(o.fault_rate >= 0 && o.fault_rate <= 1)) throw CLI::ValidationError("--fault-rate", "expected a rate from 0 to 1");

  // Every output checked before any work: a bad path costs nothing, and no
  // output may overwrite an input (docs/reliability.md, "Outputs").
  const bool profile_is_a_file = o.profile.find('/') != std::string::npos || o.profile.ends_with(".toml");
  Outputs outputs({o.image, o.tape, o.drum, state_file, profile_is_a_file ? o.profile : std::string()});
  for (const std::string* path : {&o.printer_out, &o.drum_out, &o.save_state}) outputs.check(*path);
  if (!o.checkpoint.empty()) check_writable(o.checkpoint);  // may well be the --resume file it goes on from

  std::unique_ptr<Machine> m;
  Image image;
  if (!state_file.empty()) {
    m = std::make_unique<Machine>(load_state(state_file));
  } else {
    image = load_image(o.image);
    m = std::make_unique<Machine>(find_profile(o.profile));
    m->load(image);
    if (!o.drum.empty()) m->drum = load_drum(o.drum, m->profile().drum_words);
  }
  if (!o.tape.empty()) {
    const std::size_t position = state_file.empty() ? 0 : m->tape.position;
    m->tape = load_tape(o.tape);
    m->tape.position = std::min(position, m->tape.words.size());
  }
  m->stop_on_overflow = m->stop_on_overflow || o.stop_on_overflow;
  if ((!o.read_around.empty() && *policy != m->read_around.policy()) || o.fault_rate > 0) m->read_around = ReadAround(m->profile(), *policy, o.fault_rate, o.seed);

  // The trace goes to its file as the run makes it: its size is the disk's
  // business, not the memory's.
  if (!o.trace.empty()) {
    AtomicStream& trace = outputs.stream(o.trace);
    m->instruments.before_order = [&trace, &m](std::uint32_t slot) { trace.write(trace_line(*m, slot)); };
  }

  // --load-state counts the limits from the saved machine on, --resume from
  // the start of the run it continues, so that it stops where that would have.
  const std::uint64_t orders_before = o.resume.empty() ? m->orders : 0;
  const Nanoseconds clock_before = o.resume.empty() ? m->clock : 0;
  InterruptScope interrupts(*m);
  RunWatch watch;
  if (!o.per_pass.empty()) {
    std::string why;
    const monitor::Location at = monitor::parse_location(o.per_pass, monitor::Symbols(image.symbols), why);
    if (!why.empty()) throw CLI::ValidationError("--per-pass", fmt::format("expected a label or a location (0012, 0012R), got {}", why));
    watch.count_passes(*m, at.slot(), o.per_pass);
  }
  if (isatty(fileno(stderr)) != 0) watch.beat_every(*m, kHeartbeatSeconds, stderr);  // an endless loop shows
  const Stop stop = watch.run_to_limits(*m, o.max_orders ? orders_before + o.max_orders : 0, clock_before + *max_time,
                                        o.checkpoint_every, o.checkpoint);
  interrupts.run_over();

  // Outputs are written whole, and only once the run is over: all of them
  // or, when one cannot be written, none.
  if (!o.printer_out.empty()) outputs.put(o.printer_out, m->printer.output);
  if (!o.drum_out.empty()) outputs.put(o.drum_out, format_drum(m->drum));
  if (!o.save_state.empty()) outputs.put(o.save_state, format_state(*m));
  outputs.commit();

  // The printer's output alone on stdout (unless it went to --printer-out), as
  // the printer printed it, so that a redirected printout holds nothing else;
  // the run's own report on stderr.
  if (!o.quiet && o.printer_out.empty()) fmt::print("{}", m->printer.output);
  std::fflush(stdout);
  say_error(describe_stop(*m, stop));
  say_error(describe_breakdown(*m, sections_of(image.symbols)));
  say_error(watch.describe_passes(*m));
  if (m->read_around.policy() != ReadAroundPolicy::Off) say_error(m->read_around.report(8));
  for (const auto& w : m->warnings) say_error(fmt::format("warning: {}\n", w));
  return exit_code(stop.reason);
}

}  // namespace

void register_machine_commands(CLI::App& app) {
  register_monitor_command(app);
  auto o = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run a memory image on the emulated machine");
  run->add_option("image", o->image, "Memory image (maniac-image 1)");
  run->add_option("--tape", o->tape, "Input tape (maniac-tape 1)");
  run->add_option("--drum", o->drum, "Drum contents to load (maniac-drum 1)");
  run->add_option("--drum-out", o->drum_out, "Write the drum here when the run stops");
  run->add_option("--profile", o->profile, "Machine profile: a name in emulator/profiles or a path")->capture_default_str();
  run->add_flag("--show-profile", o->show_profile, "Print the profile's constants with their provenance");
  add_count(run, "--max-orders", o->max_orders, "Stop after this many orders (0: no limit)", 0, ~std::uint64_t{0} >> 1);
  run->add_option("--max-time", o->max_time, "Stop after this much machine time (90s, 3min, 2h)")->capture_default_str();
  run->add_option("--trace", o->trace, "Write one line per executed order to this file");
  run->add_option("--printer-out", o->printer_out, "Write the printer's output to this file (else it goes to standard output)");
  run->add_option("--save-state", o->save_state, "Save the whole machine when it stops");
  run->add_option("--load-state", o->load_state, "Continue from a saved machine instead of an image (limits count from it)");
  run->add_option("--checkpoint", o->checkpoint, "Save the whole machine here every --checkpoint-every orders");
  add_count(run, "--checkpoint-every", o->checkpoint_every, "Orders between checkpoints (of the machine's order count)", 1,
            ~std::uint64_t{0} >> 1);
  run->add_option("--resume", o->resume, "Continue from a checkpoint: the limits are the whole run's, counted from its start");
  run->add_option("--read-around", o->read_around, "Williams-tube read-around: off, count, warn, stop, inject (default: off, or as saved)");
  run->add_option("--fault-rate", o->fault_rate, "With --read-around inject: random bit errors per memory access");
  add_count(run, "--seed", o->seed, "Seed of the injected faults", 0, ~std::uint64_t{0});
  run->add_flag("--stop-on-overflow", o->stop_on_overflow, "Stop when an order's result leaves the word");
  run->add_flag("-q,--quiet", o->quiet, "Do not write the printer's output to standard output");
  run->footer("The printer's output goes to standard output (or --printer-out FILE) exactly as printed; the run's report "
              "(why it stopped, the machine time by order class and section) to standard error.\n"
              "Example: maniac run neighbour.img --tape problem1.tape --printer-out problem1.out");
  run->add_option("--per-pass", o->per_pass,
                  "Table machine time and orders between passes through this label or location (e.g. --per-pass cycle_end)");
  run->callback([o] {
    const int code = run_command(*o);
    if (code != 0) exit_with(code);
  });
}

}  // namespace maniac
