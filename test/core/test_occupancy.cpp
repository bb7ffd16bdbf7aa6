// Occupancy-map extrusion: map_server thresholds and negate, origin and yaw, height, validation.
#include <gtest/gtest.h>

#include <cmath>

#include <octomap/OcTree.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/world/occupancy_map.h"

namespace romeo
{
namespace
{
class OccupancyMapTest : public ::testing::Test
{
protected:
  // A 4 x 3 image (row 0 at the top): black = occupied, white = free, mid grey = unknown.
  //   row 0:   0 255 255 128
  //   row 1: 255 255 255 255
  //   row 2: 255 255   0   0
  void SetUp() override
  {
    image_.width = 4;
    image_.height = 3;
    image_.pixels = { 0, 255, 255, 128, 255, 255, 255, 255, 255, 255, 0, 0 };
    config_.resolution = 0.5;
    config_.origin = Eigen::Vector3d(-1.0, 2.0, 0.0);
    config_.height = 1.0;
  }

  static bool occupied(const octomap::OcTree& tree, double x, double y, double z)
  {
    const octomap::OcTreeNode* n = tree.search(x, y, z);
    return n && tree.isNodeOccupied(n);
  }
  static bool known(const octomap::OcTree& tree, double x, double y, double z)
  {
    return tree.search(x, y, z) != nullptr;
  }

  void expectBad(const std::string& param) const
  {
    try
    {
      extrudeOccupancyMap(image_, config_);
      ADD_FAILURE() << "accepted, expected an error for " << param;
    }
    catch (const ConfigError& e)
    {
      EXPECT_EQ(e.param(), param) << e.what();
    }
  }

  GreyImage image_;
  OccupancyMapConfig config_;
};

TEST_F(OccupancyMapTest, PixelClassificationFollowsMapServer)
{
  OccupancyMapConfig c;  // occupied_thresh 0.65, free_thresh 0.196
  EXPECT_EQ(classifyPixel(0, c), CellState::Occupied);
  EXPECT_EQ(classifyPixel(255, c), CellState::Free);
  EXPECT_EQ(classifyPixel(205, c), CellState::Unknown);  // map_saver's unknown grey
  EXPECT_EQ(classifyPixel(89, c), CellState::Occupied);   // p = 0.651
  EXPECT_EQ(classifyPixel(90, c), CellState::Unknown);    // p = 0.647
  EXPECT_EQ(classifyPixel(206, c), CellState::Free);      // p = 0.192
  c.negate = true;
  EXPECT_EQ(classifyPixel(255, c), CellState::Occupied);
  EXPECT_EQ(classifyPixel(0, c), CellState::Free);
}

TEST_F(OccupancyMapTest, OccupiedCellsAreExtrudedAtTheRightPlace)
{
  const auto tree = extrudeOccupancyMap(image_, config_);
  ASSERT_DOUBLE_EQ(tree->getResolution(), 0.5);
  // Image row 2 is the bottom row: y in [2.0, 2.5); its columns 2 and 3: x in [0.0, 1.0).
  EXPECT_TRUE(occupied(*tree, 0.25, 2.25, 0.25));
  EXPECT_TRUE(occupied(*tree, 0.75, 2.25, 0.75));
  // Image row 0, column 0: x in [-1.0, -0.5), y in [3.0, 3.5).
  EXPECT_TRUE(occupied(*tree, -0.75, 3.25, 0.25));
  // Free and unknown cells store nothing by default.
  EXPECT_FALSE(known(*tree, -0.25, 2.25, 0.25));
  EXPECT_FALSE(known(*tree, 0.75, 3.25, 0.25));
  // Height: voxel centres in [0, 1] -> two layers of 0.5 m.
  EXPECT_FALSE(known(*tree, 0.25, 2.25, -0.25));
  EXPECT_FALSE(known(*tree, 0.25, 2.25, 1.25));
  std::size_t voxels = 0;
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it)
    voxels += static_cast<std::size_t>(std::lround(std::pow(it.getSize() / 0.5, 3)));
  EXPECT_EQ(voxels, 3u * 2u);
}

TEST_F(OccupancyMapTest, NegateAndStoreFree)
{
  config_.negate = true;
  config_.store_free = true;
  const auto tree = extrudeOccupancyMap(image_, config_);
  // White is now occupied, black free; the grey cell stays unknown.
  EXPECT_TRUE(occupied(*tree, -0.25, 2.25, 0.25));
  EXPECT_TRUE(known(*tree, 0.25, 2.25, 0.25));
  EXPECT_FALSE(occupied(*tree, 0.25, 2.25, 0.25));
  EXPECT_FALSE(known(*tree, 0.75, 3.25, 0.25));
}

TEST_F(OccupancyMapTest, YawRotatesTheMapAboutItsOrigin)
{
  config_.origin = Eigen::Vector3d(0.0, 0.0, M_PI / 2.0);
  const auto tree = extrudeOccupancyMap(image_, config_);
  // Map frame (u, v) -> world (-v, u). Bottom-row occupied cells at u in [1.0, 2.0), v in [0, 0.5)
  // land at x in [-0.5, 0), y in [1.0, 2.0).
  EXPECT_TRUE(occupied(*tree, -0.25, 1.25, 0.25));
  EXPECT_TRUE(occupied(*tree, -0.25, 1.75, 0.25));
  EXPECT_FALSE(known(*tree, 0.25, 1.25, 0.25));
  // Top-left cell (u in [0, 0.5), v in [1.0, 1.5)) -> x in [-1.5, -1.0), y in [0, 0.5).
  EXPECT_TRUE(occupied(*tree, -1.25, 0.25, 0.25));
}

TEST_F(OccupancyMapTest, ZMinShiftsTheColumns)
{
  config_.z_min = 1.0;
  config_.height = 0.5;
  const auto tree = extrudeOccupancyMap(image_, config_);
  EXPECT_TRUE(occupied(*tree, 0.25, 2.25, 1.25));
  EXPECT_FALSE(known(*tree, 0.25, 2.25, 0.75));
}

TEST_F(OccupancyMapTest, BadConfigsAreNamed)
{
  config_.resolution = -0.05;
  expectBad("resolution");
  config_.resolution = 0.5;
  config_.occupied_thresh = 1.5;
  expectBad("occupied_thresh");
  config_.occupied_thresh = 0.65;
  config_.free_thresh = 0.7;
  expectBad("free_thresh");
  config_.free_thresh = 0.196;
  config_.height = 0.0;
  expectBad("height");
  config_.height = 1.0;
  config_.origin.x() = std::nan("");
  expectBad("origin");
  config_.origin.x() = 0.0;
  image_.pixels.pop_back();
  expectBad("image");
}

}  // namespace
}  // namespace romeo
