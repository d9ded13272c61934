#include "sim/checkpoint.hpp"

#include <fmt/format.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/input_limits.hpp"
#include "emulator/files/input_error.hpp"
#include "emulator/files/sealed_file.hpp"
#include "emulator/word.hpp"
#include "sim/geometry.hpp"

namespace maniac::sim {

namespace {

constexpr std::string_view kHeader = "maniac-native 1";
constexpr int kPerLine = 8;

// The records' columns, each saved as one list over the records.
template <typename T>
struct RecordColumn {
  const char* name;
  T Record::*member;
};
constexpr RecordColumn<double> kRecordDoubles[] = {
    {"time", &Record::time},
    {"e1", &Record::e1},
    {"e2", &Record::e2},
    {"energy", &Record::energy},
    {"momentum-x", &Record::momentum_x},
    {"momentum-y", &Record::momentum_y},
    {"e1-bulk", &Record::e1_bulk},
    {"e2-bulk", &Record::e2_bulk},
    {"momentum-error-x", &Record::momentum_error_x},
    {"momentum-error-y", &Record::momentum_error_y},
    {"centre-x", &Record::centre_x},
    {"centre-y", &Record::centre_y},
    {"min-distance", &Record::min_distance},
    {"min-jacobian", &Record::min_jacobian},
    {"mesh-kept-mean", &Record::mesh_kept_mean},
    {"mesh-kept-boundary", &Record::mesh_kept_boundary},
    {"mesh-kept-interior", &Record::mesh_kept_interior},
};
constexpr RecordColumn<int> kRecordInts[] = {
    {"cycle", &Record::cycle},
    {"neighbour-changes", &Record::neighbour_changes},
    {"neighbours-replaced", &Record::neighbours_replaced},
    {"candidate-misses", &Record::candidate_misses},
    {"wall-contacts", &Record::wall_contacts},
    {"bounces", &Record::bounces},
    {"min-jacobian-cell", &Record::min_jacobian_cell},
};

// Both directions of the records through one list of fields.
void record_fields(StateFields& f, std::vector<Record>& records) {
  for (const auto& c : kRecordDoubles) {
    std::vector<double> v;
    for (const Record& r : records) v.push_back(r.*c.member);
    f.field(fmt::format("record.{}", c.name).c_str(), v);
    for (std::size_t i = 0; i < records.size(); ++i) records[i].*c.member = v[i];
  }
  for (const auto& c : kRecordInts) {
    std::vector<std::int32_t> v;
    for (const Record& r : records) v.push_back(r.*c.member);
    f.field(fmt::format("record.{}", c.name).c_str(), v);
    for (std::size_t i = 0; i < records.size(); ++i) records[i].*c.member = v[i];
  }
}

class Writer final : public StateFields {
 public:
  std::string out;
  void field(const char* name, std::vector<double>& v) override {
    list(name, 'd', v, [](double x) { return fmt::format("{:016x}", std::bit_cast<std::uint64_t>(x)); });
  }
  void field(const char* name, std::vector<std::int32_t>& v) override {
    list(name, 'i', v, [](std::int32_t x) { return fmt::format("{}", x); });
  }
  void field(const char* name, std::vector<std::int64_t>& v) override {
    list(name, 'w', v, [](std::int64_t x) { return fmt::format("{}", x); });
  }

 private:
  template <typename T, typename F>
  void list(const char* name, char kind, const std::vector<T>& v, F text) {
    out += fmt::format("field {} {} {}\n", name, kind, v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      out += text(v[i]);
      out += (i + 1) % kPerLine == 0 || i + 1 == v.size() ? '\n' : ' ';
    }
  }
};

struct SavedField {
  char kind;
  int line;
  std::vector<std::string_view> values;
  std::vector<std::pair<int, int>> at;  // each value's line and column
  bool used = false;
};

// What a run's values may be. A hand-edited file sealed again reads whole and
// may still hold what no run reaches (a nan position, a negative cycle, a
// neighbour that is no site): that is refused here, before any of it is used.
// The records are not checked: a record's diagnostics may be nan by design.
struct Ranges {
  int cycles = 0;  // the run's cycles: its cycle is at most this
  int sites = 0;   // the sites a neighbour list can name (points times images)

