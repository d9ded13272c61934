#include "sim/accuracy/reference.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "emulator/files/atomic_file.hpp"

namespace maniac::accuracy {

namespace {

// Cache files are raw doubles of this machine (they never leave it): a
// header, then per trajectory its samples.
constexpr double kMagic = 19531557.0;

void put(std::string& out, double v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }

void put(std::string& out, const Trajectory& t) {
  put(out, static_cast<double>(t.samples.size()));
  put(out, t.points);
  put(out, t.steps);
  put(out, t.cpu_seconds);
  for (const Sample& s : t.samples) {
    for (double v : {static_cast<double>(s.base_cycle), s.time, s.f.e1, s.f.e2, s.f.ratio, s.f.cx, s.f.cy, s.f.sxx, s.f.syy,
                     s.f.front, s.f.energy, static_cast<double>(s.x.size())})
      put(out, v);
    for (double v : s.x) put(out, v);
    for (double v : s.y) put(out, v);
  }
}

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  double next() {
    if (at_ + sizeof(double) > bytes_.size()) throw std::runtime_error("truncated");
    double v;
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::size_t count() {
    const double v = next();
    if (!(v >= 0 && v < 1e9)) throw std::runtime_error("bad count");
    return static_cast<std::size_t>(v);
  }
  Trajectory trajectory() {
    Trajectory t;
    const std::size_t n = count();
    t.points = static_cast<int>(next());
    t.steps = static_cast<int>(next());
    t.cpu_seconds = next();
    for (std::size_t i = 0; i < n; ++i) {
      Sample s;
      s.base_cycle = static_cast<int>(next());
      s.time = next();
      for (double* v : {&s.f.e1, &s.f.e2, &s.f.ratio, &s.f.cx, &s.f.cy, &s.f.sxx, &s.f.syy, &s.f.front, &s.f.energy}) *v = next();
      const std::size_t m = count();
      s.x.resize(m);
      s.y.resize(m);
      for (auto& v : s.x) v = next();
      for (auto& v : s.y) v = next();
      t.samples.push_back(std::move(s));
    }
    return t;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  const std::string& bytes_;
  std::size_t at_ = 0;
};

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

Reference reference_for(const sim::Scene& scene_in, const Grid& grid, const std::string& key, const std::string& cache_dir) {
  const std::string id = fmt::format("{}|dt={:.17g}|cycles={}|scale={}|pos={}", key, grid.base_dt, grid.base_cycles, grid.time_scale,
                                     grid.positions);
  Reference ref;
  ref.file = (std::filesystem::path(cache_dir) / fmt::format("ref-{:016x}.bin", fnv1a(id))).string();
  if (std::filesystem::exists(ref.file)) {
    try {
      const std::string bytes = read_file(ref.file);
      Reader in(bytes);
      if (in.next() == kMagic) {
        ref.coarse = in.trajectory();
        ref.fine = in.trajectory();
        ref.finer = in.trajectory();
        if (in.done()) return ref;
      }
    } catch (const std::exception&) {
      // An unreadable cache entry is computed again and replaced.
    }
  }
  sim::Scene scene = scene_in;
  if (scene.precision == sim::Precision::Fixed40) scene.precision = sim::Precision::Double;
  scene.threads = 1;
  Trajectory* runs[] = {&ref.coarse, &ref.fine, &ref.finer};
  const int divisions[] = {32, 64, 128};
  for (int i = 0; i < 3; ++i) {
    scene.dt = grid.base_dt / divisions[i];
    *runs[i] = run_trajectory(scene, Engine::Native, grid);
    if (!runs[i]->stopped.empty())
      throw std::runtime_error(fmt::format("the reference at dt/{} stopped: {}", divisions[i], runs[i]->stopped));
  }
  std::string bytes;
  put(bytes, kMagic);
  for (auto* t : runs) put(bytes, *t);
  std::filesystem::create_directories(cache_dir);
  write_file_atomically(ref.file, bytes);
  return ref;
}

std::map<std::string, Richardson> richardson(const Reference& ref, const std::vector<int>& at) {
  const auto d1 = errors_against(ref.coarse, ref.fine, at);
  const auto d2 = errors_against(ref.fine, ref.finer, at);
  std::map<std::string, Richardson> out;
  for (const auto& [name, v1] : d1) {
    if (name == "divergence") continue;
    const auto it = d2.find(name);
    if (it == d2.end()) continue;
    Richardson r{v1, it->second, std::log2(v1 / it->second)};
    out[name] = r;
  }
  return out;
}

}  // namespace maniac::accuracy
