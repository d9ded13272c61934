#include "sim/scene_keys.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <type_traits>
#include <utility>

namespace maniac::sim {

namespace {

// The field a key fills: a path of members from the scene, e.g. <&Scene::walls, &Walls::left>.
template <auto... M>
decltype(auto) field(Scene& s) {
  return (s.*....*M);
}
template <auto... M>
decltype(auto) field(const Scene& s) {
  return (s.*....*M);
}

std::string show_number(double v) {
  std::string t = fmt::format("{}", v);
  if (t.find_first_of(".eE") == std::string::npos && t.find_first_of("0123456789") != std::string::npos) t += ".0";
  return t;
}

void read_number(const SceneKey& k, const toml::node& n, const NodePlace& at, double& out) {
  if (const auto* f = n.as_floating_point()) out = f->get();
  else if (const auto* i = n.as_integer()) out = static_cast<double>(i->get());
  else throw InputError(at(n), fmt::format("'{}' is not a number", k.name), "a number");
  if (!std::isfinite(out)) throw InputError(at(n), fmt::format("'{}' is not finite", k.name), "a finite number");
}

template <auto... M>
SceneKey number(const char* name, const char* unit, const char* range, const char* meaning) {
  SceneKey k{name, "number", unit, range, meaning, "", {}, {}};
  k.read = [](const SceneKey& key, const toml::node& n, Scene& s, const NodePlace& at) { read_number(key, n, at, field<M...>(s)); };
  k.show = [](const Scene& s) { return show_number(field<M...>(s)); };
  return k;
}

template <auto... M>
SceneKey integer(const char* name, const char* unit, const char* range, const char* meaning) {
  SceneKey k{name, "integer", unit, range, meaning, "", {}, {}};
  k.read = [](const SceneKey& key, const toml::node& n, Scene& s, const NodePlace& at) {
    const auto* i = n.as_integer();
    if (i == nullptr) throw InputError(at(n), fmt::format("'{}' is not an integer", key.name), "an integer");
    if (i->get() < -1000000000 || i->get() > 1000000000)
      throw InputError(at(n), fmt::format("'{}' is out of range", key.name), "an integer of at most 10^9");
    field<M...>(s) = static_cast<int>(i->get());
  };
  k.show = [](const Scene& s) { return fmt::format("{}", field<M...>(s)); };
  return k;
}

// [x, y]: two fields.
template <auto X, auto Y>
SceneKey pair(const char* name, const char* unit, const char* meaning) {
  SceneKey k{name, "[x, y], numbers", unit, "finite numbers", meaning, "", {}, {}};
  k.read = [](const SceneKey& key, const toml::node& n, Scene& s, const NodePlace& at) {
    const auto* arr = n.as_array();
    if (arr == nullptr || arr->size() != 2 || !(*arr)[0].is_number() || !(*arr)[1].is_number())
      throw InputError(at(n), fmt::format("'{}' is not a pair of numbers", key.name), "[x, y]");
    const double x = (*arr)[0].value<double>().value(), y = (*arr)[1].value<double>().value();
    if (!std::isfinite(x) || !std::isfinite(y))
      throw InputError(at(n), fmt::format("'{}' is not finite", key.name), "a pair of finite numbers");
    s.*X = x;
    s.*Y = y;
  };
  k.show = [](const Scene& s) { return fmt::format("[{}, {}]", show_number(s.*X), show_number(s.*Y)); };
  return k;
}

template <typename E>
using Options = std::vector<std::pair<const char*, E>>;

template <typename E>
std::string option_list(const Options<E>& options) {
  std::string list;
  for (const auto& o : options) list += (list.empty() ? "\"" : ", \"") + std::string(o.first) + "\"";
  return list;
}

// One of a few names, each standing for a value of an enum.
template <auto... M>
SceneKey choice(const char* name, const char* range, const char* meaning,
                const Options<std::remove_cvref_t<decltype(field<M...>(std::declval<Scene&>()))>>& options) {
  SceneKey k{name, "one of " + option_list(options), "", range, meaning, "", {}, {}};
  k.read = [options](const SceneKey& key, const toml::node& n, Scene& s, const NodePlace& at) {
    if (const auto* str = n.as_string())
      for (const auto& o : options)
        if (str->get() == o.first) {
          field<M...>(s) = o.second;
          return;
        }
    throw InputError(at(n), fmt::format("bad value for '{}'", key.name), "one of " + option_list(options));
  };
  k.show = [options](const Scene& s) {
    for (const auto& o : options)
      if (o.second == field<M...>(s)) return fmt::format("\"{}\"", o.first);
    return std::string("?");
  };
  return k;
}

template <auto M>
SceneKey text(const char* name, const char* expected, const char* meaning, const char* default_note) {
  SceneKey k{name, "string", "", expected, meaning, default_note, {}, {}};
  k.read = [](const SceneKey& key, const toml::node& n, Scene& s, const NodePlace& at) {
    if (!n.is_string()) throw InputError(at(n), fmt::format("'{}' is not a string", key.name), key.range);
    s.*M = n.as_string()->get();
  };
  k.show = [](const Scene& s) { return fmt::format("\"{}\"", s.*M); };
  return k;
}

SceneKey with_default(SceneKey k, const char* note) {
  k.default_note = note;
  return k;
}

const Options<WallModel> kWallModels = {
    {"mirror", WallModel::Mirror}, {"reflect", WallModel::Reflect}, {"open", WallModel::Open}, {"periodic", WallModel::Periodic}};
const char* const kWallMeaning =
    "mirror: the wall is a plane of symmetry (image points are candidates) with a reflecting backstop; reflect: the backstop "
    "only; open: no wall; periodic: joined to the opposite wall";

// gas.shift: points moved off their sites before the run.
SceneKey shifts() {
  SceneKey k{"gas.shift", "array of [point, dx, dy] or [point, dx, dy, vx, vy]", "lattice spacings; velocity units",
             "point indices from 0 to 10^9, finite numbers",
             "points moved off their lattice sites before the run, each optionally given a velocity of its own on top of "
             "gas.velocity (the stress scenes' close encounters)",
             "", {}, {}};
  k.read = [](const SceneKey&, const toml::node& n, Scene& s, const NodePlace& at) {
    const auto* arr = n.as_array();
    if (arr == nullptr) throw InputError(at(n), "'gas.shift' is not an array", "[[point, dx, dy], ...]");
    s.shifts.clear();
    for (const auto& item : *arr) {
      const auto* t = item.as_array();
      const bool shape = t != nullptr && (t->size() == 3 || t->size() == 5) && (*t)[0].is_integer() &&
                         std::all_of(t->begin() + 1, t->end(), [](const toml::node& v) { return v.is_number(); });
      if (!shape) throw InputError(at(item), "a 'gas.shift' entry is not [point, dx, dy] or [point, dx, dy, vx, vy]",
                                   "[point index, dx, dy] or [point index, dx, dy, vx, vy]");
      const auto num = [&](std::size_t j) { return j < t->size() ? (*t)[j].value<double>().value() : 0.0; };
      const std::int64_t point = (*t)[0].value<std::int64_t>().value();
      if (point < 0 || point > 1000000000)
        throw InputError(at((*t)[0]), fmt::format("'gas.shift' point {} is out of range", point), "a point index from 0 to 10^9");
      for (std::size_t j = 1; j < t->size(); ++j)
        if (!std::isfinite(num(j))) throw InputError(at((*t)[j]), "a 'gas.shift' value is not finite", "a finite number");
      s.shifts.push_back({static_cast<int>(point), num(1), num(2), num(3), num(4), at(item).line});
    }
  };
  k.show = [](const Scene& s) {
    std::string out;
    for (const PointShift& p : s.shifts)
      out += fmt::format("{}[{}, {}, {}, {}, {}]", out.empty() ? "" : ", ", p.point, show_number(p.dx), show_number(p.dy), show_number(p.dvx),
                         show_number(p.dvy));
    return "[" + out + "]";
  };
  return k;
}

SceneKey seed() {
  SceneKey k{"metropolis.seed", "integer", "", "0 < seed < 2^38 (274877906944)",
             "the middle-square sequence's first number, 38 binary digits (the paper gives none: ours)", "", {}, {}};
  k.read = [](const SceneKey&, const toml::node& n, Scene& s, const NodePlace& at) {
    const auto* i = n.as_integer();
    if (i == nullptr || i->get() <= 0 || i->get() >= (std::int64_t{1} << 38))
      throw InputError(at(n), "'metropolis.seed' is not an integer in (0, 2^38)", "a 38-digit binary number, 0 < seed < 274877906944");
    s.metropolis.seed = i->get();
  };
  k.show = [](const Scene& s) { return fmt::format("{}", s.metropolis.seed); };
  return k;
}

const Diagnostic kDiagnostics[] = {Diagnostic::Energy,        Diagnostic::Momentum,         Diagnostic::Centre,
                                   Diagnostic::MinDistance,   Diagnostic::NeighbourChanges, Diagnostic::CandidateMisses,
                                   Diagnostic::WallContacts,  Diagnostic::MinJacobian,      Diagnostic::MeshNeighbours};

SceneKey record() {
  std::string list;
  for (Diagnostic d : kDiagnostics) list += (list.empty() ? "" : ", ") + std::string(diagnostic_name(d));
  SceneKey k{"diagnostics.record", "array of names", "", list,
             "the per-cycle columns `maniac native` prints and writes (neighbour_changes, candidate_misses and wall_contacts: the "
             "neighbour method's; min_jacobian and mesh_neighbours: the Jacobian method's)",
             "all that apply to the method (min_distance alone for metropolis)", {}, {}};
  k.read = [list](const SceneKey&, const toml::node& n, Scene& s, const NodePlace& at) {
    const auto* arr = n.as_array();
    if (arr == nullptr) throw InputError(at(n), "'diagnostics.record' is not an array", "an array of names");
    s.record.clear();
    for (const auto& item : *arr) {
      const auto* str = item.as_string();
      const Diagnostic* found = nullptr;
      if (str != nullptr)
        for (const Diagnostic& d : kDiagnostics)
          if (str->get() == diagnostic_name(d)) found = &d;
      if (found == nullptr) throw InputError(at(item), "unknown diagnostic in 'diagnostics.record'", list);
      const bool jacobian_only = *found == Diagnostic::MinJacobian || *found == Diagnostic::MeshNeighbours;
      const bool neighbour_only = *found == Diagnostic::CandidateMisses || *found == Diagnostic::NeighbourChanges ||
                                  *found == Diagnostic::WallContacts;
      if (jacobian_only && s.method != Method::Jacobian)
        throw InputError(at(item), fmt::format("diagnostic '{}' belongs to the Jacobian method", str->get()),
                         "method = \"jacobian\" or another diagnostic");
      if (neighbour_only && s.method != Method::Neighbour)
        throw InputError(at(item), fmt::format("diagnostic '{}' belongs to the neighbour method", str->get()),
                         "method = \"neighbour\" or another diagnostic");
      if (*found == Diagnostic::CandidateMisses && s.precision == Precision::Modern)
        throw InputError(at(item), "modern mode has no candidates, so no candidate misses", "precision = \"double\" or \"fixed40\"");
      if (!s.records(*found)) s.record.push_back(*found);
    }
  };
  k.show = [](const Scene& s) {
    std::string out;
    for (Diagnostic d : s.record) out += fmt::format("{}\"{}\"", out.empty() ? "" : ", ", diagnostic_name(d));
    return "[" + out + "]";
  };
  return k;
}

std::vector<SceneKey> make_keys() {
  using S = Scene;
  using W = Walls;
  using MS = MetropolisScene;
  const char* const L = "lattice spacings";
  return {
      text<&S::name>("name", "a string", "the scene's name in tables, reports and file names", "the file's name without .toml"),
      choice<&S::method>("method", "", "the 1953 method: Ulam and Pasta's neighbour method, their Jacobian (mesh) method, or the "
                                        "hard disks of Metropolis et al.",
                         {{"neighbour", Method::Neighbour}, {"jacobian", Method::Jacobian}, {"metropolis", Method::Metropolis}}),
      text<&S::program>("program", "the name of a historical program",
                        "the historical program `maniac compare` runs it with (`--program all` runs every one that takes the scene)",
                        "the first registered for the method"),

      number<&S::left>("vessel.left", L, "a finite number", "the vessel's left wall"),
      number<&S::right>("vessel.right", L, "right > left", "the vessel's right wall"),
      number<&S::bottom>("vessel.bottom", L, "a finite number", "the vessel's floor (problem 1: the vacuum below the gas reaches it)"),
      number<&S::top>("vessel.top", L, "top > bottom", "the vessel's lid"),

      choice<&S::walls, &W::left>("walls.left", "", kWallMeaning, kWallModels),
      choice<&S::walls, &W::right>("walls.right", "left and right both periodic or neither", kWallMeaning, kWallModels),
      choice<&S::walls, &W::bottom>("walls.bottom", "", kWallMeaning, kWallModels),
      choice<&S::walls, &W::top>("walls.top", "top and bottom both periodic or neither", kWallMeaning, kWallModels),
      choice<&S::walls, &W::neighbours>(
          "walls.neighbours", "",
          "a reading of LA-1557's special treatment at the walls: searched, wall images compete in the search like points; kept, "
          "the wall images among a point's first eight stay among its eight for the whole run",
          {{"searched", WallNeighbours::Searched}, {"kept", WallNeighbours::Kept}}),

      number<&S::spacing>("gas.spacing", L, "0 < spacing <= vessel width, and at most 10^7 lattice sites in the vessel",
                          "the distance between neighbouring lattice sites at the start"),
      number<&S::surface>("gas.surface", L, "bottom <= surface < top", "the flat gas/vacuum boundary at the start"),
      number<&S::gas_top>("gas.top", L, "surface < gas top <= vessel top", "the top of the gas at the start"),
      number<&S::prominence_base>("gas.prominence_base", L, "a base >= 0",
                                  "the width of the triangular prominence hanging below the surface, apex down (0: none)"),
      number<&S::prominence_height>("gas.prominence_height", L, "a height >= 0 that stays inside the vessel",
                                    "the depth of the prominence below the surface"),
      with_default(number<&S::prominence_centre>("gas.prominence_centre", L, "a finite number", "the prominence's x"),
                   "the vessel's axis, (left + right) / 2"),
      integer<&S::expected_points>("gas.points", "points", "a count >= 0 (0: no check)",
                                   "the number of points the lattice must make: a check on the geometry"),
      pair<&S::velocity_x, &S::velocity_y>("gas.velocity", "lattice spacings per time unit", "every point's velocity at the start"),
      number<&S::mass>("gas.mass", "", "mass > 0", "each point's mass"),
      choice<&S::free_surface>("gas.free_surface", "",
                               "none; excluded: the points whose eight leave a half-plane about them empty are left out of E1 and E2 "
                               "(a reading of LA-1557's special treatment of the boundary)",
                               {{"none", FreeSurface::None}, {"excluded", FreeSurface::Excluded}}),
      shifts(),

      number<&S::a>("force.a", "force units", "a > 0 (the force is repulsive)", "the strength of the pair force a / r^alpha"),
      number<&S::alpha>("force.alpha", "", "0 < alpha <= 8", "the power of the distance in the pair force"),
      choice<&S::variant>("force.variant", "",
                          "one-sided: a point feels its own eight (1953); either: a pair acts if either is among the other's eight; "
                          "both: only if each is",
                          {{"one-sided", ForceVariant::OneSided}, {"either", ForceVariant::Either}, {"both", ForceVariant::Both}}),
      pair<&S::gravity_x, &S::gravity_y>("force.gravity", "lattice spacings per time unit squared", "a uniform acceleration"),

      number<&S::dt>("time.dt", "time units", "0 < dt <= 1", "the time step (1/16: a shift on the machine)"),
      with_default(integer<&S::cycles>("time.cycles", "cycles", "0 <= cycles <= 10^7", "the cycles a run takes"),
                   "100 (64 for the metropolis method)"),
      choice<&S::integrator>("time.integrator", "", "leapfrog, or Euler's forward step",
                             {{"leapfrog", Integrator::Leapfrog}, {"euler", Integrator::Euler}}),

      integer<&S::neighbours>("neighbours.count", "points", "1 <= count <= 64", "the nearest points each point feels (1953: 8)"),
      integer<&S::candidates>("neighbours.candidates", "points", "count <= candidates <= 1000",
                              "the candidates kept a point, from which the nearest are chosen each cycle (1953: 50)"),
      choice<&S::metric>("neighbours.metric", "", "how the nearest are ranked: |dx| + |dy| as in 1953, or true distance",
                         {{"manhattan", Metric::Manhattan}, {"euclidean", Metric::Euclidean}}),
      choice<&S::ties>("neighbours.ties", "",
                       "how equal distances are ordered: max, then max(|dx|, |dy|), dy, toward the mirror axis, index; euclidean, "
                       "then r^2, toward the axis, dy, index; index, scan order",
                       {{"max", TieRule::Max}, {"euclidean", TieRule::Euclidean}, {"index", TieRule::Index}}),
      choice<&S::refresh>("neighbours.refresh", "", "when the candidate lists are made again: never (1953), every refresh_every cycles, "
                                                    "or when a point moved refresh_distance",
                          {{"never", Refresh::Never}, {"every", Refresh::Every}, {"moved", Refresh::Moved}}),
      integer<&S::refresh_every>("neighbours.refresh_every", "cycles", "refresh_every >= 1", "cycles between refreshes (refresh = \"every\")"),
      number<&S::refresh_distance>("neighbours.refresh_distance", L, "refresh_distance > 0",
                                   "the move that triggers a refresh (refresh = \"moved\")"),

      choice<&S::precision>("run.precision", "",
                            "the native reference's arithmetic: double; fixed40, the bit-exact model of the machine's 40-bit words; "
                            "modern, the cell-list mode for large scenes",
                            {{"double", Precision::Double}, {"fixed40", Precision::Fixed40}, {"modern", Precision::Modern}}),
      integer<&S::threads>("run.threads", "threads", "1 <= threads <= 256", "threads for modern mode"),

      number<&S::pressure>("jacobian.pressure", "force units per lattice spacing", "pressure > 0",
                           "P0 of the Jacobian method, P = P0 (J0 / J)^gamma"),
      number<&S::gamma>("jacobian.gamma", "", "1 <= gamma <= 5", "gamma of the Jacobian method's pressure"),

      integer<&S::metropolis, &MS::per_row>("metropolis.per_row", "disks", "2 <= per_row <= 1000", "disks a row of the starting lattice"),
      integer<&S::metropolis, &MS::rows>("metropolis.rows", "rows",
                                         "an even number of rows from 2 to 1000 (the shifted rows must meet across the box)",
                                         "rows of the starting triangular lattice (alternate rows shifted half a spacing)"),
      number<&S::metropolis, &MS::nu>("metropolis.nu", "", "0 <= nu < 8", "the paper's density parameter: d0 = d (1 - 2^(nu - 8)), d = 1 / per_row"),
      number<&S::metropolis, &MS::diameter>("metropolis.diameter", "box lengths", "0 < diameter < 1 / per_row (0: from nu)",
                                            "the disks' diameter d0 itself, instead of nu"),
      number<&S::metropolis, &MS::alpha>("metropolis.alpha", "box lengths", "0 <= alpha < 1/4 of the box (0: d - d0)",
                                         "the largest trial displacement"),
      number<&S::metropolis, &MS::zone_limit>("metropolis.zone_limit", "", "K > 1 with K d0 + alpha < 1/4 of the box",
                                              "K: the zones of equal area run from d0 to K d0"),
      integer<&S::metropolis, &MS::zones>("metropolis.zones", "zones", "1 <= zones <= 4096", "the zones the pair distances are tallied in"),
      seed(),
      integer<&S::metropolis, &MS::print_every>("metropolis.print_every", "cycles", "print_every >= 1",
                                                "cycles between printings (and clearings) of the tallies"),
      with_default(integer<&S::cycles>("metropolis.cycles", "cycles", "0 <= cycles <= 10^7", "the cycles a run takes (each moves every disk once)"),
                   "time.cycles, else 64"),

      record(),
  };
}

}  // namespace

std::string SceneKey::table() const {
  const auto dot = name.find('.');
  return dot == std::string::npos ? std::string() : name.substr(0, dot);
}
std::string SceneKey::leaf() const {
  const auto dot = name.find('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

const std::vector<SceneKey>& scene_keys() {
  static const std::vector<SceneKey> keys = make_keys();
  return keys;
}

const SceneKey* find_scene_key(std::string_view name) {
  for (const SceneKey& k : scene_keys())
    if (k.name == name) return &k;
  return nullptr;
}

std::vector<std::string> scene_tables() {
  std::vector<std::string> out;
  for (const SceneKey& k : scene_keys())
    if (!k.table().empty() && std::find(out.begin(), out.end(), k.table()) == out.end()) out.push_back(k.table());
  return out;
}

std::vector<std::string> scene_table_keys(const std::string& table) {
  std::vector<std::string> out;
  for (const SceneKey& k : scene_keys())
    if (k.table() == table) out.push_back(k.leaf());
  return out;
}

std::string scene_reference() {
  std::string out =
      "# Scenes\n\n"
      "<!-- Generated by `maniac scene --reference > docs/scenes.md` from the scene reader's table of keys (sim/scene_keys.cpp); "
      "a test (SceneKeys.TheDocIsTheTable, tests/sim/scene_keys_test.cpp) fails when this file differs from it. Do not edit by hand. -->\n\n"
      "A scene is a TOML file (`sim/scenes/*.toml`) that gives everything one run needs. Every command that takes `--scene` (a "
      "path, or the name of a file in `sim/scenes`) also takes `--set KEY=VALUE`, any number of times, with the dotted keys "
      "below (`--set time.dt=0.03125 --set walls.bottom=open`; a key whose last part is unique may be given alone: "
      "`--set dt=0.03125`). A value is read as TOML, and a word that is no TOML value as a string (`--set walls.left=reflect`). "
      "An unknown key, a wrong type or an impossible value stops the reader with the file, line and key (or the `--set` that "
      "gave it) and what it expects.\n\n"
      "Lengths are in lattice spacings unless the method is `metropolis`, whose lengths are in box lengths (the box is 1 x 1). "
      "The time unit is the one in which the pair force a / r^alpha and the point's mass give the motion (LA-1557 leaves it "
      "open; `time.dt = 0.0625` is 1/16, a shift on the machine).\n";
  std::string table = "\x01";
  for (const SceneKey& k : scene_keys()) {
    if (k.table() != table) {
      table = k.table();
      out += table.empty() ? "\n## Top level\n\n" : fmt::format("\n## [{}]\n\n", table);
      out += "| key | type | unit | default | values | meaning |\n|---|---|---|---|---|---|\n";
    }
    const std::string def = k.default_note.empty() ? "`" + k.show(Scene{}) + "`" : k.default_note;
    std::string values = k.range;
    if (k.type.rfind("one of", 0) == 0 && values.empty()) values = "as the type says";
    const auto cell = [](std::string s) {  // a table cell: no bare bar
      std::string t;
      for (char c : s) t += c == '|' ? std::string("\\|") : std::string(1, c);
      return t.empty() ? std::string("-") : t;
    };
    out += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k.name, cell(k.type), cell(k.unit), cell(def), cell(values), cell(k.meaning));
  }
  return out;
}

}  // namespace maniac::sim