  // Empty if the value fits, else what was expected.
  std::string refuse(std::string_view, double x) const { return std::isfinite(x) ? "" : "a finite number"; }
  std::string refuse(std::string_view, std::int64_t w) const {
    return fits(w) ? "" : fmt::format("a 40-bit word, {} to {}", kWordMin, kWordMax);
  }
  std::string refuse(std::string_view name, std::int32_t n) const {
    if (name == "cycle") return n >= 0 && n <= cycles ? "" : fmt::format("a cycle from 0 to {} (the run's cycles)", cycles);
    if (name == "candidates" || name == "chosen" || name == "first-chosen")
      return n >= 0 && n < sites ? "" : fmt::format("a site from 0 to {} (the points and their images)", sites - 1);
    if (name == "bounces" || name == "refreshes") return n >= 0 ? "" : "a count, at least 0";
    if (name == "tangled-cycle" || name == "tangled-cell") return n >= -1 ? "" : "-1 (the mesh holds) or at least 0";
    return "";
  }
};

// Reads the fields back, each into a list of the size the fresh run (or the
// records line) gives; a field that is missing, of the
// wrong kind or size, or left over is an error.
class Reader final : public StateFields {
 public:
  Reader(std::string file, std::map<std::string, SavedField, std::less<>>& saved, const Ranges* ranges = nullptr)
      : file_(std::move(file)), saved_(saved), ranges_(ranges) {}
  void field(const char* name, std::vector<double>& v) override {
    read(name, 'd', v, [](std::string_view t, double& x) {
      std::uint64_t bits = 0;
      if (t.size() != 16 || std::from_chars(t.data(), t.data() + t.size(), bits, 16).ptr != t.data() + t.size()) return false;
      x = std::bit_cast<double>(bits);
      return true;
    });
  }
  void field(const char* name, std::vector<std::int32_t>& v) override { read(name, 'i', v, decimal<std::int32_t>); }
  void field(const char* name, std::vector<std::int64_t>& v) override { read(name, 'w', v, decimal<std::int64_t>); }
  void check_all_used() const {
    for (const auto& [name, f] : saved_)
      if (!f.used) throw InputError({file_, f.line, 1}, fmt::format("field \"{}\" does not belong to this run", name),
                                    "only the fields of the scene's method and precision");
  }
  int cycle() const { return cycle_; }  // the run's cycle, as read

 private:
  template <typename T>
  static bool decimal(std::string_view t, T& x) {
    return !t.empty() && std::from_chars(t.data(), t.data() + t.size(), x).ptr == t.data() + t.size();
  }
  template <typename T, typename F>
  void read(const char* name, char kind, std::vector<T>& v, F parse) {
    const auto it = saved_.find(std::string_view(name));
    if (it == saved_.end()) throw InputError({file_, 0, 0}, fmt::format("no field \"{}\"", name), "every field of the scene's run");
    SavedField& f = it->second;
    f.used = true;
    if (f.kind != kind) throw InputError({file_, f.line, 1}, fmt::format("field \"{}\" is of kind {}", name, f.kind), fmt::format("kind {}", kind));
    if (f.values.size() != v.size())
      throw InputError({file_, f.line, 1}, fmt::format("field \"{}\" has {} values", name, f.values.size()),
                       fmt::format("{}, as the scene gives", v.size()));
    v.resize(f.values.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Location where{file_, f.at[i].first, f.at[i].second};
      if (!parse(f.values[i], v[i]))
        throw InputError(where, fmt::format("value \"{}\" of field \"{}\"", f.values[i], name),
                         kind == 'd' ? "16 hexadecimal digits (the bits of a double)" : "a decimal integer");
      if (const std::string expected = ranges_ ? ranges_->refuse(name, v[i]) : ""; !expected.empty())
        throw InputError(where, fmt::format("value \"{}\" of field \"{}\" is {}", f.values[i], name, v[i]), expected);
    }
    if constexpr (std::is_same_v<T, std::int32_t>)
      if (std::string_view(name) == "cycle" && v.size() == 1) cycle_ = v[0];
  }
  std::string file_;
  std::map<std::string, SavedField, std::less<>>& saved_;
  const Ranges* ranges_;
  int cycle_ = -1;
};

// The file's lines, numbered, for a located reading.
class Lines {
 public:
  Lines(const std::string& file, std::string_view text) : file_(file), rest_(text) {}
  bool done() const { return rest_.empty(); }
  int number() const { return number_; }
  std::string_view next(const char* expected) {
    if (rest_.empty()) throw InputError({file_, number_, 0}, "the file ends early", expected);
    const std::size_t nl = rest_.find('\n');
    const std::string_view line = rest_.substr(0, nl);
    rest_ = nl == std::string_view::npos ? std::string_view{} : rest_.substr(nl + 1);
    ++number_;
    return line;
  }
  // "KEY VALUE" with the expected key; returns the value.
  std::string_view keyed(std::string_view key, const char* expected) {
    const std::string_view line = next(expected);
    if (line.substr(0, key.size() + 1) != fmt::format("{} ", key))
      throw InputError({file_, number_, 1}, fmt::format("line is \"{}\"", line.substr(0, 60)), expected);
    return line.substr(key.size() + 1);
  }
  int number_field(std::string_view key, const char* expected, int min, int max = std::numeric_limits<int>::max()) {
    const std::string_view v = keyed(key, expected);
    int n = 0;
    if (std::from_chars(v.data(), v.data() + v.size(), n).ptr != v.data() + v.size() || n < min || n > max)
      throw InputError({file_, number_, static_cast<int>(key.size()) + 2}, fmt::format("bad {} \"{}\"", key, v),
                       max == std::numeric_limits<int>::max() ? fmt::format("a whole number, at least {}", min)
                                                              : fmt::format("a whole number from {} to {}", min, max));
    return n;
  }

