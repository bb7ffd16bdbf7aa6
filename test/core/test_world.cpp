// World loading: every bad file gives a WorldError naming the file and the reason; good .bt and
// .ot files load; the unknown-space policy changes what the caster sees.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/world/world.h"

namespace romeo
{
namespace
{
namespace fs = std::filesystem;

class WorldFileTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    char tmpl[] = "/tmp/romeo_world_test_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string writeBytes(const std::string& name, const std::string& bytes) const
  {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  }

  static std::string readBytes(const std::string& file)
  {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
  }

  // A small tree: a few occupied voxels, one free one, and a pruned 0.8 m cube.
  static octomap::OcTree sampleTree()
  {
    octomap::OcTree tree(0.1);
    tree.updateNode(octomap::point3d(0.05f, 0.05f, 0.05f), true);
    tree.updateNode(octomap::point3d(1.05f, -2.05f, 0.35f), true);
    tree.updateNode(octomap::point3d(-0.55f, 0.15f, 0.05f), false);
    for (int x = 0; x < 8; ++x)
      for (int y = 0; y < 8; ++y)
        for (int z = 0; z < 8; ++z)
          tree.updateNode(octomap::point3d(3.2f + 0.1f * x + 0.05f, 0.05f + 0.1f * y, 0.05f + 0.1f * z), true);
    tree.updateInnerOccupancy();
    tree.prune();
    return tree;
  }

  std::string writeSampleBt(const std::string& name) const
  {
    octomap::OcTree tree = sampleTree();
    EXPECT_TRUE(tree.writeBinary(path(name)));
    return path(name);
  }

  // Expects loadOcTree(file) to throw a WorldError whose message names the file and contains `reason`.
  static void expectWorldError(const std::string& file, const std::string& reason)
  {
    try
    {
      loadOcTree(file);
      ADD_FAILURE() << "no error for " << file;
    }
    catch (const WorldError& e)
    {
      const std::string what = e.what();
      EXPECT_EQ(e.path(), file);
      EXPECT_NE(what.find("world file '" + file + "'"), std::string::npos) << what;
      EXPECT_NE(what.find(reason), std::string::npos) << what;
    }
  }

