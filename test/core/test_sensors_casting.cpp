// Laser, sonar and the casting scene against small worlds built from scenes, with known geometry.
#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "romeo/core/cast_scene.h"
#include "romeo/core/config_check.h"
#include "romeo/core/laser_scanner.h"
#include "romeo/core/scene.h"
#include "romeo/core/sonar_ring.h"
#include "romeo/core/world.h"

namespace romeo
{
namespace
{

// Ground (top z = 0) and a wall whose near face is x = 10.0 across y in [-10, 10], 4 m high.
class CastingTest : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Scene s;
    s.bounds_min = Eigen::Vector3d(-20, -20, -0.8);
    s.bounds_max = Eigen::Vector3d(20, 20, 6);
    BoxPrimitive wall;
    wall.center = Eigen::Vector2d(10.5, 0.0);
    wall.size = Eigen::Vector3d(1.0, 20.0, 4.0);
    s.boxes.push_back(wall);
    world_ = new World(std::shared_ptr<const octomap::OcTree>(buildOcTree(s)), RayCasterConfig());
  }
  static void TearDownTestSuite()
  {
    delete world_;
    world_ = nullptr;
  }
  static Eigen::Isometry3d poseAt(double x, double y, double z, double yaw)
  {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translate(Eigen::Vector3d(x, y, z));
    p.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    return p;
  }
  static World* world_;
};
World* CastingTest::world_ = nullptr;

TEST_F(CastingTest, SceneHitsTheWallFaceWithItsNormal)
{
  const CastScene scene(&world_->caster());
  const SurfaceHit h = scene.cast(Eigen::Vector3d(2.0, 0.35, 0.5), Eigen::Vector3d::UnitX(), 30.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 8.0, 1e-9);
  EXPECT_NEAR(h.normal.x(), -1.0, 1e-12);
  const SurfaceHit down = scene.cast(Eigen::Vector3d(0.05, 0.05, 0.5), -Eigen::Vector3d::UnitZ(), 30.0);
  ASSERT_TRUE(down.hit);
  EXPECT_NEAR(down.range, 0.5, 1e-9);
  EXPECT_NEAR(down.normal.z(), 1.0, 1e-12);
  EXPECT_FALSE(scene.cast(Eigen::Vector3d(2.0, 0.0, 0.5), -Eigen::Vector3d::UnitX(), 30.0).hit);
}

TEST(CastBox, EntersAnOrientedBoxThroughTheRightFace)
{
  PlacedBox b;
  b.world_from_body = Eigen::Isometry3d::Identity();
  b.world_from_body.translate(Eigen::Vector3d(5.0, 0.0, 0.0));
  b.world_from_body.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  b.min = Eigen::Vector3d(-0.35, -0.65, 0.0);
  b.max = Eigen::Vector3d(2.05, 0.65, 1.95);
  // Rotated 90 deg: the body's y extent (+-0.65) now lies along world x.
  const SurfaceHit h = castBox(b, Eigen::Vector3d(0.0, 0.5, 1.0), Eigen::Vector3d::UnitX(), 20.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 5.0 - 0.65, 1e-12);
  EXPECT_NEAR(h.normal.x(), -1.0, 1e-12);
  EXPECT_FALSE(castBox(b, Eigen::Vector3d(0.0, 3.0, 1.0), Eigen::Vector3d::UnitX(), 20.0).hit);
  EXPECT_FALSE(castBox(b, Eigen::Vector3d(0.0, 0.5, 1.0), Eigen::Vector3d::UnitX(), 4.0).hit);  // beyond range
  // The scene takes the nearer of world and body, and skips the caster's own body.
  CastScene scene(nullptr, { b });
  EXPECT_TRUE(scene.cast(Eigen::Vector3d(0.0, 0.5, 1.0), Eigen::Vector3d::UnitX(), 20.0).hit);
  b.owner = 3;
  CastScene own(nullptr, { b });
  EXPECT_FALSE(own.cast(Eigen::Vector3d(0.0, 0.5, 1.0), Eigen::Vector3d::UnitX(), 20.0, 3).hit);
}

TEST_F(CastingTest, NoiselessLaserMeasuresTheWallExactly)
{
  LaserConfig c;
  c.range_noise = 0.0;
  c.range_max = 15.0;
  LaserScanner laser(c, 1);
  std::vector<float> r;
  laser.scan(CastScene(&world_->caster()), poseAt(2.0, 0.35, 0.55, 0.0), r);
  ASSERT_EQ(r.size(), 361u);
  EXPECT_NEAR(r[180], 8.0f, 1e-5);  // centre beam, perpendicular to the face
  // A beam at angle a hits the plane x = 10 at 8 / cos(a) while it stays on the wall (|y| < 10).
  for (int i = 120; i <= 240; ++i)
  {
    const double a = c.angle_min + i * c.increment();
    EXPECT_NEAR(r[i], 8.0 / std::cos(a), 0.1 / std::cos(a) + 1e-4) << "beam " << i;
  }
  // Looking backwards from x = 2 there is nothing within 15 m: +Inf (REP-117).
  laser.scan(CastScene(&world_->caster()), poseAt(2.0, 0.35, 0.55, M_PI), r);
  EXPECT_TRUE(std::isinf(r[180]) && r[180] > 0);
}

