// The caster's yardstick: octomap::OcTree::castRay, asked exactly what romeo::RayCaster is asked.
// Used by the agreement test and by caster_benchmark, so that both compare against the same thing.
// Units: metres, world frame of the tree.
#pragma once

#include <Eigen/Core>
#include <octomap/OcTree.h>

namespace romeo
{
/// One ray in both representations. castRay takes floats and normalises the direction itself, so
/// the double ray is the float-representable origin and exactly the float-normalised direction it
/// traces: both casters follow the same line.
struct ReferenceRay
{
  octomap::point3d origin_f, dir_f;
  Eigen::Vector3d origin, dir;  // dir: unit
};

ReferenceRay makeReferenceRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);

/// Range along the ray to where it enters the axis-aligned voxel of side `resolution` centred at
/// `centre` (slab test, in double); 0 when the origin is inside.
double voxelEntryRange(const ReferenceRay& ray, const Eigen::Vector3d& centre, double resolution);
/// Range along the ray to where it leaves that voxel (slab test, in double): a wrong answer the agreement
/// test shows its range tolerance rejects.
double voxelExitRange(const ReferenceRay& ray, const Eigen::Vector3d& centre, double resolution);

struct ReferenceHit
{
  bool hit = false;         // an occupied voxel entered within max_range
  octomap::OcTreeKey key;   // the voxel castRay stopped in
  double range = INFINITY;  // entry range of that voxel (m); +inf when castRay found nothing
  Eigen::Vector3d end;      // castRay's end point (the voxel's centre on a hit)
};

/// castRay tests voxel centres against its maximum range, RayCaster tests entry points: castRay gets
/// one voxel diagonal more and its answer the same entry-range cut.
ReferenceHit castRayReference(const octomap::OcTree& tree, const ReferenceRay& ray, double max_range);

}  // namespace romeo
