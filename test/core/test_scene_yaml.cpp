// Scene YAML parsing of the map tools (links romeo's map-input library): errors name the file and
// the key; repeat expands; the committed maps/campus.bt is what maps/campus.yaml builds
// (ROMEO_DEFAULT_WORLD names maps/campus.bt).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <octomap/OcTree.h>

#include "map_input.h"
#include "romeo/core/common/config_check.h"
#include "romeo/core/world/scene.h"

#ifndef ROMEO_DEFAULT_WORLD
#error "ROMEO_DEFAULT_WORLD must name the default world file (maps/campus.bt, next to campus.yaml)"
#endif

namespace romeo
{
namespace
{
namespace fs = std::filesystem;

class SceneYamlTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    char tmpl[] = "/tmp/romeo_scene_yaml_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text) const
  {
    const std::string p = (dir_ / "scene.yaml").string();
    std::ofstream(p) << text;
    return p;
  }

  // Expects loading to fail with an InputError whose message names the file and contains `part`.
  void expectInputError(const std::string& text, const std::string& part) const
  {
    const std::string p = write(text);
    try
    {
      tools::loadSceneYaml(p);
      ADD_FAILURE() << "accepted:\n" << text;
    }
    catch (const tools::InputError& e)
    {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(p + ": ", 0), 0u) << what;
      EXPECT_NE(what.find(part), std::string::npos) << what;
    }
  }

  static constexpr const char* kHead = "resolution: 0.1\nbounds: {min: [-5, -5, -1], max: [5, 5, 3]}\n";
  fs::path dir_;
};

TEST_F(SceneYamlTest, ParsesPrimitivesDefaultsAndRepeat)
{
  const Scene s = tools::loadSceneYaml(write(std::string(kHead) + R"(
ground: {top: 0.0, thickness: 0.4}
boxes:
  - {name: shed, center: [1, 2], size: [2, 3, 2.5], yaw: 0.5}
  - {center: [0, -3], base: 1.0, size: [1, 1, 1], repeat: {count: 3, step: [1.5, 0, 0.5]}}
cylinders:
  - {center: [3, 3], radius: 0.1, height: 4}
walls:
  - {start: [-4, -4], end: [4, -4], thickness: 0.2, height: 1.0}
ramps:
  - {start: [0, 0, 0], end: [3, 0, 1], width: 2, thickness: 0.2}
trees:
  - {position: [-3, 3], trunk_radius: 0.2, trunk_height: 2, crown_radius: 1}
)"));
  EXPECT_DOUBLE_EQ(s.resolution, 0.1);
  EXPECT_EQ(s.bounds_max, Eigen::Vector3d(5, 5, 3));
  EXPECT_TRUE(s.ground.enabled);
  EXPECT_DOUBLE_EQ(s.ground.thickness, 0.4);
  ASSERT_EQ(s.boxes.size(), 4u);
  EXPECT_DOUBLE_EQ(s.boxes[0].yaw, 0.5);
  EXPECT_DOUBLE_EQ(s.boxes[0].base, 0.0);
  EXPECT_EQ(s.boxes[0].label, "boxes[0]");
  EXPECT_EQ(s.boxes[3].center, Eigen::Vector2d(3.0, -3.0));
  EXPECT_DOUBLE_EQ(s.boxes[3].base, 2.0);
  EXPECT_EQ(s.boxes[3].label, "boxes[1]");  // copies keep the index of their entry in the file
  EXPECT_EQ(s.cylinders.size(), 1u);
  EXPECT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.ramps.size(), 1u);
  EXPECT_EQ(s.trees.size(), 1u);
  EXPECT_NO_THROW(s.validate());
}

TEST_F(SceneYamlTest, GroundCanBeSwitchedOff)
{
  EXPECT_FALSE(tools::loadSceneYaml(write(std::string(kHead) + "ground: false\n")).ground.enabled);
}

TEST_F(SceneYamlTest, MissingKeysAreNamed)
{
  expectInputError("bounds: {min: [0, 0, 0], max: [1, 1, 1]}\n", "missing key 'resolution'");
  expectInputError("resolution: 0.1\n", "missing key 'bounds'");
  expectInputError(std::string(kHead) + "boxes:\n  - {center: [0, 0]}\n", "boxes[0]: missing key 'size'");
  expectInputError(std::string(kHead) + "cylinders:\n  - {center: [0, 0], height: 2}\n",
                   "cylinders[0]: missing key 'radius'");
}

TEST_F(SceneYamlTest, UnknownKeysAndWrongShapesAreErrors)
{
  expectInputError(std::string(kHead) + "boxes:\n  - {center: [0, 0], sise: [1, 1, 1]}\n",
                   "boxes[0]: unknown key 'sise'");
  expectInputError(std::string(kHead) + "bixes: []\n", "unknown key 'bixes'");
  expectInputError(std::string(kHead) + "boxes:\n  - {center: [0, 0], size: [1, 1]}\n",
                   "boxes[0].size: expected a list of 3 numbers");
  expectInputError(std::string(kHead) + "walls:\n  - {start: [0, 0], end: [1, 0], thickness: thick, height: 1}\n",
                   "walls[0].thickness: expected a number");
  expectInputError(std::string(kHead) + "boxes: {a: 1}\n", "boxes: expected a list");
  expectInputError(std::string(kHead) + "trees:\n  - {position: [0, 0], trunk_radius: 0.2, trunk_height: 2, "
                                        "crown_radius: 1, repeat: {count: 0, step: [1, 0]}}\n",
                   "trees[0].repeat.count: must be >= 1");
}

TEST_F(SceneYamlTest, NegativeSizesFailValidationWithTheYamlName)
{
  const Scene s = tools::loadSceneYaml(
      write(std::string(kHead) + "boxes:\n  - {center: [0, 0], size: [1, 1, 1]}\n  - {center: [0, 0], size: [1, -2, 1]}\n"));
  try
  {
    s.validate();
    ADD_FAILURE();
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "boxes[1].size");
  }
}

TEST_F(SceneYamlTest, UnreadableAndMalformedFiles)
{
  try
  {
    tools::loadSceneYaml((dir_ / "missing.yaml").string());
    ADD_FAILURE();
  }
  catch (const tools::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("missing.yaml: cannot open (No such file or directory)"), std::string::npos)
        << e.what();
  }
  expectInputError("resolution: [0.1\nbounds: {", "YAML syntax error at line");
}

TEST_F(SceneYamlTest, CommittedCampusMapMatchesItsDescription)
{
  // The description sits next to the world: maps/campus.yaml for maps/campus.bt.
  const std::string bt = ROMEO_DEFAULT_WORLD;
  ASSERT_EQ(bt.substr(bt.size() - 3), ".bt");
  const Scene scene = tools::loadSceneYaml(bt.substr(0, bt.size() - 3) + ".yaml");
  const auto built = buildOcTree(scene);
  std::ostringstream fresh;
  tools::writeBinaryTree(*built, fresh);
  std::ifstream committed_file(bt, std::ios::binary);
  std::ostringstream committed;
  committed << committed_file.rdbuf();
  EXPECT_TRUE(fresh.str() == committed.str())
      << "maps/campus.bt is out of date; rebuild it with: rosrun romeo scene_to_bt maps/campus.yaml maps/campus.bt";
}

}  // namespace
}  // namespace romeo
