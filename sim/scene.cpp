#include "sim/scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <toml++/toml.h>
#include <utility>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/input_limits.hpp"
#include "emulator/files/toml_file.hpp"
#include "emulator/files/home.hpp"
#include "emulator/files/input_error.hpp"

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

// Reads one file, remembering where each value came from so that every
// complaint names the key and its line.
class Reader {
 public:
  Reader(std::string file, const toml::table& root) : file_(std::move(file)), root_(root) {}

  Location at(const toml::node& n) const {
    return {file_, static_cast<int>(n.source().begin.line), static_cast<int>(n.source().begin.column)};
  }
  Location whole() const { return {file_, 0, 0}; }
  bool has_time_cycles() const {
    const toml::node* t = root_.get("time");
    return t != nullptr && t->is_table() && t->as_table()->get("cycles") != nullptr;
  }

  // Every key of `t` must be one of `known`; `where` names the table.
  void only(const toml::table& t, const std::string& where, std::initializer_list<const char*> known) const {
    for (const auto& [key, node] : t) {
      const std::string_view name = key.str();  // clang 14 lets no lambda capture a structured binding
      const bool ok = std::any_of(known.begin(), known.end(), [&](const char* k) { return name == k; });
      if (!ok) {
        std::string list;
        for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        throw InputError(at(node), fmt::format("unknown key '{}{}'", where.empty() ? "" : where + ".", key.str()), list);
      }
    }
  }

  const toml::table* section(const char* name) const {
    const toml::node* n = root_.get(name);
    if (n == nullptr) return nullptr;
    if (!n->is_table()) throw InputError(at(*n), fmt::format("'{}' is not a table", name), fmt::format("a [{}] section", name));
    return n->as_table();
  }

  void number(const toml::table* t, const char* sec, const char* key, double& out) const {
    const toml::node* n = t == nullptr ? nullptr : t->get(key);
    if (n == nullptr) return;
    if (const auto* f = n->as_floating_point()) out = f->get();
    else if (const auto* i = n->as_integer()) out = static_cast<double>(i->get());
    else throw InputError(at(*n), fmt::format("'{}.{}' is not a number", sec, key), "a number");
    if (!std::isfinite(out)) throw InputError(at(*n), fmt::format("'{}.{}' is not finite", sec, key), "a finite number");
  }

  void integer(const toml::table* t, const char* sec, const char* key, int& out) const {
    const toml::node* n = t == nullptr ? nullptr : t->get(key);
    if (n == nullptr) return;
    const auto* i = n->as_integer();
    if (i == nullptr) throw InputError(at(*n), fmt::format("'{}.{}' is not an integer", sec, key), "an integer");
    if (i->get() < -1000000000 || i->get() > 1000000000)
      throw InputError(at(*n), fmt::format("'{}.{}' is out of range", sec, key), "an integer of at most 10^9");
    out = static_cast<int>(i->get());
  }

  void pair(const toml::table* t, const char* sec, const char* key, double& x, double& y) const {
    const toml::node* n = t == nullptr ? nullptr : t->get(key);
    if (n == nullptr) return;
    const auto* arr = n->as_array();
    if (arr == nullptr || arr->size() != 2 || !(*arr)[0].is_number() || !(*arr)[1].is_number())
      throw InputError(at(*n), fmt::format("'{}.{}' is not a pair of numbers", sec, key), "[x, y]");
    x = (*arr)[0].value<double>().value();
    y = (*arr)[1].value<double>().value();
    if (!std::isfinite(x) || !std::isfinite(y))
      throw InputError(at(*n), fmt::format("'{}.{}' is not finite", sec, key), "a pair of finite numbers");
  }

  template <typename Enum>
  void choice(const toml::table* t, const char* sec, const char* key, Enum& out,
              std::initializer_list<std::pair<const char*, Enum>> options) const {
    const toml::node* n = t == nullptr ? nullptr : t->get(key);
    if (n == nullptr) return;
    std::string list;
    for (const auto& o : options) list += (list.empty() ? "\"" : ", \"") + std::string(o.first) + "\"";
    const auto* s = n->as_string();
    if (s != nullptr)
      for (const auto& o : options)
        if (s->get() == o.first) {
          out = o.second;
          return;
        }
    throw InputError(at(*n), fmt::format("bad value for '{}{}'", sec[0] ? std::string(sec) + "." : "", key), "one of " + list);
  }

