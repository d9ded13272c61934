#include "sim/accuracy/overrides.hpp"

#include <fmt/format.h>

#include <sstream>
#include <toml++/toml.h>

#include "emulator/files/input_limits.hpp"
#include "emulator/files/atomic_file.hpp"
#include "emulator/files/toml_file.hpp"

namespace maniac::accuracy {

namespace {

void apply(toml::table& root, const std::string& text) {
  const Location where{"--set " + text, 0, 0};
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(where, "no '='", "section.key=value");
  const std::string path = text.substr(0, eq);
  const std::string value = text.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = parse_toml("--set " + text, "v = " + value);
  } catch (const InputError&) {
    throw InputError(where, fmt::format("'{}' is not a TOML value", value), "a number, \"text\", true/false or [list]");
  }
  toml::table* t = &root;
  std::string key = path;
  const auto dot = path.find('.');
  if (dot != std::string::npos) {
    const std::string section = path.substr(0, dot);
    key = path.substr(dot + 1);
    if (key.empty() || key.find('.') != std::string::npos) throw InputError(where, "a key path deeper than section.key", "section.key=value");
    toml::node* s = root.get(section);
    if (s == nullptr) {
      root.insert(section, toml::table{});
      s = root.get(section);
    }
    if (!s->is_table()) throw InputError(where, fmt::format("'{}' is not a section", section), "section.key=value");
    t = s->as_table();
  }
  t->insert_or_assign(key, *parsed.get("v"));
}

}  // namespace

sim::Scene load_scene_with(const std::string& scene, const std::vector<std::string>& overrides) {
  const std::string path = sim::resolve_scene_path(scene);
  if (overrides.empty()) return sim::load_scene(path);
  std::string text;
  try {
    text = read_file(path, kSceneFile);
  } catch (const UnreadableFile& e) {
    throw InputError({path, 0, 0}, e.reason(), "a readable scene file");
  }
  toml::table root = parse_toml(path, text);
  for (const auto& o : overrides) apply(root, o);
  std::ostringstream out;
  out << root;
  sim::Scene s = sim::parse_scene(out.str(), path + " (with overrides)");
  s.file = path;
  return s;
}

}  // namespace maniac::accuracy
