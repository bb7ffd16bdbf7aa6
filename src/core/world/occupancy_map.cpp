// Occupancy-map extrusion. The map is first resampled onto the OcTree's voxel columns; 2-D
// summed-area tables then classify any key cube in O(1), so the top-down builder creates coarse
// leaves for solid regions instead of inserting every voxel.
#include "romeo/core/world/occupancy_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <octomap/OcTree.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/world/octree_builder.h"

namespace romeo
{
namespace
{
class ColumnClassifier : public CubeClassifier
{
public:
  ColumnClassifier(const GreyImage& image, const OccupancyMapConfig& config, const KeyBox& box)
    : box_(box), store_free_(config.store_free)
  {
    nx_ = box.max[0] - box.min[0] + 1;
    ny_ = box.max[1] - box.min[1] + 1;
    occ_.assign(static_cast<std::size_t>(nx_ + 1) * (ny_ + 1), 0);
    free_.assign(occ_.size(), 0);
    const double c = std::cos(config.origin.z()), s = std::sin(config.origin.z());
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
      {
        // Column centre in the map frame (rotate back by -yaw about the origin).
        const double x = keyCenter(box.min[0] + i, config.resolution) - config.origin.x();
        const double y = keyCenter(box.min[1] + j, config.resolution) - config.origin.y();
        const double u = c * x + s * y, v = -s * x + c * y;
        const double col = std::floor(u / config.resolution), row_up = std::floor(v / config.resolution);
        CellState state = CellState::Unknown;
        if (col >= 0 && col < image.width && row_up >= 0 && row_up < image.height)
          state = classifyPixel(image.at(static_cast<int>(col), image.height - 1 - static_cast<int>(row_up)), config);
        const std::size_t k = index(i + 1, j + 1);
        occ_[k] = (state == CellState::Occupied) + occ_[index(i, j + 1)] + occ_[index(i + 1, j)] - occ_[index(i, j)];
        free_[k] = (state == CellState::Free) + free_[index(i, j + 1)] + free_[index(i + 1, j)] - free_[index(i, j)];
      }
  }

  CubeClass classify(const KeyCube& cube) override
  {
    // Only the part inside the box matters (the builder keeps the rest unknown).
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::max(cube.min[a], box_.min[a]);
      hi[a] = std::min(cube.min[a] + cube.size - 1, box_.max[a]);
      if (lo[a] > hi[a])
        return CubeClass::Unknown;
    }
    const int i0 = lo[0] - box_.min[0], i1 = hi[0] - box_.min[0] + 1;
    const int j0 = lo[1] - box_.min[1], j1 = hi[1] - box_.min[1] + 1;
    const long area = static_cast<long>(i1 - i0) * (j1 - j0);
    const long occ = rect(occ_, i0, j0, i1, j1);
    const long fre = rect(free_, i0, j0, i1, j1);
    if (occ == area)
      return CubeClass::Occupied;
    if (store_free_ && fre == area)
      return CubeClass::Free;
    if (occ == 0 && (!store_free_ || fre == 0))
      return CubeClass::Unknown;
    return CubeClass::Mixed;
  }

private:
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * (nx_ + 1) + i; }
  long rect(const std::vector<std::uint32_t>& t, int i0, int j0, int i1, int j1) const
  {
    return static_cast<long>(t[index(i1, j1)]) - t[index(i0, j1)] - t[index(i1, j0)] + t[index(i0, j0)];
  }

  KeyBox box_;
  bool store_free_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> occ_, free_;  // summed-area tables over the voxel columns
};
}  // namespace

void OccupancyMapConfig::validate() const
{
  requirePositive("resolution", resolution);
  requireFinite("origin", origin.x());
  requireFinite("origin", origin.y());
  requireFinite("origin", origin.z());
  requireInRange("occupied_thresh", occupied_thresh, 0.0, 1.0);
  requireInRange("free_thresh", free_thresh, 0.0, 1.0);
  if (free_thresh > occupied_thresh)
    throw ConfigError("free_thresh", "must not exceed occupied_thresh");
  requireFinite("z_min", z_min);
  requirePositive("height", height);
}

CellState classifyPixel(std::uint8_t value, const OccupancyMapConfig& config)
{
  const double p = config.negate ? value / 255.0 : (255 - value) / 255.0;
  if (p > config.occupied_thresh)
    return CellState::Occupied;
  if (p < config.free_thresh)
    return CellState::Free;
  return CellState::Unknown;
}

std::unique_ptr<octomap::OcTree> extrudeOccupancyMap(const GreyImage& image, const OccupancyMapConfig& config)
{
  config.validate();
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw ConfigError("image", "is empty or its pixel count does not match width x height");

  // World bounding box of the (possibly yawed) image rectangle.
  const double c = std::cos(config.origin.z()), s = std::sin(config.origin.z());
  const double w = image.width * config.resolution, h = image.height * config.resolution;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (int k = 0; k < 4; ++k)
  {
    const double u = (k & 1) ? w : 0.0, v = (k & 2) ? h : 0.0;
    const Eigen::Vector3d p(config.origin.x() + c * u - s * v, config.origin.y() + s * u + c * v, 0.0);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo.z() = hi.z() = 0.0;
  KeyBox box = keyBoxFromBounds("origin", lo, hi + Eigen::Vector3d::UnitZ() * config.resolution, config.resolution);
  const KeyBox zbox = keyBoxFromBounds("height", Eigen::Vector3d(0.0, 0.0, config.z_min),
                                       Eigen::Vector3d(config.resolution, config.resolution, config.z_min + config.height),
                                       config.resolution);
  box.min[2] = zbox.min[2];
  box.max[2] = zbox.max[2];
  ColumnClassifier classifier(image, config, box);
  return buildOcTreeFromCubes(config.resolution, box, classifier);
}

}  // namespace romeo
