// Every key a scene file may hold, in one table: its type, unit, default,
// the values it takes and what it means. The reader (scene.cpp) takes the
// keys it knows, how to read each and the "expected" of its complaints from
// here, `--set` finds its keys here, and docs/scenes.md is printed from here
// (`maniac scene --reference`), so the three cannot disagree.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <toml++/toml.h>
#include <vector>

#include "emulator/files/input_error.hpp"
#include "sim/scene.hpp"

namespace maniac::sim {

// Where a value came from (the file's line, or the --set that gave it).
using NodePlace = std::function<Location(const toml::node&)>;

struct SceneKey {
  std::string name;     // dotted as in the file: "time.dt"; a top-level key has no dot
  std::string type;     // as the reference prints it: "number", "integer", "one of ...", "[x, y]"
  std::string unit;     // "" when it has none
  std::string range;    // the values it takes; the "expected" of the reader's complaint
  std::string meaning;
  std::string default_note;  // the default when no constant (it depends on other keys); else from Scene{}
  // Reads the file's value into the scene (a located InputError for a wrong type).
  std::function<void(const SceneKey&, const toml::node&, Scene&, const NodePlace&)> read;
  // The key's value in a scene, as TOML text.
  std::function<std::string(const Scene&)> show;

  std::string table() const;  // "time"; "" at the top level
  std::string leaf() const;   // "dt"
};

// In the order of the file's tables: the top-level keys, then vessel, walls,
// gas, force, time, neighbours, run, jacobian, metropolis, diagnostics.
const std::vector<SceneKey>& scene_keys();
// By dotted name; null when there is none.
const SceneKey* find_scene_key(std::string_view name);
// The tables a scene file may have, in order.
std::vector<std::string> scene_tables();
// The keys of one table ("" for the top level), in order.
std::vector<std::string> scene_table_keys(const std::string& table);

// docs/scenes.md.
std::string scene_reference();

}  // namespace maniac::sim
