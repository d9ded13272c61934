#include "sim/scene_cli.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>

#include "emulator/cli.hpp"
#include "sim/scene.hpp"
#include "sim/scene_keys.hpp"

namespace maniac::sim {

void add_set_option(CLI::App* cmd, std::vector<std::string>& sets) {
  cmd->add_option("--set", sets,
                  "Override a scene key, KEY=VALUE with the dotted keys of docs/scenes.md (repeatable), "
                  "e.g. --set time.dt=0.03125 --set walls.bottom=open")
      ->allow_extra_args(false)  // one KEY=VALUE a --set: the next word is no override
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void add_snapshot_options(CLI::App* cmd, std::string& dir, int& every, int most, const std::string& files) {
  cmd->add_option("--snapshots", dir, files);
  cmd->add_option("--snapshot-every", every, "Cycles between snapshots (default 10)")->check(CLI::Range(1, most));
}

void register_scene_command(CLI::App& app) {
  struct Options {
    std::string scene;
    std::vector<std::string> sets;
    bool reference = false, list = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("scene", "Print the scene reference (docs/scenes.md), the built-in scenes, or a scene's every value");
  cmd->add_option("--scene", o->scene, "Scene file, or the name of one in sim/scenes: print its every key's value");
  add_set_option(cmd, o->sets);
  cmd->add_flag("--reference", o->reference, "Print the reference of every scene key (docs/scenes.md is this text)");
  cmd->add_flag("--list", o->list, "Print the built-in scenes' names");
  cmd->footer("Example: maniac scene --reference > docs/scenes.md\n"
              "Example: maniac scene --scene problem1 --set dt=0.03125 --set walls.bottom=open");
  cmd->callback([o] {
    guarded("scene", [&] {
      if (o->reference + o->list + !o->scene.empty() != 1)
        throw CLI::ValidationError("scene", "give one of --reference, --list or --scene");
      if (o->reference) fmt::print("{}", scene_reference());
      if (o->list) fmt::print("{}\n", fmt::join(builtin_scenes(), "\n"));
      if (o->scene.empty()) return;
      const Scene scene = load_scene(resolve_scene_path(o->scene), o->sets);
      fmt::print("# {}{}\n", scene.file, o->sets.empty() ? "" : fmt::format(" with --set {}", fmt::join(o->sets, " --set ")));
      for (const SceneKey& k : scene_keys()) {
        if (k.table() == "metropolis" && scene.method != Method::Metropolis) continue;
        if (k.table() == "jacobian" && scene.method != Method::Jacobian) continue;
        fmt::print("{} = {}\n", k.name, k.show(scene));
      }
    });
  });
}

}  // namespace maniac::sim