TEST_F(CastingTest, LaserRep117AndNoise)
{
  EXPECT_EQ(rep117Range(false, 1.0, 0.1, 30.0), std::numeric_limits<float>::infinity());
  EXPECT_EQ(rep117Range(true, 0.05, 0.1, 30.0), -std::numeric_limits<float>::infinity());
  EXPECT_EQ(rep117Range(true, 31.0, 0.1, 30.0), std::numeric_limits<float>::infinity());
  EXPECT_EQ(rep117Range(true, 5.0, 0.1, 30.0), 5.0f);

  LaserConfig c;  // sigma 1 cm
  LaserScanner a(c, 7), b(c, 7), other(c, 8);
  std::vector<float> ra, rb, ro;
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < 50; ++k)
  {
    a.scan(CastScene(&world_->caster()), poseAt(2.0, 0.35, 0.55, 0.0), ra);
    b.scan(CastScene(&world_->caster()), poseAt(2.0, 0.35, 0.55, 0.0), rb);
    other.scan(CastScene(&world_->caster()), poseAt(2.0, 0.35, 0.55, 0.0), ro);
    EXPECT_EQ(ra, rb);
    EXPECT_NE(ra, ro);
    const double e = ra[180] - 8.0;
    sum += e;
    sum2 += e * e;
    ++n;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.01, 0.004);
  EXPECT_NEAR(sum / n, 0.0, 0.005);
}

TEST_F(CastingTest, LaserTooCloseIsMinusInf)
{
  LaserConfig c;
  c.range_noise = 0.0;
  c.range_min = 0.5;
  LaserScanner laser(c, 1);
  std::vector<float> r;
  laser.scan(CastScene(&world_->caster()), poseAt(9.7, 0.35, 0.55, 0.0), r);
  EXPECT_EQ(r[180], -std::numeric_limits<float>::infinity());
}

TEST_F(CastingTest, SonarTakesTheNearestEchoInItsConeAndIgnoresGrazingGround)
{
  SonarConfig c;
  c.noise_base = 0.0;
  c.noise_fraction = 0.0;
  EXPECT_EQ(SonarRing(c, {}, 1).coneRays().size(), 19u);
  Eigen::Isometry3d front = poseAt(0.0, 0.0, 0.45, 0.0);
  Eigen::Isometry3d back = poseAt(0.0, 0.0, 0.45, M_PI);
  SonarRing ring(c, { front, back }, 1);
  std::vector<float> r;
  ring.fire(CastScene(&world_->caster()), poseAt(6.0, 0.35, 0.0, 0.0), r);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0], 4.0f, 1e-5);  // the axis ray meets the wall face square on
  // Backwards: only ground within 6 m, hit at grazing incidence: no echo.
  EXPECT_EQ(r[1], std::numeric_limits<float>::infinity());
  // Without the specular model the ground answers where the cone's lower edge meets it.
  c.specular_probability = 0.0;
  SonarRing plain(c, { back }, 1);
  plain.fire(CastScene(&world_->caster()), poseAt(6.0, 0.35, 0.0, 0.0), r);
  EXPECT_NEAR(r[0], 0.45 / std::sin(12.5 * M_PI / 180.0), 0.15);
}

TEST(SonarConfig, NonsenseIsRejectedByName)
{
  auto rejected = [](auto spoil) {
    SonarConfig c;
    spoil(c);
    try
    {
      c.validate();
    }
    catch (const ConfigError& e)
    {
      return e.param();
    }
    return std::string();
  };
  EXPECT_EQ(rejected([](SonarConfig& c) { c.field_of_view = 0.0; }), "field_of_view");
  EXPECT_EQ(rejected([](SonarConfig& c) { c.range_max = 0.1; }), "range_max");
  EXPECT_EQ(rejected([](SonarConfig& c) { c.cone_rings = -1; }), "cone_rings");
  EXPECT_EQ(rejected([](SonarConfig& c) { c.specular_probability = 1.5; }), "specular_probability");
  EXPECT_EQ(rejected([](SonarConfig& c) { c.rate_hz = 0.0; }), "rate_hz");
  LaserConfig l;
  l.beams = 1;
  EXPECT_THROW(l.validate(), ConfigError);
  l = LaserConfig();
  l.angle_max = l.angle_min;
  EXPECT_THROW(l.validate(), ConfigError);
  l = LaserConfig();
  l.range_noise = -0.01;
  EXPECT_THROW(l.validate(), ConfigError);
}

}  // namespace
}  // namespace romeo
