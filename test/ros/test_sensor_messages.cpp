// The GPS and gyro publishers' messages, the outage parameter and the sensor seeds (no master needed).
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/common/random.h"
#include "romeo/ros/common/gps_publisher.h"
#include "romeo/ros/sim/gps_simulator.h"
#include "romeo/ros/common/gyro_publisher.h"
#include "romeo/ros/common/sensor_seed.h"

namespace romeo
{
namespace
{

const GpsPublisherConfig kGps{ "romeo4/gps_link" };
const GyroPublisherConfig kGyro{ "romeo4/gyro_link" };
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

GpsFix validFix()
{
  GpsFix f;
  f.stamp = 1234.2;
  f.release_time = 1234.3;
  f.fix_type = GpsFixType::kDgps;
  f.lat_deg = 37.41;
  f.lon_deg = -6.0;
  f.alt_m = 12.0;
  f.position_sigma = Eigen::Vector3d(0.5, 0.6, 1.2);
  f.velocity_enu = Eigen::Vector3d(1.0, -2.0, 0.1);
  f.velocity_sigma = Eigen::Vector3d(0.05, 0.06, 0.1);
  return f;
}

TEST(GpsMessages, StatusPerFixType)
{
  EXPECT_EQ(navSatStatusOf(GpsFixType::kNoFix), -1);
  EXPECT_EQ(navSatStatusOf(GpsFixType::kStandalone), 0);
  EXPECT_EQ(navSatStatusOf(GpsFixType::kSbas), 1);
  EXPECT_EQ(navSatStatusOf(GpsFixType::kDgps), 2);
  EXPECT_EQ(navSatStatusOf(GpsFixType::kRtk), 2);
}

TEST(GpsMessages, ValidFixCarriesPositionAndDiagonalCovariance)
{
  const sensor_msgs::NavSatFix m = navSatFixOf(validFix(), kGps);
  EXPECT_EQ(m.header.frame_id, "romeo4/gps_link");
  EXPECT_NEAR(m.header.stamp.toSec(), 1234.2, 1e-9);  // time of validity, not of release
  EXPECT_EQ(m.status.service, sensor_msgs::NavSatStatus::SERVICE_GPS);
  EXPECT_EQ(m.status.status, sensor_msgs::NavSatStatus::STATUS_GBAS_FIX);
  EXPECT_EQ(m.latitude, 37.41);
  EXPECT_EQ(m.longitude, -6.0);
  EXPECT_EQ(m.altitude, 12.0);
  EXPECT_EQ(m.position_covariance_type, sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN);
  const double expected[9] = { 0.25, 0, 0, 0, 0.36, 0, 0, 0, 1.44 };
  for (int i = 0; i < 9; ++i)
    EXPECT_NEAR(m.position_covariance[i], expected[i], 1e-15) << i;
}

TEST(GpsMessages, NoFixIsMarkedAndCarriesNoPosition)
{
  GpsFix f;  // what the model emits during an outage
  f.stamp = 10.0;
  const sensor_msgs::NavSatFix m = navSatFixOf(f, kGps);
  EXPECT_EQ(m.status.status, sensor_msgs::NavSatStatus::STATUS_NO_FIX);
  EXPECT_EQ(m.status.service, sensor_msgs::NavSatStatus::SERVICE_GPS);
  EXPECT_EQ(m.position_covariance_type, sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN);
  EXPECT_EQ(m.latitude, 0.0);
  EXPECT_EQ(m.longitude, 0.0);
  EXPECT_EQ(m.altitude, 0.0);
  for (double c : m.position_covariance)
    EXPECT_EQ(c, 0.0);
  // Whatever a hardware record holds in its position fields during a no-fix, none of it is published.
  f.lat_deg = kNan;
  EXPECT_TRUE(publishable(f));
  EXPECT_EQ(navSatFixOf(f, kGps).latitude, 0.0);
}

TEST(GpsMessages, VelocityIsEnuWithUnmeasuredAngularPart)
{
  const geometry_msgs::TwistWithCovarianceStamped m = velocityOf(validFix(), kGps);
  EXPECT_EQ(m.header.frame_id, "romeo4/gps_link");
  EXPECT_NEAR(m.header.stamp.toSec(), 1234.2, 1e-9);
  EXPECT_EQ(m.twist.twist.linear.x, 1.0);
  EXPECT_EQ(m.twist.twist.linear.y, -2.0);
  EXPECT_EQ(m.twist.twist.linear.z, 0.1);
  EXPECT_EQ(m.twist.twist.angular.z, 0.0);
  EXPECT_NEAR(m.twist.covariance[0], 0.0025, 1e-15);
  EXPECT_NEAR(m.twist.covariance[7], 0.0036, 1e-15);
  EXPECT_NEAR(m.twist.covariance[14], 0.01, 1e-15);
  EXPECT_EQ(m.twist.covariance[1], 0.0);
  for (int i = 3; i < 6; ++i)
    EXPECT_EQ(m.twist.covariance[i * 7], kUnmeasuredVariance);
}

TEST(GpsMessages, PublishedCovarianceIsTheModelsTotalVariance)
{
  for (GpsProfile p : { GpsProfile::kStandalone, GpsProfile::kSbas, GpsProfile::kDgps, GpsProfile::kRtk })
  {
    GpsConfig c;
    c.profile = p;
    c.latency_s = 0.0;
    GpsModel model(c);
    const std::vector<GpsFix> fixes = model.update(0.0, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d::Zero());
    ASSERT_EQ(fixes.size(), 1u);
    const sensor_msgs::NavSatFix m = navSatFixOf(fixes[0], kGps);
    const GpsErrorParams e = gpsProfileParams(p);
    const double h = e.white_sigma_h * e.white_sigma_h + e.gm_sigma_h * e.gm_sigma_h;
    const double v = e.white_sigma_v * e.white_sigma_v + e.gm_sigma_v * e.gm_sigma_v;
    EXPECT_NEAR(m.position_covariance[0], h, 1e-12) << gpsProfileName(p);
    EXPECT_NEAR(m.position_covariance[4], h, 1e-12) << gpsProfileName(p);
    EXPECT_NEAR(m.position_covariance[8], v, 1e-12) << gpsProfileName(p);
  }
}

TEST(GpsMessages, NonFiniteOrBadStampIsNotPublishable)
{
  EXPECT_TRUE(publishable(validFix()));
  GpsFix f = validFix();
  f.lon_deg = kNan;
  EXPECT_FALSE(publishable(f));
  f = validFix();
  f.velocity_enu.z() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(publishable(f));
  f = validFix();
  f.position_sigma.x() = kNan;
  EXPECT_FALSE(publishable(f));
  f = validFix();
  f.stamp = -1.0;
  EXPECT_FALSE(publishable(f));
  f.stamp = kNan;
  EXPECT_FALSE(publishable(f));
}

TEST(GyroMessages, RateAndCovarianceOnZOthersMarkedNotProvided)
{
  GyroSample s;
  s.stamp = 99.02;
  s.rate_z = 0.25;
  s.variance = 2.0e-8;
  const sensor_msgs::Imu m = imuOf(s, kGyro);
  EXPECT_EQ(m.header.frame_id, "romeo4/gyro_link");
  EXPECT_NEAR(m.header.stamp.toSec(), 99.02, 1e-9);
  EXPECT_EQ(m.angular_velocity.x, 0.0);
  EXPECT_EQ(m.angular_velocity.y, 0.0);
  EXPECT_EQ(m.angular_velocity.z, 0.25);
  EXPECT_EQ(m.angular_velocity_covariance[0], kUnmeasuredRateVariance);
  EXPECT_EQ(m.angular_velocity_covariance[4], kUnmeasuredRateVariance);
  EXPECT_EQ(m.angular_velocity_covariance[8], 2.0e-8);
  EXPECT_EQ(m.angular_velocity_covariance[1], 0.0);
  EXPECT_EQ(m.orientation_covariance[0], -1.0);
  EXPECT_EQ(m.linear_acceleration_covariance[0], -1.0);
  EXPECT_EQ(m.orientation.w, 1.0);
  EXPECT_TRUE(publishable(s));
  s.rate_z = kNan;
  EXPECT_FALSE(publishable(s));
  s.rate_z = 0.0;
  s.variance = kNan;
  EXPECT_FALSE(publishable(s));
  s.variance = 0.0;
  s.stamp = -0.02;
  EXPECT_FALSE(publishable(s));
}

XmlRpc::XmlRpcValue pair(double a, int b)
{
  XmlRpc::XmlRpcValue v;
  v[0] = a;
  v[1] = b;
  return v;
}

TEST(OutagesParameter, PairsAndMapsOfNumbers)
{
  XmlRpc::XmlRpcValue list;
  list[0] = pair(30.0, 45);
  XmlRpc::XmlRpcValue map;
  map["start"] = 120;
  map["end"] = 150.5;
  list[1] = map;
  const std::vector<GpsOutage> o = parseOutages(list);
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].start_s, 30.0);
  EXPECT_EQ(o[0].end_s, 45.0);
  EXPECT_EQ(o[1].start_s, 120.0);
  EXPECT_EQ(o[1].end_s, 150.5);

