#include "sim/report/necessary.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "emulator/run_report.hpp"
#include "sim/programs/program.hpp"

namespace maniac::report {

namespace {

// Every program's drum fits this (the neighbour program's candidate lists need
// some 5,400 words); a drum's size changes no order's time (program_profile).
constexpr std::size_t kDrumWords = 16384;

}  // namespace

std::vector<NecessaryPart> necessary_work(const ReportOptions& o, const ReportResult& job) {
  using namespace maniac::sim;
  std::vector<NecessaryPart> out;
  const std::string profile = profile_list(o.profile).front();
  for (const HistoricalProgram* program : historical_programs())
    for (const std::string& name : program->info().scenes) {
      const Scene scene = load_scene(resolve_scene_path(name));
      const AssembledProgram image = assemble_program(program->info().source);
      Machine m(program_profile(profile, kDrumWords, nullptr));
      m.load(image.image);
      m.tape = program->tape(scene, o.cycles, 0);
      const double t0 = thread_cpu_seconds();
      const Stop stop = m.run({});
      const double t1 = thread_cpu_seconds();
      if (stop.reason != StopReason::Halt)
        throw std::runtime_error(fmt::format("{} on {} did not halt in the fast loop: {}", program->info().name, name, describe_stop(m, stop)));
      out.push_back({fmt::format("{}: {}, the emulator's fast loop ({} orders)", program->info().name, name, m.orders), t1 - t0});
      program->run_models(scene, o.cycles, true);
      out.push_back({fmt::format("{}: {}, the 40-bit model and the double reference", program->info().name, name), thread_cpu_seconds() - t1});
    }
  double readings = 0, drawing = 0;
  for (const JobTime& t : job.work) {
    if (t.what.rfind("robustness reading", 0) == 0) readings += t.cpu;
    if (t.what.rfind("the pictures", 0) == 0) drawing += t.cpu;
  }
  out.push_back({"the robustness study's readings (as the job ran them)", readings});
  out.push_back({"the pictures (as the job drew them)", drawing});
  return out;
}

}  // namespace maniac::report
