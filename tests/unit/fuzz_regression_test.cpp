// Replays the fuzzing inputs kept in the repository (issue 7): the seed corpora of tests/fuzz/corpus/
// and every input in tests/regression/{scene,mesh}/ — hand-made malformed inputs and any crash the
// fuzzers found. The scene reader must return a scene or throw InputError with a message naming
// the file; the mesh reader must return a mesh or throw a std::exception. A crash or sanitizer
// report fails the test binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "brash/app/errors.h"
#include "brash/app/scene/scene.h"
#include "brash/fem/mesh.h"

namespace {

std::vector<std::filesystem::path> files_in(const std::string& rel) {
  std::vector<std::filesystem::path> out;
  const std::filesystem::path dir = std::filesystem::path(BRASH_SOURCE_DIR) / rel;
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(FuzzRegression, SceneInputsParseOrFailWithAMessage) {
  std::vector<std::filesystem::path> inputs = files_in("tests/fuzz/corpus/scene");
  const auto kept = files_in("tests/regression/scene");
  ASSERT_GE(kept.size(), 5u) << "the hand-made malformed scenes are missing";
  inputs.insert(inputs.end(), kept.begin(), kept.end());
  int refused = 0;
  for (const auto& p : inputs) {
    try {
      (void)brash::app::read_scene_text(text_of(p), "replay.toml", {});
    } catch (const brash::app::InputError& e) {
      ++refused;
      EXPECT_NE(std::string(e.what()).find("replay.toml"), std::string::npos) << p << ": " << e.what();
    }
  }
  EXPECT_GE(refused, int(kept.size())) << "every kept malformed scene is refused";
}

TEST(FuzzRegression, MeshInputsReadOrFailWithAMessage) {
  std::vector<std::filesystem::path> inputs = files_in("tests/fuzz/corpus/mesh");
  const auto kept = files_in("tests/regression/mesh");
  ASSERT_GE(kept.size(), 3u) << "the hand-made malformed meshes are missing";
  inputs.insert(inputs.end(), kept.begin(), kept.end());
  int read = 0;
  for (const auto& p : inputs) {
    try {
      const brash::fem::TriangleMesh m = brash::fem::read_gmsh(p.string());
      ++read;
      EXPECT_FALSE(m.triangles.empty()) << p;
    } catch (const std::exception& e) {
      EXPECT_FALSE(std::string(e.what()).empty()) << p;
    }
  }
  EXPECT_GE(read, 1) << "the seed mesh reads";
}
