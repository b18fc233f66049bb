// The scene schema against the reader (apps/src/scene/schema.cpp, docs/scenes.md): every default
// the schema states is the value the reader resolves, every key of the example scenes is in it,
// and a misspelt key is named before a missing one of the same table.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include <variant>

#include "brash/app/errors.h"
#include "brash/app/scene/scene.h"
#include "brash/app/scene/schema.h"
#include "brash_test_support.h"

using namespace brash;

namespace {

// A scene with every table present and no key of those tables given (beyond the required ones), so
// the reader fills each in from its default.
const char* kScene = R"(
[run]
duration = 0.01
[output]
[materials.ice]
density = 910.0
youngs_modulus = 1.0e9
poisson_ratio = 0.33
restitution = 0.3
friction = 0.2
[contact]
[water]
[[ice]]
kind = "level"
material = "ice"
region = { x = [0.0, 1.0], y = [0.0, 1.0] }
thickness = 0.2
[structure]
material = "ice"
thickness = 0.01
cylinder = { diameter = 0.5, height = 1.0, base_z = -0.5, elements = 200 }
)";

// The resolved value of `key` in the resolved table at dotted `path`.
const toml::node* resolved(const toml::table& root, const std::string& path, const std::string& key) {
  const toml::table* t = &root;
  std::size_t start = 0;
  while (start < path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot - start);
    const toml::node* n = t->get(part);
    if (n && n->is_array()) n = n->as_array()->get(0);
    if (!n || !n->is_table()) return nullptr;
    t = n->as_table();
    start = dot == std::string::npos ? path.size() : dot + 1;
  }
  return t->get(key);
}

}  // namespace

TEST(SceneSchema, EveryStatedDefaultIsTheResolvedValue) {
  const auto dir = test::fresh_dir("scene_schema_defaults");
  const app::Scene s = app::read_scene(test::write_file(dir / "scene.toml", kScene), {});
  const toml::table root = toml::parse(s.resolved_toml);
  int checked = 0;
  const std::pair<const char*, const char*> tables[] = {
      {"run", "run"},     {"output", "output"},         {"contact", "contact"},
      {"water", "water"}, {"structure", "structure"},   {"structure.waterline", "structure.waterline"},
      {"ice.N", "ice"},   {"ice.N.bonds", "ice.bonds"}, {"materials.NAME", "materials.ice"}};
  for (const auto& [section, path] : tables) {
    const app::schema::Section& sec = app::schema::section(section);
    for (const app::schema::Key& k : sec.keys) {
      const toml::node* n = resolved(root, path, k.name);
      if (!n && !k.applies.empty()) continue;  // not read where it does not apply (law = linear)
      if (std::holds_alternative<double>(k.def)) {
        ASSERT_NE(n, nullptr) << path << "." << k.name;
        EXPECT_EQ(n->value<double>().value_or(-1e300), std::get<double>(k.def)) << path << "." << k.name;
        ++checked;
      } else if (std::holds_alternative<std::int64_t>(k.def)) {
        ASSERT_NE(n, nullptr) << path << "." << k.name;
        EXPECT_EQ(n->value<std::int64_t>().value_or(-1), std::get<std::int64_t>(k.def))
            << path << "." << k.name;
        ++checked;
      } else if (std::holds_alternative<bool>(k.def)) {
        ASSERT_NE(n, nullptr) << path << "." << k.name;
        EXPECT_EQ(n->value<bool>(), std::optional<bool>(std::get<bool>(k.def))) << path << "." << k.name;
        ++checked;
      } else if (std::holds_alternative<std::string>(k.def)) {
        ASSERT_NE(n, nullptr) << path << "." << k.name;
        EXPECT_EQ(n->value<std::string>().value_or("?"), std::get<std::string>(k.def))
            << path << "." << k.name;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 43);  // every stated default of these tables
}

TEST(SceneSchema, EveryExampleSceneReadsAgainstIt) {
  // A key the reader reads but the schema lacks is a programming error (std::logic_error).
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::scenes_dir())) {
    if (e.path().extension() != ".toml") continue;
    EXPECT_NO_THROW((void)app::read_scene(e.path(), {})) << e.path();
    ++scenes;
  }
  EXPECT_GE(scenes, 10);
}

TEST(SceneSchema, AMisspeltKeyIsNamedBeforeAMissingOne) {
  // `restitusion` for `restitution`: the message names what the user wrote and suggests the key,
  // rather than reporting restitution as missing.
  std::string text = kScene;
  text.replace(text.find("restitution = 0.3"), 17, "restitusion = 0.5");
  const auto dir = test::fresh_dir("scene_schema_misspelt");
  try {
    (void)app::read_scene(test::write_file(dir / "scene.toml", text), {});
    FAIL() << "no error";
  } catch (const app::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("materials.ice.restitusion: unknown key"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean materials.ice.restitution"), std::string::npos) << m;
    EXPECT_NE(m.find("scene.toml:9: "), std::string::npos) << m;  // the line the user wrote it on
  }
}

TEST(SceneSchema, KeysThatDoNotApplyAreListedWithTheReason) {
  std::string text = kScene;
  text.replace(text.find("thickness = 0.2"), 15, "thickness = 0.2\nconcentration = 0.5");
  text.replace(text.find("thickness = 0.01"), 16, "thickness = 0.01\nsubsteps = 3");
  const auto dir = test::fresh_dir("scene_schema_unused");
  const app::Scene s = app::read_scene(test::write_file(dir / "scene.toml", text), {});
  auto listed = [&](const std::string& k) {
    return std::find(s.unused_keys.begin(), s.unused_keys.end(), k) != s.unused_keys.end();
  };
  EXPECT_TRUE(listed("ice.0.concentration (kind = \"level\")"));
  EXPECT_TRUE(listed("structure.substeps (model = \"rigid\")"));
}

// The three pages together list every key, each section's heading on exactly one page.
TEST(SceneSchema, ThePagesListEveryKey) {
  const std::string pages[] = {app::schema::markdown("scenes"), app::schema::markdown("ice"),
                               app::schema::markdown("structure")};
  int keys = 0;
  for (const app::schema::Section& s : app::schema::sections()) {
    int holding = 0;
    for (const std::string& page : pages) holding += page.find("\n## " + s.title + "\n") != std::string::npos;
    EXPECT_EQ(holding, 1) << s.path;
    for (const app::schema::Key& k : s.keys) {
      bool found = false;
      for (const std::string& page : pages)
        found = found || page.find("| `" + k.name + "` |") != std::string::npos;
      EXPECT_TRUE(found) << s.path << "." << k.name;
      ++keys;
    }
  }
  EXPECT_GT(keys, 100);
}
