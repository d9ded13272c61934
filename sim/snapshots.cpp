#include "sim/snapshots.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

namespace maniac::sim {

namespace {

// Shortest text that reads back as the same double.
std::string exact(double v) { return fmt::format("{}", v); }

}  // namespace

double snapshot_time_step(const Scene& scene) { return scene.method == Method::Metropolis ? 1.0 : scene.dt; }

SnapshotSeries::SnapshotSeries(Outputs& outputs, const std::string& dir, int every, const std::string& name, double time_step, int first,
                               int last)
    : outputs_(outputs), dir_(dir), name_(name), every_(every), time_step_(time_step) {
  if (every_ <= 0) return;
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(dir_, ec)) {
    make_output_folder(dir_);  // in an existing folder, as every command's output folder
  } else if (!fs::is_directory(dir_, ec)) {
    throw std::runtime_error("cannot write " + dir_ + ": it is a file (expected a folder for the snapshots)");
  }
  const auto path = [&](const std::string& file) { return (fs::path(dir_) / file).string(); };
  for (int c = first; c <= last; ++c)
    if (wants(c) || c == last) outputs_.check(path(vtp_name(c)));
  outputs_.check(path(name_ + ".pvd"));
  csv_ = &outputs_.stream(path(name_ + ".csv"));
  csv_->write("cycle,time,point,x,y,vx,vy\n");
}

std::string SnapshotSeries::vtp_name(int cycle) const { return fmt::format("{}_{:06}.vtp", name_, cycle); }

void SnapshotSeries::see(int cycle, const State& s) {
  if (every_ <= 0) return;
  if (wants(cycle)) {
    keep(cycle, s);
    last_cycle_ = -1;
  } else {
    last_cycle_ = cycle;
    last_ = s;
  }
}

void SnapshotSeries::keep(int cycle, const State& s) {
  if (!cycles_.empty() && cycles_.back() == cycle) return;
  cycles_.push_back(cycle);
  const std::string time = exact(cycle * time_step_);
  std::string rows;
  for (std::size_t i = 0; i < s.size(); ++i)
    rows += fmt::format("{},{},{},{},{},{},{}\n", cycle, time, i, exact(s.x[i]), exact(s.y[i]), exact(s.vx[i]), exact(s.vy[i]));
  csv_->write(rows);
  vtps_.push_back(format_vtp(s));
}

void SnapshotSeries::finish() {
  if (every_ <= 0) return;
  if (last_cycle_ >= 0) keep(last_cycle_, last_);
  last_cycle_ = -1;
  last_ = State{};
  std::vector<std::pair<double, std::string>> files;
  for (std::size_t k = 0; k < cycles_.size(); ++k) {
    files.emplace_back(cycles_[k] * time_step_, vtp_name(cycles_[k]));
    outputs_.put((std::filesystem::path(dir_) / vtp_name(cycles_[k])).string(), std::move(vtps_[k]));
  }
  vtps_.clear();
  outputs_.put((std::filesystem::path(dir_) / (name_ + ".pvd")).string(), format_pvd(files));
}

std::string format_vtp(const State& s) {
  const std::size_t n = s.size();
  std::string out = fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <PolyData>\n"
      "    <Piece NumberOfPoints=\"{0}\" NumberOfVerts=\"{0}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      "      <PointData Vectors=\"velocity\" Scalars=\"point\">\n"
      "        <DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n",
      n);
  for (std::size_t i = 0; i < n; ++i) out += fmt::format("{} {} 0\n", exact(s.vx[i]), exact(s.vy[i]));
  out += "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"point\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out += fmt::format("{}\n", i);
  out += "        </DataArray>\n      </PointData>\n      <Points>\n"
         "        <DataArray type=\"Float64\" Name=\"position\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out += fmt::format("{} {} 0\n", exact(s.x[i]), exact(s.y[i]));
  out += "        </DataArray>\n      </Points>\n      <Verts>\n"
         "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out += fmt::format("{}\n", i);
  out += "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out += fmt::format("{}\n", i + 1);
  out += "        </DataArray>\n      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out;
}

std::string format_pvd(const std::vector<std::pair<double, std::string>>& files) {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& [time, file] : files)
    out += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", exact(time), file);
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

}  // namespace maniac::sim