  fs::path dir_;
};

TEST_F(WorldFileTest, MissingFileNamesFileAndErrno)
{
  expectWorldError(path("nope.bt"), "cannot open (No such file or directory)");
}

TEST_F(WorldFileTest, DirectoryIsRejected)
{
  expectWorldError(dir_.string(), "Is a directory");
}

TEST_F(WorldFileTest, EmptyFileIsRejected)
{
  expectWorldError(writeBytes("empty.bt", ""), "empty file");
}

TEST_F(WorldFileTest, GarbageIsNotAnOctoMapFile)
{
  expectWorldError(writeBytes("garbage.bt", "P5\n2 2\n255\n\x01\x02\x03\x04"), "not an OctoMap file");
  expectWorldError(writeBytes("text.ot", "hello world\n"), "not an OctoMap file");
}

TEST_F(WorldFileTest, OldBinaryFormatIsNamed)
{
  const std::int32_t legacy = 3;
  expectWorldError(writeBytes("old.bt", std::string(reinterpret_cast<const char*>(&legacy), 4) + "rest"),
                   "old-format");
}

TEST_F(WorldFileTest, TruncatedBinaryIsCorrupt)
{
  const std::string good = readBytes(writeSampleBt("good.bt"));
  expectWorldError(writeBytes("cut.bt", good.substr(0, good.size() - 5)), "truncated tree data");
  // Cut inside the header.
  expectWorldError(writeBytes("cut_header.bt", good.substr(0, good.find("res"))), "header");
}

TEST_F(WorldFileTest, TrailingBytesAreCorrupt)
{
  const std::string good = readBytes(writeSampleBt("good.bt"));
  expectWorldError(writeBytes("tail.bt", good + "xyz"), "3 unexpected bytes");
}

TEST_F(WorldFileTest, NodeCountMismatchIsCorrupt)
{
  std::string bytes = readBytes(writeSampleBt("good.bt"));
  const std::size_t at = bytes.find("size ");
  ASSERT_NE(at, std::string::npos);
  const std::size_t eol = bytes.find('\n', at);
  bytes.replace(at, eol - at, "size 7");
  expectWorldError(writeBytes("size.bt", bytes), "header says 7 nodes");
}

TEST_F(WorldFileTest, HeaderWithoutResolutionIsRejected)
{
  expectWorldError(writeBytes("nores.bt", "# Octomap OcTree binary file\nid OcTree\nsize 0\ndata\n"), "'res'");
}

TEST_F(WorldFileTest, ColorOcTreeOtIsWrongType)
{
  octomap::ColorOcTree color(0.1);
  color.updateNode(octomap::point3d(0.05f, 0.05f, 0.05f), true);
  ASSERT_TRUE(color.write(path("color.ot")));
  expectWorldError(path("color.ot"), "is an .ot of type ColorOcTree, expected OcTree");
}

TEST_F(WorldFileTest, BinaryRoundTrip)
{
  const octomap::OcTree original = sampleTree();
  const auto tree = loadOcTree(writeSampleBt("good.bt"));
  ASSERT_TRUE(tree);
  EXPECT_DOUBLE_EQ(tree->getResolution(), 0.1);
  EXPECT_EQ(tree->size(), original.size());
  const octomap::OcTreeNode* n = tree->search(1.05, -2.05, 0.35);
  ASSERT_NE(n, nullptr);
  EXPECT_TRUE(tree->isNodeOccupied(n));
  n = tree->search(-0.55, 0.15, 0.05);
  ASSERT_NE(n, nullptr);
  EXPECT_FALSE(tree->isNodeOccupied(n));
  EXPECT_EQ(tree->search(10.0, 10.0, 10.0), nullptr);
}

TEST_F(WorldFileTest, FullOtRoundTripIgnoresTheFileName)
{
  octomap::OcTree original = sampleTree();
  ASSERT_TRUE(original.write(path("tree.bt")));  // an .ot payload under a .bt name
  const auto tree = loadOcTree(path("tree.bt"));
  EXPECT_EQ(tree->size(), original.size());
  const octomap::OcTreeNode* n = tree->search(3.25, 0.05, 0.05);
  ASSERT_NE(n, nullptr);
  EXPECT_TRUE(tree->isNodeOccupied(n));
}

TEST_F(WorldFileTest, TruncatedOtIsCorrupt)
{
  octomap::OcTree original = sampleTree();
  ASSERT_TRUE(original.write(path("tree.ot")));
  const std::string good = readBytes(path("tree.ot"));
  expectWorldError(writeBytes("cut.ot", good.substr(0, good.size() - 3)), "truncated tree data");
}

TEST_F(WorldFileTest, EmptyTreeLoads)
{
  octomap::OcTree empty(0.05);
  ASSERT_TRUE(empty.writeBinary(path("empty_tree.bt")));
  const auto tree = loadOcTree(path("empty_tree.bt"));
  EXPECT_EQ(tree->size(), 0u);
  EXPECT_DOUBLE_EQ(tree->getResolution(), 0.05);
}

TEST_F(WorldFileTest, WorldConfigNamesTheWorldParameter)
{
  WorldConfig config;
  try
  {
    config.validate();
    ADD_FAILURE() << "empty path accepted";
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "world");
  }
  config.path = path("missing.bt");
  EXPECT_THROW(World world(config), WorldError);
}

TEST_F(WorldFileTest, WorldSharesTreeAndCaster)
{
  WorldConfig config;
  config.path = writeSampleBt("good.bt");
  const World world(config);
  EXPECT_EQ(world.path(), config.path);
  EXPECT_TRUE(world.caster().isOccupied(Eigen::Vector3d(0.05, 0.05, 0.05)));
  const RayHit hit = world.caster().cast(Eigen::Vector3d(0.05, 2.05, 0.05), -Eigen::Vector3d::UnitY(), 10.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.range, 1.95, 1e-9);
}

// --- Unknown-space policy -------------------------------------------------------------------

class UnknownSpaceTest : public ::testing::Test
{
protected:
  // A known free 2 m x 2 m x 1 m room (x, y in [0, 2), z in [0, 1)) with one occupied voxel; the
  // rest of space is unknown.
  void SetUp() override
  {
    for (double x = 0.05; x < 2.0; x += 0.1)
      for (double y = 0.05; y < 2.0; y += 0.1)
        for (double z = 0.05; z < 1.0; z += 0.1)
          tree_.updateNode(octomap::point3d(float(x), float(y), float(z)), false);
    tree_.updateNode(octomap::point3d(1.55f, 1.05f, 0.55f), true);
    tree_.updateNode(octomap::point3d(1.55f, 1.05f, 0.55f), true);
    tree_.prune();
  }
  octomap::OcTree tree_{ 0.1 };
};