 private:
  const std::string& file_;
  std::string_view rest_;
  int number_ = 0;
};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  for (std::size_t i = 0; i < line.size();) {
    const std::size_t sp = line.find(' ', i);
    const std::size_t end = sp == std::string_view::npos ? line.size() : sp;
    if (end > i) out.push_back(line.substr(i, end - i));
    i = end + 1;
  }
  return out;
}

}  // namespace

void apply_overrides(Scene& scene, const std::string& precision, int threads) {
  if (!precision.empty()) {
    if (precision == "double") scene.precision = Precision::Double;
    else if (precision == "fixed40") scene.precision = Precision::Fixed40;
    else scene.precision = Precision::Modern;
    check_precision(scene, {scene.file, 0, 0});  // the same checks as a scene's own [run] precision
  }
  if (threads > 0) scene.threads = threads;
}

NativeRun start_native_run(const std::string& scene_file, std::string scene_text, const std::string& precision, int threads,
                           int cycles) {
  NativeRun run;
  run.scene = parse_scene(scene_text, scene_file);
  run.scene_text = std::move(scene_text);
  apply_overrides(run.scene, precision, threads);
  run.precision = precision;
  run.threads = threads;
  run.cycles = cycles < 0 ? run.scene.cycles : cycles;
  run.simulation = make_simulation(run.scene);
  run.summary.records.push_back(run.simulation->record());
  return run;
}

std::string format_checkpoint(const NativeRun& run) {
  std::string out = fmt::format("{}\nscene-file {}\nprecision {}\nthreads {}\ncycles {}\n", kHeader, run.scene.file,
                                run.precision.empty() ? "-" : run.precision, run.threads, run.cycles);
  std::string_view text = run.scene_text;
  std::string scene;
  int lines = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    scene += fmt::format("| {}\n", text.substr(0, nl));
    ++lines;
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
  }
  out += fmt::format("scene {}\n{}", lines, scene);
  Writer w;
  run.simulation->fields(w);
  w.out += fmt::format("records {}\n", run.summary.records.size());
  auto records = run.summary.records;
  record_fields(w, records);
  out += w.out;
  return seal(std::move(out));
}

