#include "sim/scene.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <map>
#include <toml++/toml.h>
#include <sstream>
#include <utility>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/input_limits.hpp"
#include "emulator/files/toml_file.hpp"
#include "emulator/files/home.hpp"
#include "emulator/files/input_error.hpp"
#include "sim/scene_keys.hpp"

namespace maniac::sim {

double MetropolisScene::d0() const { return diameter > 0 ? diameter : spacing() * (1.0 - std::exp2(nu - 8.0)); }
double MetropolisScene::max_move() const { return alpha > 0 ? alpha : spacing() - d0(); }

bool Scene::records(Diagnostic d) const { return std::find(record.begin(), record.end(), d) != record.end(); }

const char* diagnostic_name(Diagnostic d) {
  switch (d) {
    case Diagnostic::Energy: return "energy";
    case Diagnostic::Momentum: return "momentum";
    case Diagnostic::Centre: return "centre";
    case Diagnostic::MinDistance: return "min_distance";
    case Diagnostic::NeighbourChanges: return "neighbour_changes";
    case Diagnostic::CandidateMisses: return "candidate_misses";
    case Diagnostic::WallContacts: return "wall_contacts";
    case Diagnostic::MinJacobian: return "min_jacobian";
    case Diagnostic::MeshNeighbours: return "mesh_neighbours";
  }
  return "?";
}

namespace {

// Reads one file (and the command line's --set), remembering where each
// value came from so that every complaint names the key and its line. The
// keys, how each is read and what each takes come from the table in
// scene_keys.cpp.
class Reader {
 public:
  Reader(std::string file, const toml::table& root, const std::map<const toml::node*, Location>& given)
      : file_(std::move(file)), root_(root), given_(given) {}

  Location at(const toml::node& n) const {
    if (auto it = given_.find(&n); it != given_.end()) return it->second;
    return {file_, static_cast<int>(n.source().begin.line), static_cast<int>(n.source().begin.column)};
  }
  NodePlace place() const {
    return [this](const toml::node& n) { return at(n); };
  }
  Location whole() const { return {file_, 0, 0}; }
  bool has(const char* table, const char* key) const {
    const toml::node* t = root_.get(table);
    return t != nullptr && t->is_table() && t->as_table()->get(key) != nullptr;
  }

  // Every key of `t` must be one of the table's (scene_keys.cpp); `where` names the table.
  void only(const toml::table& t, const std::string& where) const {
    std::vector<std::string> known = scene_table_keys(where);
    if (where.empty())
      for (const std::string& table : scene_tables()) known.push_back(table);
    for (const auto& [key, node] : t) {
      const std::string_view name = key.str();  // clang 14 lets no lambda capture a structured binding
      if (std::find(known.begin(), known.end(), name) == known.end())
        throw InputError(at(node), fmt::format("unknown key '{}{}'", where.empty() ? "" : where + ".", key.str()), fmt::format("{}", fmt::join(known, ", ")));
    }
  }

  const toml::table* section(const char* name) const {
    const toml::node* n = root_.get(name);
    if (n == nullptr) return nullptr;
    if (!n->is_table()) throw InputError(at(*n), fmt::format("'{}' is not a table", name), fmt::format("a [{}] section", name));
    return n->as_table();
  }

  // The table's keys that the file gives, read in the table's order.
  const toml::table* read(const char* name, Scene& s) const {
    const toml::table* t = name[0] != 0 ? section(name) : &root_;
    if (t == nullptr) return nullptr;
    only(*t, name);
    const NodePlace where = place();
    for (const SceneKey& k : scene_keys())
      if (k.table() == name)
        if (const toml::node* n = t->get(k.leaf())) k.read(k, *n, s, where);
    return t;
  }

  // A value check after reading: `ok` false names the key's own line, and
  // what the key takes (its range in the table).
  void require(bool ok, const char* key) const {
    if (ok) return;
    const SceneKey* k = find_scene_key(key);
    if (k == nullptr) throw std::logic_error(std::string("no scene key ") + key);
    const toml::node* t = root_.get(k->table());
    const toml::node* n = t != nullptr && t->is_table() ? t->as_table()->get(k->leaf()) : nullptr;
    throw InputError(n != nullptr ? at(*n) : whole(), fmt::format("impossible value for '{}'", key), k->range);
  }