  XmlRpc::XmlRpcValue empty;
  empty.setSize(0);
  EXPECT_TRUE(parseOutages(empty).empty());

  GpsConfig c;
  c.outages = o;
  const GpsConfig shifted = shiftedOutages(c, 1000.0);
  EXPECT_EQ(shifted.outages[0].start_s, 1030.0);
  EXPECT_EQ(shifted.outages[1].end_s, 1150.5);
}

void expectNamed(const XmlRpc::XmlRpcValue& v, const std::string& name)
{
  try
  {
    parseOutages(v);
    ADD_FAILURE() << "accepted, expected an error naming " << name;
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), name) << e.what();
  }
}

TEST(OutagesParameter, OtherShapesAreRejectedByElement)
{
  expectNamed(XmlRpc::XmlRpcValue(30.0), "outages");
  XmlRpc::XmlRpcValue three;
  three[0] = pair(1.0, 2);
  XmlRpc::XmlRpcValue bad;
  bad[0] = 1.0;
  bad[1] = 2.0;
  bad[2] = 3.0;
  three[1] = bad;
  expectNamed(three, "outages[1]");
  XmlRpc::XmlRpcValue text;
  text[0] = pair(1.0, 2);
  text[0][1] = std::string("soon");
  expectNamed(text, "outages[0]");
  XmlRpc::XmlRpcValue wrong_keys;
  wrong_keys[0]["from"] = 1.0;
  wrong_keys[0]["to"] = 2.0;
  expectNamed(wrong_keys, "outages[0]");
  XmlRpc::XmlRpcValue flat;  // [30, 45] instead of [[30, 45]]
  flat[0] = 30.0;
  flat[1] = 45.0;
  expectNamed(flat, "outages[0]");
}

TEST(SensorSeed, OneStreamPerRobotAndSensor)
{
  EXPECT_EQ(sensorSeed(7, 3, kGpsSeedStream), deriveSeed(deriveSeed(7, 3), kGpsSeedStream));
  EXPECT_EQ(sensorSeed(7, 3, kGpsSeedStream), sensorSeed(7, 3, kGpsSeedStream));
  EXPECT_NE(sensorSeed(7, 3, kGpsSeedStream), sensorSeed(7, 3, kGyroSeedStream));
  EXPECT_NE(sensorSeed(7, 3, kGpsSeedStream), sensorSeed(7, 4, kGpsSeedStream));
  EXPECT_NE(sensorSeed(7, 3, kGpsSeedStream), sensorSeed(8, 3, kGpsSeedStream));
}

}  // namespace
}  // namespace romeo
