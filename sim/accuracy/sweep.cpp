#include "sim/accuracy/sweep.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace maniac::accuracy {

const std::vector<Family>& families() {
  static const std::vector<Family> f = {
      {"double", "rule"},
      {"native 40-bit model", "rule"},
      {"emulated 40-bit program", "rule"},
      {"Euclidean ranking (own reference)", "rule"},
      {"exact k nearest", "selection"},
      {"50 candidates, never re-chosen", "selection"},
      {"50 candidates, every 10 cycles", "selection"},
      {"50 candidates, every 2 cycles", "selection"},
      {"50 candidates, on displacement 0.5", "selection"},
      {"modern mode, N study", "n"},
  };
  return f;
}

namespace {

struct Builder {
  std::string dir, ref_dir;
  std::vector<std::vector<std::string>> jobs;

  void add(const std::string& family, const std::string& label, std::vector<std::string> extra) {
    std::string file;
    for (char c : label) file += (std::isalnum(static_cast<unsigned char>(c)) ? c : '-');
    file = fmt::format("{:03d}-{}.jsonl", jobs.size() + 1, file);
    std::vector<std::string> job = {"maniac", "bench", "accuracy", "run", "--scene", "problem1", "--family", family, "--label", label};
    job.insert(job.end(), extra.begin(), extra.end());
    job.insert(job.end(), {"--ref-dir", ref_dir, "--out", (std::filesystem::path(dir) / "results" / file).string()});
    jobs.push_back(std::move(job));
  }
};

std::string dt_set(int over) { return fmt::format("time.dt={:.17g}", 1.0 / over); }
std::string dt_label(int over) { return fmt::format("dt=1/{}", over); }

// Problem 1 scaled s times: the same shapes in a vessel s times larger (lattice
// spacing 1), run s times as long with the same dt: the same flow with s^2
// times the points (sim/scenes/modern.toml is s = 64).
std::vector<std::string> scaled(int s) {
  std::vector<std::string> o;
  auto set = [&](const std::string& k, double v) {
    o.push_back("--set");
    o.push_back(fmt::format("{}={:.17g}", k, v));
  };
  set("vessel.left", -8.0 * s);
  set("vessel.right", 8.0 * s);
  set("vessel.bottom", -17.5 * s);
  set("vessel.top", 14.5 * s);
  set("gas.surface", -0.5 * s);
  set("gas.top", 14.5 * s);
  set("gas.prominence_base", 7.0 * s);
  set("gas.prominence_height", 5.0 * s);
  o.insert(o.end(), {"--set", "gas.points=0", "--set", "run.precision=\"modern\"", "--set", "run.threads=1", "--set",
                     "diagnostics.record=[]", "--time-scale", std::to_string(s), "--reference", "none", "--no-positions"});
  return o;
}

}  // namespace

std::vector<std::vector<std::string>> sweep_jobs(Sweep sweep, const std::string& dir, const std::string& ref_dir) {
  Builder b{dir, ref_dir, {}};
  const bool full = sweep == Sweep::Full;
  const std::vector<int> dts = full ? std::vector<int>{8, 16, 32, 64, 128, 256} : std::vector<int>{16, 32, 64};
  for (int d : dts) b.add("double", "double " + dt_label(d), {"--set", dt_set(d)});
  for (int d : full ? std::vector<int>{16, 32, 64} : std::vector<int>{16})
    b.add("native 40-bit model", "native 40-bit " + dt_label(d), {"--set", dt_set(d), "--set", "run.precision=\"fixed40\""});
  if (full) b.add("emulated 40-bit program", "emulated 40-bit dt=1/16", {"--set", dt_set(16), "--engine", "emulated"});
  for (int d : full ? std::vector<int>{16, 32, 64} : std::vector<int>{})
    b.add("Euclidean ranking (own reference)", "Euclidean " + dt_label(d), {"--set", dt_set(d), "--set", "neighbours.metric=\"euclidean\""});
  const std::vector<int> sel = full ? std::vector<int>{16, 32, 64} : std::vector<int>{16};
  for (int d : sel)
    b.add("exact k nearest", "exact k nearest " + dt_label(d), {"--set", dt_set(d), "--set", "run.precision=\"modern\"", "--set", "run.threads=1", "--set", "diagnostics.record=[\"energy\"]"});
  for (int d : sel) b.add("50 candidates, never re-chosen", "50 candidates never " + dt_label(d), {"--set", dt_set(d), "--reference", "exact"});
  if (full) {
    for (int d : sel) {
      b.add("50 candidates, every 10 cycles", "every 10 " + dt_label(d),
            {"--set", dt_set(d), "--set", "neighbours.refresh=\"every\"", "--set", "neighbours.refresh_every=10", "--reference", "exact"});
      b.add("50 candidates, every 2 cycles", "every 2 " + dt_label(d),
            {"--set", dt_set(d), "--set", "neighbours.refresh=\"every\"", "--set", "neighbours.refresh_every=2", "--reference", "exact"});
      b.add("50 candidates, on displacement 0.5", "moved 0.5 " + dt_label(d),
            {"--set", dt_set(d), "--set", "neighbours.refresh=\"moved\"", "--reference", "exact"});
    }
  }
  for (int s : full ? std::vector<int>{1, 2, 4, 8, 16, 20} : std::vector<int>{1, 2})
    b.add("modern mode, N study", fmt::format("N scale {}", s), scaled(s));
  return b.jobs;
}

}  // namespace maniac::accuracy