  // A value check after reading: `ok` false names the key's own line.
  void require(bool ok, const toml::table* t, const char* sec, const char* key, const std::string& expected) const {
    if (ok) return;
    const toml::node* n = t == nullptr ? nullptr : t->get(key);
    throw InputError(n != nullptr ? at(*n) : whole(), fmt::format("impossible value for '{}.{}'", sec, key), expected);
  }

 private:
  std::string file_;
  const toml::table& root_;
};

// [metropolis]: the hard-disk problem's own keys (method = "metropolis").
void read_metropolis(const Reader& r, Scene& s) {
  const toml::table* t = r.section("metropolis");
  if (t != nullptr && s.method != Method::Metropolis)
    throw InputError(r.at(*t), "a [metropolis] table in a scene whose method is not \"metropolis\"", "method = \"metropolis\"");
  if (s.method != Method::Metropolis) return;
  MetropolisScene& m = s.metropolis;
  if (!r.has_time_cycles()) s.cycles = 64;  // the paper's 48 to 64 cycles a point, after up to 16
  if (t == nullptr) return;
  m.line = static_cast<int>(t->source().begin.line);
  r.only(*t, "metropolis",
         {"per_row", "rows", "nu", "diameter", "alpha", "zone_limit", "zones", "seed", "print_every", "cycles"});
  r.integer(t, "metropolis", "per_row", m.per_row);
  r.integer(t, "metropolis", "rows", m.rows);
  r.number(t, "metropolis", "nu", m.nu);
  r.number(t, "metropolis", "diameter", m.diameter);
  r.number(t, "metropolis", "alpha", m.alpha);
  r.number(t, "metropolis", "zone_limit", m.zone_limit);
  r.integer(t, "metropolis", "zones", m.zones);
  r.integer(t, "metropolis", "print_every", m.print_every);
  r.integer(t, "metropolis", "cycles", s.cycles);
  if (const toml::node* n = t->get("seed")) {
    const auto* i = n->as_integer();
    if (i == nullptr || i->get() <= 0 || i->get() >= (std::int64_t{1} << 38))
      throw InputError(r.at(*n), "'metropolis.seed' is not an integer in (0, 2^38)", "a 38-digit binary number, 0 < seed < 274877906944");
    m.seed = i->get();
  }
  r.require(m.per_row >= 2 && m.per_row <= 1000, t, "metropolis", "per_row", "2 <= per_row <= 1000");
  r.require(m.rows >= 2 && m.rows <= 1000 && m.rows % 2 == 0, t, "metropolis", "rows",
            "an even number of rows from 2 to 1000 (the shifted rows must meet across the box)");
  r.require(m.nu >= 0 && m.nu < 8, t, "metropolis", "nu", "0 <= nu < 8");
  r.require(m.diameter >= 0 && m.diameter < m.spacing(), t, "metropolis", "diameter", "0 < diameter < 1 / per_row (0: from nu)");
  r.require(m.alpha >= 0 && m.alpha < 0.25, t, "metropolis", "alpha", "0 <= alpha < 1/4 of the box (0: d - d0)");
  r.require(m.zone_limit > 1 && m.zone_limit * m.d0() + m.max_move() < 0.25, t, "metropolis", "zone_limit",
            "K > 1 with K d0 + alpha < 1/4 of the box");
  r.require(m.zones >= 1 && m.zones <= 4096, t, "metropolis", "zones", "1 <= zones <= 4096");
  r.require(m.print_every >= 1, t, "metropolis", "print_every", "print_every >= 1");
  r.require(s.cycles >= 0 && s.cycles <= 10000000, t, "metropolis", "cycles", "0 <= cycles <= 10^7");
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
  }
  if (s.method == Method::Metropolis && s.precision != Precision::Double)
    throw InputError(loc, "the Metropolis method's reference runs in double precision (its 40-bit model is the program's)",
                     "precision = \"double\"");
  if (s.method == Method::Jacobian && s.precision != Precision::Double)
    throw InputError(loc, "the Jacobian method runs in double precision", "precision = \"double\"");
}

