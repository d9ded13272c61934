// The scene reader's table of keys (sim/scene_keys.*): docs/scenes.md is
// its text, its defaults are the reader's, and `--set` reaches every key
// with located complaints.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/home.hpp"
#include "emulator/files/input_error.hpp"
#include "sim/scene.hpp"
#include "sim/scene_keys.hpp"

namespace maniac::sim {
namespace {

std::string error_of(const std::string& text, const std::vector<std::string>& sets) {
  try {
    parse_scene(text, "s.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneKeys, TheDocIsTheTable) {
  // Regenerate with: ./build/maniac scene --reference > docs/scenes.md
  EXPECT_EQ(read_file(home_path("docs/scenes.md")), scene_reference())
      << "docs/scenes.md differs from the scene reader's table: run ./build/maniac scene --reference > docs/scenes.md";
}

TEST(SceneKeys, EveryKeyIsInTheReferenceOnce) {
  const std::string doc = scene_reference();
  for (const SceneKey& k : scene_keys()) {
    const std::string cell = "| `" + k.name + "` |";
    ASSERT_NE(doc.find(cell), std::string::npos) << k.name;
    EXPECT_EQ(doc.find(cell, doc.find(cell) + 1), std::string::npos) << k.name << " twice";
    EXPECT_FALSE(k.meaning.empty()) << k.name;
    EXPECT_FALSE(k.type.empty()) << k.name;
  }
}

TEST(SceneKeys, DefaultsAreWhatAnEmptySceneReads) {
  const Scene empty = parse_scene("", "empty.toml");
  const Scene fresh;
  for (const SceneKey& k : scene_keys()) {
    if (k.default_note.empty()) {
      EXPECT_EQ(k.show(empty), k.show(fresh)) << k.name;
    }
  }
  EXPECT_EQ(empty.name, "empty");  // the noted defaults
  EXPECT_EQ(empty.prominence_centre, empty.axis());
}

TEST(SceneKeys, TheReaderKnowsEveryKeyOfTheTable) {
  // Each key set to its default (from the table's own show) reads back as the same value.
  for (const SceneKey& k : scene_keys()) {
    if (k.name == "metropolis.seed" || k.table() == "metropolis") continue;  // below, in a Metropolis scene
    const Scene s = parse_scene("", "k.toml", {k.name + "=" + k.show(Scene{})});
    EXPECT_EQ(k.show(s), k.show(Scene{})) << k.name;
  }
  for (const SceneKey& k : scene_keys()) {
    if (k.table() != "metropolis") continue;
    const Scene base = parse_scene("method = \"metropolis\"\n", "m.toml");
    const Scene s = parse_scene("method = \"metropolis\"\n", "m.toml", {k.name + "=" + k.show(base)});
    EXPECT_EQ(k.show(s), k.show(base)) << k.name;
  }
}

TEST(SceneKeys, SetChangesTheSceneAsTheFileWould) {
  const std::string text = read_file(home_path("sim/scenes/problem1.toml"));
  const Scene s = parse_scene(text, "problem1.toml", {"time.dt=0.03125", "walls.bottom=open", "force.gravity=[0, -0.5]", "integrator=euler"});
  EXPECT_EQ(s.dt, 0.03125);
  EXPECT_EQ(s.walls.bottom, WallModel::Open);
  EXPECT_EQ(s.gravity_y, -0.5);
  EXPECT_EQ(s.integrator, Integrator::Euler);  // a unique last part stands for its key
  EXPECT_EQ(s.walls.top, WallModel::Mirror);  // the file's own values stay
  // A quoted string is a string too, and the last --set of a key wins.
  EXPECT_EQ(parse_scene(text, "p.toml", {"walls.left=\"open\"", "walls.left=reflect"}).walls.left, WallModel::Reflect);
}

TEST(SceneKeys, BadSetsAreLocatedAndSayWhatIsExpected) {
  EXPECT_EQ(error_of("", {"walls.kind=reflect"}),
            "--set walls.kind=reflect: error: unknown scene key 'walls.kind' (expected one of walls.left, walls.right, walls.bottom, "
            "walls.top, walls.neighbours (docs/scenes.md lists every key))");
  EXPECT_EQ(error_of("", {"walls.left=reflecting"}),
            "--set walls.left=reflecting: error: bad value for 'walls.left' (expected one of \"mirror\", \"reflect\", \"open\", \"periodic\")");
  EXPECT_EQ(error_of("", {"time.dt=fast"}), "--set time.dt=fast: error: 'time.dt' is not a number (expected a number)");
  EXPECT_EQ(error_of("", {"time.dt=2"}), "--set time.dt=2: error: impossible value for 'time.dt' (expected 0 < dt <= 1)");
  EXPECT_EQ(error_of("", {"dt"}), "--set dt: error: no KEY=VALUE (expected a scene key, '=' and a value, such as time.dt=0.03125)");
  EXPECT_EQ(error_of("", {"top=3"}), "--set top=3: error: 'top' is the last part of more than one scene key (expected the whole key: "
                                     "vessel.top or walls.top or gas.top)");
  EXPECT_NE(error_of("", {"gas.shift=[[0, 1]]"}).find("--set gas.shift=[[0, 1]]: error: a 'gas.shift' entry"), std::string::npos);
  // A file's own mistake still names its line.
  EXPECT_EQ(error_of("[time]\ndt = -1\n", {"walls.left=open"}), "s.toml:2:6: error: impossible value for 'time.dt' (expected 0 < dt <= 1)");
}

TEST(SceneKeys, TheTextWithSetsReadsAsTheSameScene) {
  const std::string text = read_file(home_path("sim/scenes/problem1.toml"));
  const std::vector<std::string> sets = {"time.dt=0.03125", "walls.bottom=open", "gas.velocity=[0.25, 0]"};
  const Scene direct = parse_scene(text, "problem1.toml", sets);
  const Scene again = parse_scene(scene_text_with_sets(text, "problem1.toml", sets), "problem1.toml");
  for (const SceneKey& k : scene_keys()) EXPECT_EQ(k.show(again), k.show(direct)) << k.name;
  EXPECT_EQ(scene_text_with_sets(text, "problem1.toml", {}), text);
}

TEST(SceneKeys, AMissingSceneListsTheBuiltInOnes) {
  try {
    load_scene(resolve_scene_path("problem3"));
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("problem3: error: no such scene file, nor a built-in scene of that name (expected a scene file, or one of the "
                     "built-in scenes jacobian, metropolis, modern, problem1, problem2"),
              std::string::npos)
        << m;
  }
}

}  // namespace
}  // namespace maniac::sim
