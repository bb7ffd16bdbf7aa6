// The caster against octomap::OcTree::castRay in the default world: on every ray the same voxel as castRay
// (100 %; on diagonals through voxel corners, the same voxel or an exact tie) and the range the entry
// range of that voxel to 1 nm, a tolerance that an exit range or a centre distance fails. The world file
// comes from the compile definition ROMEO_DEFAULT_WORLD (maps/campus.bt).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include <octomap/OcTree.h>

#include "romeo/core/castray_reference.h"
#include "romeo/core/random.h"
#include "romeo/core/ray_caster.h"
#include "romeo/core/world.h"

#ifndef ROMEO_DEFAULT_WORLD
#error "ROMEO_DEFAULT_WORLD must name the default world file (maps/campus.bt)"
#endif

namespace romeo
{
namespace
{
Eigen::Vector3d randomUnit(Rng& rng)
{
  Eigen::Vector3d v;
  do
    v = Eigen::Vector3d(standardNormal(rng), standardNormal(rng), standardNormal(rng));
  while (v.norm() < 1e-3);
  return v.normalized();
}

class CampusAgreementTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    tree_ = loadOcTree(ROMEO_DEFAULT_WORLD);
    caster_ = std::make_unique<RayCaster>(*tree_);
    tree_->getMetricMin(lo_.x(), lo_.y(), lo_.z());
    tree_->getMetricMax(hi_.x(), hi_.y(), hi_.z());
  }

  bool freeAt(const Eigen::Vector3d& p) const
  {
    const octomap::OcTreeNode* n = tree_->search(p.x(), p.y(), p.z());
    return !caster_->isOccupied(p) && !(n && tree_->isNodeOccupied(n));
  }

