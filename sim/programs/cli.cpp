// `maniac tape`, `maniac compare`: the historical programs run on the machine.
#include <fmt/format.h>

#include <fstream>
#include <memory>

#include "emulator/atomic_file.hpp"
#include "emulator/cli.hpp"
#include "emulator/input_error.hpp"
#include "emulator/orders.hpp"
#include "emulator/profile.hpp"
#include "sim/fixed40.hpp"
#include "sim/programs/jacobian_program.hpp"
#include "sim/programs/neighbour_program.hpp"
#include "sim/programs/trace.hpp"
#include "sim/scene.hpp"

namespace maniac {

namespace {

using namespace maniac::sim;

double minutes(Nanoseconds t) { return static_cast<double>(t) / 60e9; }

void print_breakdown(const std::string& title, const Breakdown& b, const std::vector<SectionTime>& sections, int cycles) {
  const double per = cycles > 0 ? 1.0 / cycles : 1.0;
  fmt::print("{}\n", title);
  fmt::print("  {:<14} {:>12} {:>14} {:>7}\n", "order class", "s/cycle", "orders/cycle", "share");
  const double total = static_cast<double>(b.total());
  for (int c = 0; c < kTimeClassCount; ++c) {
    if (b.class_orders[c] == 0) continue;
    fmt::print("  {:<14} {:>12.3f} {:>14.0f} {:>6.1f}%\n", time_class_name(static_cast<TimeClass>(c)),
               static_cast<double>(b.class_time[c]) * per / 1e9, static_cast<double>(b.class_orders[c]) * per,
               100.0 * static_cast<double>(b.class_time[c]) / total);
  }
  fmt::print("  {:<14} {:>12.3f} {:>14.0f} {:>6.1f}%\n", "fetch", static_cast<double>(b.fetch_time) * per / 1e9,
             static_cast<double>(b.fetches) * per, 100.0 * static_cast<double>(b.fetch_time) / total);
  fmt::print("  {:<14} {:>12} {:>14} {:>7}\n", "section", "s/cycle", "orders/cycle", "share");
  for (const SectionTime& s : sections) {
    if (s.orders == 0) continue;
    fmt::print("  {:<14} {:>12.3f} {:>14.0f} {:>6.1f}%\n", s.name, static_cast<double>(s.time) * per / 1e9,
               static_cast<double>(s.orders) * per, 100.0 * static_cast<double>(s.time) / total);
  }
  fmt::print("  {:<14} {:>12.3f} s = {:.2f} min a cycle\n", "total", total * per / 1e9, total * per / 60e9);
}

}  // namespace

void register_program_commands(CLI::App& app) {
  // ---- maniac tape ----
  {
    struct Options {
      std::string scene, out;
      int cycles = -1, dump_every = 0;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("tape", "Write the data tape of a scene's historical program (maniac-tape 1)");
    cmd->add_option("--scene", o->scene, "Scene file, or the name of one in sim/scenes")->required();
    cmd->add_option("-o,--output", o->out, "Tape file (default: standard output)");
    cmd->add_option("--cycles", o->cycles, "Cycles the tape asks for (default: the scene's)")->check(CLI::Range(0, 1000000));
    cmd->add_option("--dump-every", o->dump_every, "Print the positions every K cycles as well as at the end")->check(CLI::Range(0, 1000000));
    cmd->callback([o] {
      try {
        Scene scene = load_scene(resolve_scene_path(o->scene));
        std::string text;
        if (scene.method == Method::Jacobian) {
          if (o->cycles >= 0) scene.cycles = o->cycles;
          text = format_tape(jacobian_tape(scene));
        } else {
          text = format_tape(neighbour_tape(scene, o->cycles, o->dump_every));
        }
        if (o->out.empty()) {
          fmt::print("{}", text);
        } else {
          write_file_atomically(o->out, text);  // a runtime_error, reported below
        }
      } catch (const CLI::Error&) {
        throw;  // exit_with's own
      } catch (const std::runtime_error& e) {  // InputError included: located messages
        fmt::print(stderr, "{}\n", e.what());
        exit_with(2);
      }
    });
  }
  // ---- maniac compare ----
  {
    struct Options {
      std::string scene, profile = "all", write_trace, check_trace, trace_profile = "maniac";
      int cycles = -1;
      bool quiet = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "Run a scene's historical program on the emulator beside the 40-bit model and the double reference");
    cmd->add_option("--scene", o->scene, "Scene file, or the name of one in sim/scenes")->required();
    cmd->add_option("--profile", o->profile, "Machine profile, or all (default)");
    cmd->add_option("--cycles", o->cycles, "Cycles (default: the scene's)")->check(CLI::Range(0, 1000000));
    cmd->add_option("--write-trace", o->write_trace, "Write the golden trace of the run (the first profile's) to FILE");
    cmd->add_option("--check-trace", o->check_trace, "Compare the run (the first profile's) with a golden trace; exit 1 if it differs");
    cmd->add_flag("-q,--quiet", o->quiet, "Only the summaries, not every cycle");
    cmd->callback([o] {
      try {
        const Scene scene = load_scene(resolve_scene_path(o->scene));
        const bool jacobian = scene.method == Method::Jacobian;
        std::vector<std::string> profiles;
        if (o->profile == "all") {
          profiles = {"maniac", "ias"};
        } else {
          profiles = {o->profile};
        }
        int status = 0;
        bool first = true;
        for (const std::string& name : profiles) {
          // Both programs fill the shared record; the time table is of the
          // cycles alone (neighbour: the mean of cycles 1-N; Jacobian: cycle 1).
          NeighbourExtras ex;
          ProgramComparison pc;
          std::string title;
          if (jacobian) {
            JacobianRunResult jr = run_jacobian(scene, name, o->cycles < 0 ? scene.cycles : o->cycles);
            pc = jr.comparison;
            ex.cycles_breakdown = jr.cycle_breakdown;
            ex.cycles_sections = jr.cycle_sections;
            ex.cycles_run = 1;
            ex.load_time = jr.setup_time;
            if (!jr.model_stop.empty()) fmt::print("# the model stopped at cycle {}: {}\n", jr.model_stop_cycle, jr.model_stop);
            if (jr.stop.reason != StopReason::Halt) ex.stopped = fmt::format("the machine stopped: {}", stop_name(jr.stop.reason));
            title = "# machine time of cycle 1";
          } else {
            pc = compare_neighbour(scene, name, o->cycles, &ex);
          }
          if (title.empty()) title = fmt::format("# machine time per cycle, the mean of cycles 1-{}", ex.cycles_run);
          fmt::print("# {} program, scene {}, profile {}: {} words of Williams memory, {} drum words\n", pc.program, pc.scene, pc.profile,
                     pc.williams_words, pc.drum_words);
          if (!ex.profile_note.empty()) fmt::print("# {}\n", ex.profile_note);
          if (!o->quiet) {
            fmt::print("{:>5} {:>6} {:>14} {:>14} {:>14} {:>14} {:>11} {:>10} {:>10}\n", "cycle", "differ", "E1 machine", "E1 double",
                       "E2 machine", "E2 double", "max|dpos|", "time (s)", "orders");
            for (const CycleComparison& c : pc.cycles)
              fmt::print("{:>5} {:>6} {:>14.8g} {:>14.8g} {:>14.8g} {:>14.8g} {:>11.3g} {:>10.3f} {:>10}\n", c.cycle, c.differing_words,
                         c.e1_emulated, c.e1_double, c.e2_emulated, c.e2_double, c.max_position_gap,
                         static_cast<double>(c.machine_time) / 1e9, c.orders);
          }
          std::size_t differing = 0;
          double gap = 0, de1 = 0, de2 = 0;
          for (const CycleComparison& c : pc.cycles) {
            differing += c.differing_words;
            gap = std::max(gap, c.max_position_gap);
            de1 = std::max(de1, std::fabs(c.e1_emulated - c.e1_double));
            de2 = std::max(de2, std::fabs(c.e2_emulated - c.e2_double));
          }
          for (const std::string& d : ex.differing) fmt::print("# differs: {}\n", d);
          fmt::print("# {} cycles compared, {} state words differ in all (must be 0); against double: max |dE1| {:.3g}, max |dE2| {:.3g}, "
                     "max position gap {:.3g} spacings\n",
                     pc.cycles.size(), differing, de1, de2, gap);
          fmt::print("# read-around failures: {}\n", pc.read_around_failures);
          if (!jacobian && ex.cycles_run > 0) {
            const auto per = [&](std::uint64_t v) { return static_cast<double>(v) / ex.cycles_run; };
            Nanoseconds search = 0, force = 0;
            std::uint64_t search_orders = 0, force_orders = 0;
            for (const SectionTime& s : ex.cycles_sections) {
              if (s.name == "search") search = s.time, search_orders = s.orders;
              if (s.name == "forces") force = s.time, force_orders = s.orders;
            }
            fmt::print("# per cycle: {:.0f} candidates looked at, {:.0f} given tie keys, {:.0f} entry moves; {:.0f} forces, "
                       "{:.2f} Newton steps a force\n",
                       per(ex.candidates), per(ex.tie_keys), per(ex.moves), per(ex.forces),
                       static_cast<double>(ex.newton_steps) / static_cast<double>(std::max<std::uint64_t>(ex.forces, 1)));
            fmt::print("# search: {:.1f} orders, {:.2f} ms a candidate (all of the search section); forces: {:.1f} orders, {:.2f} ms a force\n",
                       static_cast<double>(search_orders) / static_cast<double>(std::max<std::uint64_t>(ex.candidates, 1)),
                       static_cast<double>(search) / 1e6 / static_cast<double>(std::max<std::uint64_t>(ex.candidates, 1)),
                       static_cast<double>(force_orders) / static_cast<double>(std::max<std::uint64_t>(ex.forces, 1)),
                       static_cast<double>(force) / 1e6 / static_cast<double>(std::max<std::uint64_t>(ex.forces, 1)));
          }
          fmt::print("# set-up (tape, first forces) to the end of cycle 0: {:.1f} s of machine time\n", static_cast<double>(ex.load_time) / 1e9);
          print_breakdown(title + " (LA-1557 reports 3 minutes a cycle for the neighbour method, 2 for the Jacobian method)",
                          ex.cycles_breakdown, ex.cycles_sections, ex.cycles_run);
          if (ex.cycles_run > 0)
            fmt::print("# {} {}: {:.2f} min a cycle, against the reported {:.0f} min ({:.0f}%)\n", pc.program, pc.profile,
                       minutes(ex.cycles_breakdown.total()) / ex.cycles_run, pc.reported_minutes_per_cycle,
                       100.0 * minutes(ex.cycles_breakdown.total()) / ex.cycles_run / pc.reported_minutes_per_cycle);
          if (!ex.stopped.empty()) {
            fmt::print("# stopped: {}\n", ex.stopped);
            status = 3;
          }
          if (differing != 0) status = 1;
          if (first && !o->write_trace.empty()) write_trace_file(o->write_trace, make_trace(pc));
          if (first && !o->check_trace.empty()) {
            const std::string diff = compare_traces(read_trace_file(o->check_trace), make_trace(pc));
            if (!diff.empty()) {
              fmt::print("# the run does not match {}: {}\n", o->check_trace, diff);
              status = 1;
            } else {
              fmt::print("# the run matches {}\n", o->check_trace);
            }
          }
          first = false;
        }
        if (status != 0) exit_with(status);
      } catch (const CLI::Error&) {
        throw;  // exit_with's own
      } catch (const std::runtime_error& e) {  // InputError included: located messages
        fmt::print(stderr, "{}\n", e.what());
        exit_with(2);
      }
    });
  }
}

}  // namespace maniac