Scene parse_scene(const std::string& text, const std::string& file) {
  const toml::table root = parse_toml(file, text);
  const Reader r(file, root);
  r.only(root, "", {"name", "method", "program", "vessel", "walls", "gas", "force", "time", "neighbours", "run", "diagnostics", "jacobian", "metropolis"});

  Scene s;
  s.file = file;
  s.name = std::filesystem::path(file).stem().string();
  if (const toml::node* n = root.get("name")) {
    if (!n->is_string()) throw InputError(r.at(*n), "'name' is not a string", "a string");
    s.name = n->as_string()->get();
  }
  if (const toml::node* n = root.get("program")) {
    if (!n->is_string()) throw InputError(r.at(*n), "'program' is not a string", "the name of a historical program");
    s.program = n->as_string()->get();
  }
  r.choice(&root, "", "method", s.method, {{"neighbour", Method::Neighbour}, {"jacobian", Method::Jacobian}, {"metropolis", Method::Metropolis}});

  const toml::table* vessel = r.section("vessel");
  if (vessel) r.only(*vessel, "vessel", {"left", "right", "bottom", "top"});
  r.number(vessel, "vessel", "left", s.left);
  r.number(vessel, "vessel", "right", s.right);
  r.number(vessel, "vessel", "bottom", s.bottom);
  r.number(vessel, "vessel", "top", s.top);
  r.require(s.right > s.left, vessel, "vessel", "right", "right > left");
  r.require(s.top > s.bottom, vessel, "vessel", "top", "top > bottom");

  const toml::table* walls = r.section("walls");
  if (walls) r.only(*walls, "walls", {"left", "right", "bottom", "top", "neighbours"});
  r.choice(walls, "walls", "neighbours", s.walls.neighbours, {{"searched", WallNeighbours::Searched}, {"kept", WallNeighbours::Kept}});
  const std::initializer_list<std::pair<const char*, WallModel>> models = {
      {"mirror", WallModel::Mirror}, {"reflect", WallModel::Reflect}, {"open", WallModel::Open}, {"periodic", WallModel::Periodic}};
  r.choice(walls, "walls", "left", s.walls.left, models);
  r.choice(walls, "walls", "right", s.walls.right, models);
  r.choice(walls, "walls", "bottom", s.walls.bottom, models);
  r.choice(walls, "walls", "top", s.walls.top, models);
  r.require((s.walls.left == WallModel::Periodic) == (s.walls.right == WallModel::Periodic), walls, "walls", "right",
            "left and right both periodic or neither");
  r.require((s.walls.top == WallModel::Periodic) == (s.walls.bottom == WallModel::Periodic), walls, "walls", "top",
            "top and bottom both periodic or neither");

  const toml::table* gas = r.section("gas");
  if (gas)
    r.only(*gas, "gas", {"spacing", "surface", "top", "prominence_base", "prominence_height", "prominence_centre", "points",
                         "velocity", "mass", "shift"});
  s.prominence_centre = s.axis();
  r.number(gas, "gas", "spacing", s.spacing);
  r.number(gas, "gas", "surface", s.surface);
  r.number(gas, "gas", "top", s.gas_top);
  r.number(gas, "gas", "prominence_base", s.prominence_base);
  r.number(gas, "gas", "prominence_height", s.prominence_height);
  r.number(gas, "gas", "prominence_centre", s.prominence_centre);
  r.integer(gas, "gas", "points", s.expected_points);
  if (gas && gas->get("points")) s.expected_points_line = static_cast<int>(gas->get("points")->source().begin.line);
  r.pair(gas, "gas", "velocity", s.velocity_x, s.velocity_y);
  r.number(gas, "gas", "mass", s.mass);
  if (const toml::node* n = gas ? gas->get("shift") : nullptr) {
    const auto* arr = n->as_array();
    if (arr == nullptr) throw InputError(r.at(*n), "'gas.shift' is not an array", "[[point, dx, dy], ...]");
    for (const auto& item : *arr) {
      const auto* t = item.as_array();
      const bool shape = t != nullptr && (t->size() == 3 || t->size() == 5) && (*t)[0].is_integer() &&
                         std::all_of(t->begin() + 1, t->end(), [](const toml::node& v) { return v.is_number(); });
      if (!shape) throw InputError(r.at(item), "a 'gas.shift' entry is not [point, dx, dy] or [point, dx, dy, vx, vy]",
                                   "[point index, dx, dy] or [point index, dx, dy, vx, vy]");
      const auto num = [&](std::size_t k) { return k < t->size() ? (*t)[k].value<double>().value() : 0.0; };
      const std::int64_t point = (*t)[0].value<std::int64_t>().value();
      if (point < 0 || point > 1000000000)
        throw InputError(r.at((*t)[0]), fmt::format("'gas.shift' point {} is out of range", point), "a point index from 0 to 10^9");
      for (std::size_t k = 1; k < t->size(); ++k)
        if (!std::isfinite(num(k))) throw InputError(r.at((*t)[k]), "a 'gas.shift' value is not finite", "a finite number");
      s.shifts.push_back({static_cast<int>(point), num(1), num(2), num(3), num(4),
                          static_cast<int>(item.source().begin.line)});
    }
  }
  r.require(s.spacing > 0 && s.spacing <= (s.right - s.left), gas, "gas", "spacing", "0 < spacing <= vessel width");
  r.require(s.surface >= s.bottom && s.surface < s.top, gas, "gas", "surface", "bottom <= surface < top");
  r.require(s.gas_top > s.surface && s.gas_top <= s.top, gas, "gas", "top", "surface < gas top <= vessel top");
  r.require(s.prominence_base >= 0, gas, "gas", "prominence_base", "a base >= 0");
  r.require(s.prominence_height >= 0 && s.surface - s.prominence_height >= s.bottom, gas, "gas", "prominence_height",
            "a height >= 0 that stays inside the vessel");
  r.require(s.expected_points >= 0, gas, "gas", "points", "a count >= 0 (0: no check)");
  r.require(s.mass > 0, gas, "gas", "mass", "mass > 0");
  const double width = s.right - s.left, height = s.top - s.bottom;
  r.require(width / s.spacing * (height / s.spacing) <= 1e7, gas, "gas", "spacing", "at most 10^7 lattice sites in the vessel");

  const toml::table* force = r.section("force");
  if (force) r.only(*force, "force", {"a", "alpha", "variant", "gravity"});
  r.number(force, "force", "a", s.a);
  r.number(force, "force", "alpha", s.alpha);
  r.choice(force, "force", "variant", s.variant,
           {{"one-sided", ForceVariant::OneSided}, {"either", ForceVariant::Either}, {"both", ForceVariant::Both}});
  r.pair(force, "force", "gravity", s.gravity_x, s.gravity_y);
  r.require(s.a > 0, force, "force", "a", "a > 0 (the force is repulsive)");
  r.require(s.alpha > 0 && s.alpha <= 8, force, "force", "alpha", "0 < alpha <= 8");

  const toml::table* time = r.section("time");
  if (time) r.only(*time, "time", {"dt", "cycles", "integrator"});
  r.number(time, "time", "dt", s.dt);
  r.integer(time, "time", "cycles", s.cycles);
  r.choice(time, "time", "integrator", s.integrator, {{"leapfrog", Integrator::Leapfrog}, {"euler", Integrator::Euler}});
  r.require(s.dt > 0 && s.dt <= 1, time, "time", "dt", "0 < dt <= 1");
  r.require(s.cycles >= 0 && s.cycles <= 10000000, time, "time", "cycles", "0 <= cycles <= 10^7");

  const toml::table* nb = r.section("neighbours");
  if (nb) r.only(*nb, "neighbours", {"count", "candidates", "metric", "ties", "refresh", "refresh_every", "refresh_distance"});
  r.integer(nb, "neighbours", "count", s.neighbours);
  r.integer(nb, "neighbours", "candidates", s.candidates);
  r.choice(nb, "neighbours", "metric", s.metric, {{"manhattan", Metric::Manhattan}, {"euclidean", Metric::Euclidean}});
  r.choice(nb, "neighbours", "ties", s.ties, {{"max", TieRule::Max}, {"euclidean", TieRule::Euclidean}, {"index", TieRule::Index}});
  r.choice(nb, "neighbours", "refresh", s.refresh, {{"never", Refresh::Never}, {"every", Refresh::Every}, {"moved", Refresh::Moved}});
  r.integer(nb, "neighbours", "refresh_every", s.refresh_every);
  r.number(nb, "neighbours", "refresh_distance", s.refresh_distance);
  r.require(s.neighbours >= 1 && s.neighbours <= 64, nb, "neighbours", "count", "1 <= count <= 64");
  r.require(s.candidates >= s.neighbours && s.candidates <= 1000, nb, "neighbours", "candidates", "count <= candidates <= 1000");
  r.require(s.refresh_every >= 1, nb, "neighbours", "refresh_every", "refresh_every >= 1");
  r.require(s.refresh_distance > 0, nb, "neighbours", "refresh_distance", "refresh_distance > 0");

  const toml::table* run = r.section("run");
  if (run) r.only(*run, "run", {"precision", "threads"});
  r.choice(run, "run", "precision", s.precision,
           {{"double", Precision::Double}, {"fixed40", Precision::Fixed40}, {"modern", Precision::Modern}});
  r.integer(run, "run", "threads", s.threads);
  r.require(s.threads >= 1 && s.threads <= 256, run, "run", "threads", "1 <= threads <= 256");

  const toml::table* jac = r.section("jacobian");
  if (jac) r.only(*jac, "jacobian", {"pressure", "gamma"});
  r.number(jac, "jacobian", "pressure", s.pressure);
  r.number(jac, "jacobian", "gamma", s.gamma);
  r.require(s.pressure > 0, jac, "jacobian", "pressure", "pressure > 0");
  r.require(s.gamma >= 1 && s.gamma <= 5, jac, "jacobian", "gamma", "1 <= gamma <= 5");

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
  const toml::table* diag = r.section("diagnostics");
  if (diag) {
    r.only(*diag, "diagnostics", {"record"});
    if (const toml::node* n = diag->get("record")) {
      const auto* arr = n->as_array();
      if (arr == nullptr) throw InputError(r.at(*n), "'diagnostics.record' is not an array", "an array of names");
      s.record.clear();
      const Diagnostic all[] = {Diagnostic::Energy,        Diagnostic::Momentum,         Diagnostic::Centre,
                                Diagnostic::MinDistance,   Diagnostic::NeighbourChanges, Diagnostic::CandidateMisses,
                                Diagnostic::WallContacts,  Diagnostic::MinJacobian,      Diagnostic::MeshNeighbours};
      std::string list;
      for (Diagnostic d : all) list += (list.empty() ? "" : ", ") + std::string(diagnostic_name(d));
      for (const auto& item : *arr) {
        const auto* str = item.as_string();
        const Diagnostic* found = nullptr;
        if (str != nullptr)
          for (const Diagnostic& d : all)
            if (str->get() == diagnostic_name(d)) found = &d;
        if (found == nullptr) throw InputError(r.at(item), "unknown diagnostic in 'diagnostics.record'", list);
        const bool jacobian_only = *found == Diagnostic::MinJacobian || *found == Diagnostic::MeshNeighbours;
        const bool neighbour_only = *found == Diagnostic::CandidateMisses || *found == Diagnostic::NeighbourChanges ||
                                    *found == Diagnostic::WallContacts;
        if (jacobian_only && s.method != Method::Jacobian)
          throw InputError(r.at(item), fmt::format("diagnostic '{}' belongs to the Jacobian method", str->get()),
                           "method = \"jacobian\" or another diagnostic");
        if (neighbour_only && s.method != Method::Neighbour)
          throw InputError(r.at(item), fmt::format("diagnostic '{}' belongs to the neighbour method", str->get()),
                           "method = \"neighbour\" or another diagnostic");
        if (*found == Diagnostic::CandidateMisses && s.precision == Precision::Modern)
          throw InputError(r.at(item), "modern mode has no candidates, so no candidate misses",
                           "precision = \"double\" or \"fixed40\"");
        if (!s.records(*found)) s.record.push_back(*found);
      }
    }
  }

  {
    const toml::node* where = run ? run->get("precision") : nullptr;
    check_precision(s, where ? r.at(*where) : r.whole());
  }
  return s;
}

Scene load_scene(const std::string& path) {
  std::string text;
  try {
    text = read_file(path, kSceneFile);
  } catch (const UnreadableFile& e) {
    throw InputError({path, 0, 0}, e.reason(), "a readable scene file");
  }
  return parse_scene(text, path);
}

std::string resolve_scene_path(const std::string& name_or_path) {
  if (std::filesystem::exists(name_or_path)) return name_or_path;
  const std::string in_tree = home_path("sim/scenes/" + name_or_path);
  if (std::filesystem::exists(in_tree)) return in_tree;
  if (std::filesystem::exists(in_tree + ".toml")) return in_tree + ".toml";
  return name_or_path;  // let the reader report it
}

}  // namespace maniac::sim
