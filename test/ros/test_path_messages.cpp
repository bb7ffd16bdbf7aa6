// NavSatFix -> map ENU for the GPS path, without a master.
#include <cmath>

#include <gtest/gtest.h>

#include "romeo/ros/display/path_recorder.h"

namespace romeo
{
namespace
{

sensor_msgs::NavSatFix fixAt(double lat, double lon, double alt, int status = sensor_msgs::NavSatStatus::STATUS_GBAS_FIX)
{
  sensor_msgs::NavSatFix f;
  f.latitude = lat;
  f.longitude = lon;
  f.altitude = alt;
  f.status.status = static_cast<int8_t>(status);
  return f;
}

TEST(FixToMap, TheDatumIsTheOriginAndNorthIsPlusY)
{
  const GeodeticDatum datum;  // 37.41 N, 6.00 W, 10 m
  const EnuGeodesy geodesy(datum);
  Eigen::Vector3d enu;
  ASSERT_TRUE(fixToMap(fixAt(datum.lat_deg, datum.lon_deg, datum.alt_m), geodesy, enu));
  EXPECT_NEAR(enu.norm(), 0.0, 1e-6);
  // 0.001 deg of latitude is about 111 m north.
  ASSERT_TRUE(fixToMap(fixAt(datum.lat_deg + 0.001, datum.lon_deg, datum.alt_m), geodesy, enu));
  EXPECT_NEAR(enu.x(), 0.0, 1e-3);
  EXPECT_NEAR(enu.y(), 110.9, 0.2);
  // The same point through the inverse: round trip.
  const GeodeticPoint p = geodesy.toGeodetic(Eigen::Vector3d(12.0, -7.0, 1.5));
  ASSERT_TRUE(fixToMap(fixAt(p.lat_deg, p.lon_deg, p.alt_m), geodesy, enu));
  EXPECT_NEAR((enu - Eigen::Vector3d(12.0, -7.0, 1.5)).norm(), 0.0, 1e-6);
}

TEST(FixToMap, NoFixAndNonFiniteFieldsAreNotPositions)
{
  const EnuGeodesy geodesy;
  Eigen::Vector3d enu;
  EXPECT_FALSE(fixToMap(fixAt(0.0, 0.0, 0.0, sensor_msgs::NavSatStatus::STATUS_NO_FIX), geodesy, enu));
  EXPECT_FALSE(fixToMap(fixAt(std::nan(""), -6.0, 10.0), geodesy, enu));
  EXPECT_FALSE(fixToMap(fixAt(37.41, INFINITY, 10.0), geodesy, enu));
  EXPECT_TRUE(fixToMap(fixAt(37.41, -6.0, 10.0, sensor_msgs::NavSatStatus::STATUS_FIX), geodesy, enu));
}

}  // namespace
}  // namespace romeo