  Eigen::Vector3d randomFreePoint(Rng& rng, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const
  {
    for (;;)
    {
      const Eigen::Vector3d p(lo.x() + (hi.x() - lo.x()) * uniform01(rng), lo.y() + (hi.y() - lo.y()) * uniform01(rng),
                              lo.z() + (hi.z() - lo.z()) * uniform01(rng));
      if (freeAt(p))
        return p;
    }
  }

  // Range tolerance. Both casters' ranges are the same boundary crossing computed in double (worst seen
  // 6e-13 m); a caster that answered the voxel's exit range or the distance to its centre (castRay's end
  // point) would be off by up to a voxel diagonal, and by more than this on almost every ray: the
  // negative controls below count on how many.
  static constexpr double kRangeTol = 1e-9;

  Eigen::Vector3d centreOf(const octomap::OcTreeKey& k) const
  {
    return Eigen::Vector3d(tree_->keyToCoord(k[0]), tree_->keyToCoord(k[1]), tree_->keyToCoord(k[2]));
  }

  // Casts every ray both ways. Every ray must hit the same voxel as castRay (or both miss), its range
  // the entry range of castRay's voxel, computed independently of either caster (slab test,
  // voxelEntryRange), to kRangeTol. With `ties` (rays along voxel edges), the two may differ where the
  // nearer stop is a voxel the ray only touches at an edge or corner (see below).
  void expectAgreement(const std::vector<ReferenceRay>& rays, double max_range, bool ties = false) const
  {
    const double res = tree_->getResolution();
    std::size_t same = 0, tied = 0, hits = 0, shown = 0, exit_fails = 0, centre_fails = 0, compared = 0;
    double worst_entry = 0.0, least_exit = INFINITY, least_centre = INFINITY;
    for (const ReferenceRay& r : rays)
    {
      const ReferenceHit ref = castRayReference(*tree_, r, max_range);
      const RayHit ours = caster_->cast(r.origin, r.dir, max_range);
      hits += ref.hit;
      if (ours.hit == ref.hit && (!ours.hit || ours.key == ref.key))
      {
        ++same;
        if (!ours.hit)
          continue;
        const Eigen::Vector3d c = centreOf(ref.key);
        const double entry = ref.range;  // voxelEntryRange of castRay's voxel
        worst_entry = std::max(worst_entry, std::abs(ours.range - entry));
        EXPECT_DOUBLE_EQ(caster_->castRange(r.origin, r.dir, max_range), ours.range);
        // Negative controls: how far the two wrong answers would be from the entry range.
        const double exit_err = std::abs(voxelExitRange(r, c, res) - entry);
        const double centre_err = std::abs((c - r.origin).norm() - entry);
        least_exit = std::min(least_exit, exit_err);
        least_centre = std::min(least_centre, centre_err);
        exit_fails += exit_err > kRangeTol;
        centre_fails += centre_err > kRangeTol;
        ++compared;
        continue;
      }
      // At a voxel edge or corner the ray only touches the voxels beside its path (a chord of zero
      // length); castRay counts such a touch or not by rounding noise, and either answer is right. So on
      // degenerate rays a disagreement is a tie when the nearer of the two stops is such a touch.
      if (ties && (ours.hit || ref.hit))
      {
        auto chord = [&](const octomap::OcTreeKey& k) {
          return voxelExitRange(r, centreOf(k), res) - voxelEntryRange(r, centreOf(k), res);
        };
        const bool ours_nearer = ours.hit && (!ref.hit || ours.range <= ref.range + kRangeTol);
        const bool ref_nearer = ref.hit && (!ours.hit || ref.range <= ours.range + kRangeTol);
        const bool grazed = (ours_nearer && chord(ours.key) <= kRangeTol) || (ref_nearer && chord(ref.key) <= kRangeTol);
        if (grazed && (!ours.hit || caster_->isOccupied(ours.key)))
        {
          ++tied;
          continue;
        }
      }
      if (++shown <= 3)
        std::printf("  differs: origin (%.9g, %.9g, %.9g) dir (%.9g, %.9g, %.9g): castRay %s (%d %d %d) %.12g m, "
                    "ours %s (%d %d %d) %.12g m\n",
                    r.origin.x(), r.origin.y(), r.origin.z(), r.dir.x(), r.dir.y(), r.dir.z(), ref.hit ? "hit" : "miss",
                    ref.key[0], ref.key[1], ref.key[2], ref.range, ours.hit ? "hit" : "miss", ours.key[0], ours.key[1],
                    ours.key[2], ours.range);
    }
    const double fraction = static_cast<double>(same) / rays.size();
    RecordProperty("same_voxel_fraction", std::to_string(fraction));
    std::printf("  %zu rays, %zu castRay hits: same voxel on %.3f%% (%zu ties at a touched edge); max |range - entry of castRay's "
                "voxel| %.3g m; answering the exit range would be off by > %.0e m on %.3f%% of the hits, the centre "
                "distance on %.3f%%\n",
                rays.size(), hits, 100.0 * fraction, tied, worst_entry, kRangeTol, 100.0 * exit_fails / compared,
                100.0 * centre_fails / compared);
    EXPECT_EQ(same + tied, rays.size()) << "rays that stop in another voxel than castRay's (and not at a touch)";
    EXPECT_GT(hits, rays.size() / 10) << "too few hits for a meaningful comparison";
    EXPECT_LE(worst_entry, kRangeTol);
    // The tolerance rejects the wrong answers: each would be off on (nearly) every hit (all of them on
    // random rays; on corner diagonals castRay itself stops in touched voxels, whose exit is their entry).
    EXPECT_GE(exit_fails, 0.9 * compared) << "closest exit range " << least_exit << " m";
    EXPECT_GE(centre_fails, 0.9 * compared) << "closest centre distance " << least_centre << " m";
  }

  std::shared_ptr<const octomap::OcTree> tree_;
  std::unique_ptr<RayCaster> caster_;
  Eigen::Vector3d lo_, hi_;
};

TEST_F(CampusAgreementTest, RandomRaysHitTheSameVoxelAsCastRay)
{
  Rng rng(20240601);
  std::vector<ReferenceRay> rays;
  rays.reserve(100000);
  while (rays.size() < 100000)
  {
    const Eigen::Vector3d o = randomFreePoint(rng, lo_, hi_);
    for (int k = 0; k < 10; ++k)
      rays.push_back(makeReferenceRay(o, randomUnit(rng)));
  }
  expectAgreement(rays, 30.0);
}

TEST_F(CampusAgreementTest, PlanarScansHitTheSameVoxelAsCastRay)
{
  Rng rng(7);
  std::vector<ReferenceRay> rays;
  const Eigen::Vector3d lo(lo_.x(), lo_.y(), 0.3), hi(hi_.x(), hi_.y(), 0.6);
  for (int pose = 0; pose < 100; ++pose)
  {
    const Eigen::Vector3d o = randomFreePoint(rng, lo, hi);
    const double yaw = 2.0 * M_PI * uniform01(rng);
    for (int b = 0; b < 361; ++b)
    {
      const double a = yaw + (b - 180) * 0.5 * M_PI / 180.0;
      rays.push_back(makeReferenceRay(o, Eigen::Vector3d(std::cos(a), std::sin(a), 0.0)));
    }
  }
  expectAgreement(rays, 30.0);
}

TEST_F(CampusAgreementTest, LongRaysAndRaysFromOutsideTheMap)
{
  Rng rng(99);
  std::vector<ReferenceRay> rays;
  const Eigen::Vector3d margin(15.0, 15.0, 5.0);
  while (rays.size() < 20000)
  {
    // Origins in a box around the map; about half lie outside it. Aim near the map's middle.
    const Eigen::Vector3d o = randomFreePoint(rng, lo_ - margin, hi_ + margin);
    const Eigen::Vector3d target(20.0 * standardNormal(rng), 20.0 * standardNormal(rng), 3.0 * uniform01(rng));
    if ((target - o).norm() > 1.0)
      rays.push_back(makeReferenceRay(o, (target - o).normalized()));
  }
  expectAgreement(rays, 100.0);
}

TEST_F(CampusAgreementTest, AxisAlignedRays)
{
  Rng rng(5);
  std::vector<ReferenceRay> rays;
  const std::vector<Eigen::Vector3d> dirs = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 },
                                              { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  while (rays.size() < 6000)
  {
    Eigen::Vector3d o = randomFreePoint(rng, lo_, Eigen::Vector3d(hi_.x(), hi_.y(), 3.0));
    if (rays.size() % 12 == 0)  // every other origin on a voxel centre
      o = (o / 0.1).array().floor().matrix() * 0.1 + Eigen::Vector3d::Constant(0.05);
    if (freeAt(o))
      for (const Eigen::Vector3d& d : dirs)
        rays.push_back(makeReferenceRay(o, d));
  }
  expectAgreement(rays, 30.0);
}

// Diagonals from voxel centres pass exactly through voxel edges and corners. At 0.1 m (not a
// binary fraction) castRay's competing tMax values then differ only by rounding noise (~1e-15 m),
// which decides its choice; any caster that does not replay castRay's exact float sums breaks
// some of these ties the other way (either neighbour is a correct answer). The tie convention
// itself is checked on a binary-exact grid in test_ray_caster_edges.cpp.
TEST_F(CampusAgreementTest, DiagonalRaysThroughVoxelCorners)
{
  Rng rng(6);
  std::vector<ReferenceRay> rays;
  const std::vector<Eigen::Vector3d> dirs = { { 1, 1, 0 }, { -1, 1, 0 }, { 1, -1, 1 }, { 1, 1, -1 }, { 0, 1, -1 },
                                              { -1, -1, -1 } };
  while (rays.size() < 6000)
  {
    Eigen::Vector3d o = randomFreePoint(rng, lo_, Eigen::Vector3d(hi_.x(), hi_.y(), 3.0));
    o = (o / 0.1).array().floor().matrix() * 0.1 + Eigen::Vector3d::Constant(0.05);
    if (freeAt(o))
      for (const Eigen::Vector3d& d : dirs)
        rays.push_back(makeReferenceRay(o, d.normalized()));
  }
  expectAgreement(rays, 30.0, true);
}

// Landmarks of the default world that other tests (laser, sonar) rely on; see maps/campus.yaml.
TEST_F(CampusAgreementTest, DefaultWorldLandmarks)
{
  // The library's facade: near face at y = 20.0 m for x in [-10, 10], at least 3 m high.
  for (const Eigen::Vector3d& o : { Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d(-9.5, 5.0, 0.45),
                                    Eigen::Vector3d(9.5, 18.0, 0.6), Eigen::Vector3d(0.0, 1.2, 2.9),
                                    Eigen::Vector3d(0.0, 0.0, 0.3) })
  {
    const RayHit h = caster_->cast(o, Eigen::Vector3d::UnitY(), 30.0);
    ASSERT_TRUE(h.hit) << o.transpose();
    EXPECT_NEAR(h.range, 20.0 - o.y(), 1e-9) << o.transpose();
  }
  // Ground top at z = 0.
  const RayHit down = caster_->cast(Eigen::Vector3d(0.0, 0.0, 0.5), -Eigen::Vector3d::UnitZ(), 10.0);
  ASSERT_TRUE(down.hit);
  EXPECT_NEAR(down.range, 0.5, 1e-9);
  // The start area and the way to the facade are clear above the ground.
  std::size_t blocked = 0;
  for (double x = -3.45; x < 3.5; x += 0.1)
    for (double y = -6.95; y < 20.0; y += 0.1)
      for (double z = 0.05; z < 6.0; z += 0.1)
        blocked += caster_->isOccupied(Eigen::Vector3d(x, y, z));
  EXPECT_EQ(blocked, 0u);
  // The footbridge: a car (2 m) passes under it, a 5 m truck does not.
  EXPECT_FALSE(caster_->cast(Eigen::Vector3d(0.0, -25.0, 1.0), -Eigen::Vector3d::UnitY(), 10.0).hit);
  const RayHit bridge = caster_->cast(Eigen::Vector3d(0.0, -25.0, 4.8), -Eigen::Vector3d::UnitY(), 10.0);
  ASSERT_TRUE(bridge.hit);
  EXPECT_NEAR(bridge.range, 2.0, 1e-9);
  const RayHit underside = caster_->cast(Eigen::Vector3d(0.0, -28.5, 1.0), Eigen::Vector3d::UnitZ(), 10.0);
  ASSERT_TRUE(underside.hit);
  EXPECT_NEAR(underside.range, 3.5, 1e-9);
}

}  // namespace
}  // namespace romeo