 private:
  std::string file_;
  const toml::table& root_;
  const std::map<const toml::node*, Location>& given_;
};

// `--set KEY=VALUE`: the value put into the file's table before it is read,
// so that it is checked as the file's own would be; `given` remembers the
// nodes it made, for the complaints to name the --set rather than a line.
void apply_set(toml::table& root, const std::string& set, std::map<const toml::node*, Location>& given) {
  const Location where{"--set " + set, 0, 0};
  const std::size_t eq = set.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(where, "no KEY=VALUE", "a scene key, '=' and a value, such as time.dt=0.03125");
  std::string name = set.substr(0, eq);
  const std::string value = set.substr(eq + 1);
  if (find_scene_key(name) == nullptr) {
    // A last part that only one key has stands for that key (dt: time.dt).
    const SceneKey* only = nullptr;
    int matches = 0;
    for (const SceneKey& k : scene_keys())
      if (k.leaf() == name) only = &k, ++matches;
    if (matches == 1) name = only->name;
    if (matches > 1) {
      std::vector<std::string> which;
      for (const SceneKey& k : scene_keys())
        if (k.leaf() == name) which.push_back(k.name);
      throw InputError(where, fmt::format("'{}' is the last part of more than one scene key", name),
                       fmt::format("the whole key: {}", fmt::join(which, " or ")));
    }
  }
  const SceneKey* key = find_scene_key(name);
  if (key == nullptr) {
    const std::size_t dot = name.find('.');
    const std::string table = dot == std::string::npos ? std::string() : name.substr(0, dot);
    const std::vector<std::string> tables = scene_tables();
    std::vector<std::string> known;
    if (!table.empty() && std::find(tables.begin(), tables.end(), table) != tables.end()) {
      for (const std::string& leaf : scene_table_keys(table)) known.push_back(table + "." + leaf);
    } else {
      known = scene_table_keys("");
      for (const std::string& t : tables) known.push_back(t + ".KEY");
    }
    throw InputError(where, fmt::format("unknown scene key '{}'", name),
                     fmt::format("one of {} (docs/scenes.md lists every key)", fmt::join(known, ", ")));
  }
  // The value as TOML; a word that is none (reflect) as a string.
  toml::table parsed;
  try {
    const std::string doc = "v = " + value;
    parsed = toml::parse(std::string_view(doc), std::string_view("--set"));
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
    parsed.insert("v", value);
  }
  toml::table* into = &root;
  if (!key->table().empty()) {
    toml::node* t = root.get(key->table());
    if (t == nullptr) t = &root.insert_or_assign(key->table(), toml::table{}).first->second;
    if (!t->is_table()) throw InputError(where, fmt::format("the scene's '{}' is not a table", key->table()), "a table to set the key in");
    into = t->as_table();
  }
  parsed.get("v")->visit([&](auto&& v) { into->insert_or_assign(key->leaf(), std::move(v)); });
  toml::node& made = *into->get(key->leaf());
  // The value and everything in it (an array's items) are the --set's.
  const std::function<void(toml::node&)> mark = [&](toml::node& n) {
    given[&n] = where;
    if (auto* a = n.as_array())
      for (auto& item : *a) mark(item);
  };
  mark(made);
}

// [metropolis]: the hard-disk problem's own keys (method = "metropolis").
void read_metropolis(const Reader& r, Scene& s) {
  const toml::table* t = r.section("metropolis");
  if (t != nullptr && s.method != Method::Metropolis)
    throw InputError(r.at(*t), "a [metropolis] table in a scene whose method is not \"metropolis\"", "method = \"metropolis\"");
  if (s.method != Method::Metropolis) return;
  MetropolisScene& m = s.metropolis;
  if (!r.has("time", "cycles")) s.cycles = 64;  // the paper's 48 to 64 cycles a point, after up to 16
  if (t == nullptr) return;
  m.line = static_cast<int>(t->source().begin.line);
  r.read("metropolis", s);
  r.require(m.per_row >= 2 && m.per_row <= 1000, "metropolis.per_row");
  r.require(m.rows >= 2 && m.rows <= 1000 && m.rows % 2 == 0, "metropolis.rows");
  r.require(m.nu >= 0 && m.nu < 8, "metropolis.nu");
  r.require(m.diameter >= 0 && m.diameter < m.spacing(), "metropolis.diameter");
  r.require(m.alpha >= 0 && m.alpha < 0.25, "metropolis.alpha");
  r.require(m.zone_limit > 1 && m.zone_limit * m.d0() + m.max_move() < 0.25, "metropolis.zone_limit");
  r.require(m.zones >= 1 && m.zones <= 4096, "metropolis.zones");
  r.require(m.print_every >= 1, "metropolis.print_every");
  r.require(s.cycles >= 0 && s.cycles <= 10000000, "metropolis.cycles");
}

}  // namespace

void check_precision(Scene& s, const Location& loc) {
  if (s.precision == Precision::Modern && s.walls.neighbours != WallNeighbours::Searched)
    throw InputError(loc, "modern mode searches wall images like points", "walls.neighbours = \"searched\"");
  if (s.precision == Precision::Modern)
    s.record.erase(std::remove(s.record.begin(), s.record.end(), Diagnostic::CandidateMisses), s.record.end());
  if (s.precision == Precision::Fixed40) {
    if (s.method != Method::Neighbour) throw InputError(loc, "the 40-bit model covers the neighbour method", "precision = \"double\"");
    if (s.alpha != 1.0) throw InputError(loc, "the 40-bit model is written for alpha = 1", "force.alpha = 1");
    if (s.variant != ForceVariant::OneSided || s.metric != Metric::Manhattan || s.refresh != Refresh::Never)
      throw InputError(loc, "the 40-bit model follows the 1953 program: one-sided forces, |dx| + |dy|, no refresh",
                       "force.variant = \"one-sided\", neighbours.metric = \"manhattan\", neighbours.refresh = \"never\"");
    if (s.walls.left == WallModel::Periodic || s.walls.top == WallModel::Periodic)
      throw InputError(loc, "the 40-bit model has no periodic walls", "mirror, reflect or open walls");
    if (s.walls.neighbours != WallNeighbours::Searched)
      throw InputError(loc, "the 40-bit model searches wall images like points", "walls.neighbours = \"searched\"");
    if (s.free_surface != FreeSurface::None)
      throw InputError(loc, "the 40-bit model counts every point in E1 and E2, as the program does", "gas.free_surface = \"none\"");
  }
  if (s.method == Method::Metropolis && s.precision != Precision::Double)
    throw InputError(loc, "the Metropolis method's reference runs in double precision (its 40-bit model is the program's)",
                     "precision = \"double\"");
  if (s.method == Method::Jacobian && s.precision != Precision::Double)
    throw InputError(loc, "the Jacobian method runs in double precision", "precision = \"double\"");
}

Scene parse_scene(const std::string& text, const std::string& file, const std::vector<std::string>& sets) {
  toml::table root = parse_toml(file, text);
  std::map<const toml::node*, Location> given;
  for (const std::string& set : sets) apply_set(root, set, given);
  const Reader r(file, root, given);
  r.only(root, "");

  Scene s;
  s.file = file;
  s.name = std::filesystem::path(file).stem().string();
  r.read("", s);

  r.read("vessel", s);
  r.require(s.right > s.left, "vessel.right");
  r.require(s.top > s.bottom, "vessel.top");

  r.read("walls", s);
  r.require((s.walls.left == WallModel::Periodic) == (s.walls.right == WallModel::Periodic), "walls.right");
  r.require((s.walls.top == WallModel::Periodic) == (s.walls.bottom == WallModel::Periodic), "walls.top");

  s.prominence_centre = s.axis();
  const toml::table* gas = r.read("gas", s);
  if (gas && gas->get("points")) s.expected_points_line = r.at(*gas->get("points")).line;
  const double width = s.right - s.left, height = s.top - s.bottom;
  r.require(s.spacing > 0 && s.spacing <= width && width / s.spacing * (height / s.spacing) <= 1e7, "gas.spacing");
  r.require(s.surface >= s.bottom && s.surface < s.top, "gas.surface");
  r.require(s.gas_top > s.surface && s.gas_top <= s.top, "gas.top");
  r.require(s.prominence_base >= 0, "gas.prominence_base");
  r.require(s.prominence_height >= 0 && s.surface - s.prominence_height >= s.bottom, "gas.prominence_height");
  r.require(s.expected_points >= 0, "gas.points");
  r.require(s.mass > 0, "gas.mass");

  r.read("force", s);
  r.require(s.a > 0, "force.a");
  r.require(s.alpha > 0 && s.alpha <= 8, "force.alpha");

  r.read("time", s);
  r.require(s.dt > 0 && s.dt <= 1, "time.dt");
  r.require(s.cycles >= 0 && s.cycles <= 10000000, "time.cycles");

  const toml::table* nb = r.read("neighbours", s);
  if (const toml::node* c = nb ? nb->get("candidates") : nullptr) {
    s.candidates_line = static_cast<int>(c->source().begin.line);
    s.candidates_column = static_cast<int>(c->source().begin.column);
  }
  r.require(s.neighbours >= 1 && s.neighbours <= 64, "neighbours.count");
  r.require(s.candidates >= s.neighbours && s.candidates <= 1000, "neighbours.candidates");
  r.require(s.refresh_every >= 1, "neighbours.refresh_every");
  r.require(s.refresh_distance > 0, "neighbours.refresh_distance");

  const toml::table* run = r.read("run", s);
  r.require(s.threads >= 1 && s.threads <= 256, "run.threads");

  r.read("jacobian", s);
  r.require(s.pressure > 0, "jacobian.pressure");
  r.require(s.gamma >= 1 && s.gamma <= 5, "jacobian.gamma");

  read_metropolis(r, s);

  // Default diagnostics: all that apply to the method.
  if (s.method == Method::Metropolis)
    s.record = {Diagnostic::MinDistance};
  else if (s.method == Method::Jacobian)
    s.record = {Diagnostic::Energy, Diagnostic::Momentum, Diagnostic::Centre, Diagnostic::MinDistance,
                Diagnostic::MinJacobian, Diagnostic::MeshNeighbours};
  else
    s.record = {Diagnostic::Energy,         Diagnostic::Momentum,        Diagnostic::Centre,      Diagnostic::MinDistance,
                Diagnostic::NeighbourChanges, Diagnostic::CandidateMisses, Diagnostic::WallContacts};
  r.read("diagnostics", s);

  {
    const toml::node* where = run ? run->get("precision") : nullptr;
    check_precision(s, where ? r.at(*where) : r.whole());
  }
  return s;
}

std::string read_scene_text(const std::string& path) {
  try {
    return read_file(path, kSceneFile);
  } catch (const UnreadableFile& e) {
    if (!std::filesystem::exists(path))
      throw InputError({path, 0, 0}, "no such scene file, nor a built-in scene of that name",
                       fmt::format("a scene file, or one of the built-in scenes {}", fmt::join(builtin_scenes(), ", ")));
    throw InputError({path, 0, 0}, e.reason(), "a readable scene file");
  }
}

Scene load_scene(const std::string& path, const std::vector<std::string>& sets) {
  return parse_scene(read_scene_text(path), path, sets);
}

std::string scene_text_with_sets(const std::string& text, const std::string& file, const std::vector<std::string>& sets) {
  if (sets.empty()) return text;
  toml::table root = parse_toml(file, text);
  std::map<const toml::node*, Location> given;
  for (const std::string& set : sets) apply_set(root, set, given);
  std::ostringstream out;
  out << "# " << file << " with";
  for (const std::string& set : sets) out << " --set " << set;
  out << "\n" << root << "\n";
  return out.str();
}

std::vector<std::string> builtin_scenes() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(home_path("sim/scenes"), ec))
    if (e.path().extension() == ".toml") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string resolve_scene_path(const std::string& name_or_path) {
  if (std::filesystem::exists(name_or_path)) return name_or_path;
  const std::string in_tree = home_path("sim/scenes/" + name_or_path);
  if (std::filesystem::exists(in_tree)) return in_tree;
  if (std::filesystem::exists(in_tree + ".toml")) return in_tree + ".toml";
  return name_or_path;  // let the reader report it
}

}  // namespace maniac::sim