TEST_F(UnknownSpaceTest, FreePolicyIgnoresUnknown)
{
  RayCasterConfig config;
  config.unknown_space = UnknownSpace::Free;
  const RayCaster caster(tree_, config);
  // Towards the occupied voxel: hits it.
  RayHit h = caster.cast(Eigen::Vector3d(0.55, 1.05, 0.55), Eigen::Vector3d::UnitX(), 10.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 0.95, 1e-9);
  // Away from it: leaves the known room into unknown space, which is free.
  h = caster.cast(Eigen::Vector3d(0.55, 1.05, 0.55), -Eigen::Vector3d::UnitX(), 10.0);
  EXPECT_FALSE(h.hit);
  EXPECT_FALSE(caster.isOccupied(Eigen::Vector3d(-5.0, 0.0, 0.0)));
}

TEST_F(UnknownSpaceTest, OccupiedPolicyStopsAtUnknown)
{
  RayCasterConfig config;
  config.unknown_space = UnknownSpace::Occupied;
  const RayCaster caster(tree_, config);
  RayHit h = caster.cast(Eigen::Vector3d(0.55, 1.05, 0.55), Eigen::Vector3d::UnitX(), 10.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 0.95, 1e-9);
  // Leaving the room at x = 0: the first unknown voxel (centre x = -0.05) stops the ray.
  h = caster.cast(Eigen::Vector3d(0.55, 1.05, 0.55), -Eigen::Vector3d::UnitX(), 10.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 0.55, 1e-9);
  EXPECT_NEAR(h.voxel_center.x(), -0.05, 1e-9);
  // Up through the ceiling at z = 1.
  h = caster.cast(Eigen::Vector3d(0.55, 0.55, 0.55), Eigen::Vector3d::UnitZ(), 10.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 0.45, 1e-9);
  // But not beyond max range.
  EXPECT_FALSE(caster.cast(Eigen::Vector3d(0.55, 0.55, 0.55), Eigen::Vector3d::UnitZ(), 0.4).hit);
  // Starting in unknown space is starting inside an obstacle.
  h = caster.cast(Eigen::Vector3d(-3.0, 0.5, 0.5), Eigen::Vector3d::UnitX(), 10.0);
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.range, 0.0);
  EXPECT_TRUE(caster.isOccupied(Eigen::Vector3d(-5.0, 0.0, 0.0)));
  EXPECT_FALSE(caster.isOccupied(Eigen::Vector3d(0.55, 0.55, 0.55)));
}

TEST_F(UnknownSpaceTest, PolicyParsingAndValidation)
{
  EXPECT_EQ(parseUnknownSpace("unknown_space", "free"), UnknownSpace::Free);
  EXPECT_EQ(parseUnknownSpace("unknown_space", "occupied"), UnknownSpace::Occupied);
  EXPECT_STREQ(toString(UnknownSpace::Occupied), "occupied");
  try
  {
    parseUnknownSpace("unknown_space", "maybe");
    ADD_FAILURE();
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "unknown_space");
  }
  RayCasterConfig config;
  config.max_grid_mib = -1.0;
  try
  {
    config.validate();
    ADD_FAILURE();
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "max_grid_mib");
  }
}

TEST_F(UnknownSpaceTest, GridLargerThanTheLimitIsRefused)
{
  octomap::OcTree wide(0.1);
  wide.updateNode(octomap::point3d(-100.0f, -100.0f, 0.0f), true);
  wide.updateNode(octomap::point3d(100.0f, 100.0f, 50.0f), true);
  RayCasterConfig config;
  config.max_grid_mib = 1.0;
  try
  {
    RayCaster caster(wide, config);
    ADD_FAILURE() << "grid built despite the limit";
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "max_grid_mib");
  }
  // Sparse storage: two far-apart voxels cost ~12 bytes per empty 16^3 superblock, not 1 bit per voxel
  // (200 m x 200 m x 50 m would be 250 MB dense).
  const RayCaster caster(wide);
  EXPECT_LT(caster.memoryBytes(), 8u * 1024u * 1024u);
  EXPECT_TRUE(caster.isOccupied(Eigen::Vector3d(100.0, 100.0, 50.0)));
  const RayHit h = caster.cast(Eigen::Vector3d(100.05, 90.05, 50.05), Eigen::Vector3d::UnitY(), 20.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 9.95, 1e-9);
}

}  // namespace
}  // namespace romeo