NativeRun parse_checkpoint(const std::string& file_name, const std::string& contents) {
  const std::string_view body = unseal(file_name, contents, kHeader);  // nothing is read from a cut or damaged file
  Lines lines(file_name, body);
  lines.next("the header");
  const std::string scene_file(lines.keyed("scene-file", "scene-file PATH"));
  const std::string precision(lines.keyed("precision", "precision double|fixed40|modern|-"));
  if (precision != "-" && precision != "double" && precision != "fixed40" && precision != "modern")
    throw InputError({file_name, lines.number(), 11}, fmt::format("precision \"{}\"", precision), "double, fixed40, modern or -");
  // The same bounds as --threads and --cycles: a sealed file is no proof.
  const int threads = lines.number_field("threads", "threads N", 0, 256);
  const int cycles = lines.number_field("cycles", "cycles N", 0, 10'000'000);
  const int scene_lines = lines.number_field("scene", "scene LINES, then the scene file's lines", 0);
  std::string scene_text;
  for (int i = 0; i < scene_lines; ++i) {
    const std::string_view l = lines.next("the scene's lines");
    if (l.substr(0, 2) != "| " && l != "|") throw InputError({file_name, lines.number(), 1}, "a scene line without its \"| \"", "\"| \" and a line of the scene");
    scene_text += l.size() > 2 ? l.substr(2) : std::string_view{};
    scene_text += '\n';
  }
  std::map<std::string, SavedField, std::less<>> fields, record_fields_saved;
  int record_count = -1, records_line = 0;
  while (!lines.done()) {
    const std::string_view line = lines.next("a field");
    const auto parts = split(line);
    if (parts.size() == 2 && parts[0] == "records" && record_count < 0) {
      int n = 0;
      if (std::from_chars(parts[1].data(), parts[1].data() + parts[1].size(), n).ptr != parts[1].data() + parts[1].size() || n < 1)
        throw InputError({file_name, lines.number(), 9}, fmt::format("bad records \"{}\"", parts[1]), "a whole number, at least 1");
      record_count = n;
      records_line = lines.number();
      continue;
    }
    std::size_t count = 0;
    if (parts.size() != 4 || parts[0] != "field" || parts[2].size() != 1 || std::string_view("diw").find(parts[2][0]) == std::string_view::npos ||
        std::from_chars(parts[3].data(), parts[3].data() + parts[3].size(), count).ptr != parts[3].data() + parts[3].size())
      throw InputError({file_name, lines.number(), 1}, fmt::format("line is \"{}\"", line.substr(0, 60)), "field NAME d|i|w COUNT, or records N");
    auto& into = record_count < 0 ? fields : record_fields_saved;
    SavedField f{parts[2][0], lines.number(), {}, {}};
    while (f.values.size() < count) {
      const std::string_view values_line = lines.next("the field's values");
      const auto values = split(values_line);
      if (values.empty() || values.size() > static_cast<std::size_t>(kPerLine) || f.values.size() + values.size() > count)
        throw InputError({file_name, lines.number(), 1}, fmt::format("{} values on a line of field \"{}\"", values.size(), parts[1]),
                         fmt::format("up to {} a line, {} in all", kPerLine, count));
      f.values.insert(f.values.end(), values.begin(), values.end());
      for (const std::string_view v : values) f.at.emplace_back(lines.number(), static_cast<int>(v.data() - values_line.data()) + 1);
    }
    if (!into.emplace(std::string(parts[1]), std::move(f)).second)
      throw InputError({file_name, lines.number(), 1}, fmt::format("field \"{}\" given twice", parts[1]), "each field once");
  }
  if (record_count < 0) throw InputError({file_name, lines.number(), 0}, "no records line", "records N after the run's fields");

  NativeRun run = [&] {
    try {
      return start_native_run(scene_file, scene_text, precision == "-" ? "" : precision, threads, cycles);
    } catch (const InputError& e) {
      throw InputError({file_name, 0, 0}, fmt::format("its scene does not load: {}", e.what()), "the scene the run was started with");
    }
  }();
  const Geometry geometry = make_geometry(run.scene);
  const Ranges ranges{cycles, static_cast<int>(run.simulation->state().size()) * geometry.image_count};
  Reader reader(file_name, fields, &ranges);
  run.simulation->fields(reader);
  reader.check_all_used();
  if (record_count != reader.cycle() + 1)
    throw InputError({file_name, records_line, 9}, fmt::format("records {}, but the run is at cycle {}", record_count, reader.cycle()),
                     fmt::format("one record a cycle from cycle 0: records {}", reader.cycle() + 1));
  run.summary.records.assign(static_cast<std::size_t>(record_count), Record{});
  Reader record_reader(file_name, record_fields_saved);
  record_fields(record_reader, run.summary.records);
  record_reader.check_all_used();
  return run;
}

void save_checkpoint(const std::string& path, const NativeRun& run) { write_file_atomically(path, format_checkpoint(run)); }
NativeRun load_checkpoint(const std::string& path) {
  return parse_checkpoint(path, read_input_file(path, "a readable checkpoint file", kCheckpointFile));
}

}  // namespace maniac::sim
