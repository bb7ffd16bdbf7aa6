// Shared by the rostests in which a GPS client not written here (gpsd, MRPT's CGPSInterface) reads the
// emulated receiver's line under hil.launch (gps_driver:=false): the vehicle driven on a circle, the
// true antenna position recorded, and each fix the client reports compared with it through WGS-84
// (the emulator's datum and GeographicLib, as romeo::EnuGeodesy does).
#ifndef ROMEO_TEST_ROS_GPS_CLIENT_HELPERS_H
#define ROMEO_TEST_ROS_GPS_CLIENT_HELPERS_H

#include <sys/stat.h>

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "romeo/DriveCommand.h"
#include "romeo/core/world/geodesy.h"
#include "romeo/core/noise/gps_profile.h"
#include "romeo/ros/common/urdf_mount.h"
#include "sensor_test_helpers.h"
#include "test_helpers.h"

namespace romeo_test
{

/// One fix as a client reports it.
struct ClientFix
{
  double stamp = 0.0;     ///< s, Unix time of validity (the NMEA UTC time)
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_hae = 0.0;   ///< m above the WGS-84 ellipsoid
  double alt_msl = 0.0;   ///< m above mean sea level, as the GGA prints it
  double received = 0.0;  ///< s, ROS time when the test read it
};

/// What the client tests are told (their private parameters): the emulated line's symlink (~device), the
/// vehicle's namespace (~ns), the line speed (~baud) and how many fixes to read (~fixes).
struct ClientSetup
{
  std::string device, ns;
  int baud = 38400;
  int wanted = 25;
};

/// Reads the setup; false (with a failure naming it) if ~device or ~ns is missing.
inline bool readClientSetup(ClientSetup& s)
{
  ros::NodeHandle pnh("~");
  if (!pnh.getParam("device", s.device) || !pnh.getParam("ns", s.ns))
  {
    ADD_FAILURE() << "~device (the emulated line's symlink) and ~ns are required";
    return false;
  }
  pnh.getParam("baud", s.baud);
  pnh.getParam("fixes", s.wanted);
  return true;
}

/// The vehicle under hil.launch in namespace ns: drives it on a circle (cmd at 10 Hz of wall time)
/// and records its true pose.
class DrivenVehicle
{
public:
  explicit DrivenVehicle(const std::string& ns) : nh_(ns), truth_(nh_, "ground_truth")
  {
    cmd_ = nh_.advertise<romeo::DriveCommand>("cmd", 10);
    timer_ = nh_.createWallTimer(ros::WallDuration(0.1), [this](const ros::WallTimerEvent&) {
      romeo::DriveCommand c;
      c.header.stamp = ros::Time::now();
      c.speed = 1.5;
      c.curvature = 0.1;
      cmd_.publish(c);
    });
  }

  ros::NodeHandle& nh() { return nh_; }
  const std::vector<nav_msgs::Odometry::ConstPtr>& truth() const { return truth_.msgs(); }
  /// m between the first and the last true position: the vehicle drove, so a stale or mistimed fix
  /// cannot pass compare().
  double driven() const
  {
    return std::hypot(truth().back()->pose.pose.position.x - truth().front()->pose.pose.position.x,
                      truth().back()->pose.pose.position.y - truth().front()->pose.pose.position.y);
  }

  /// Compares each fix with the true antenna position at its stamp: horizontal distance within
  /// max_horizontal (m); ellipsoidal altitude within 5 σ_up of the emulated receiver's profile; the
  /// MSL altitude the geoid separation below it; the stamp before the fix was read, by less than 2 s
  /// (the receiver's 0.1 s latency, the line and the client, on a loaded machine). Returns the number
  /// of fixes compared.
  int compare(const std::vector<ClientFix>& fixes, double max_horizontal, const std::string& client)
  {
    double lat0 = 0, lon0 = 0, alt0 = 0, separation = 0;
    std::string profile = "dgps";
    EXPECT_TRUE(nh_.getParam("gps_emulator/datum_lat", lat0) && nh_.getParam("gps_emulator/datum_lon", lon0) &&
                nh_.getParam("gps_emulator/datum_alt", alt0));
    nh_.getParam("gps_emulator/geoid_separation", separation);
    nh_.getParam("gps_emulator/profile", profile);
    const romeo::EnuGeodesy geodesy(romeo::GeodeticDatum{ lat0, lon0, alt0 });
    const double sigma_up = romeo::gpsProfileParams(romeo::gpsProfileFromName(profile)).totalSigmaV();
    const Eigen::Vector3d antenna = romeo::readMount(nh_, "base_link", "gps_link").translation();
    int compared = 0;
    double worst = 0.0;
    for (const ClientFix& f : fixes)
    {
      PointTruth t;
      if (!truthAt(truth(), f.stamp, antenna, t))
        continue;  // before the recording began
      const Eigen::Vector3d enu = geodesy.toEnu(romeo::GeodeticPoint{ f.lat_deg, f.lon_deg, f.alt_hae });
      const double horizontal = std::hypot(enu.x() - t.position.x(), enu.y() - t.position.y());
      worst = std::max(worst, horizontal);
      EXPECT_LT(horizontal, max_horizontal) << client << " fix at " << std::fixed << f.stamp << ": ("
                                            << f.lat_deg << ", " << f.lon_deg << ")";
      EXPECT_LT(std::fabs(enu.z() - t.position.z()), 5.0 * sigma_up) << client << " altitude at " << f.stamp;
      EXPECT_NEAR(f.alt_msl, f.alt_hae - separation, 0.011) << client << ": MSL = ellipsoidal - geoid separation";
      EXPECT_GE(f.received - f.stamp, 0.0) << client << ": a fix from the future at " << f.stamp;
      EXPECT_LT(f.received - f.stamp, 2.0) << client << ": a stale fix at " << f.stamp;
      ++compared;
    }
    ROS_INFO("%s: %d fixes compared with the truth, worst horizontal distance %.2f m", client.c_str(), compared,
             worst);
    return compared;
  }

private:
  ros::NodeHandle nh_;
  Recorder<nav_msgs::Odometry> truth_;
  ros::Publisher cmd_;
  ros::WallTimer timer_;
};

/// Waits (spinning callbacks) until `path` exists, at most timeout_s.
inline bool waitForPath(const std::string& path, double timeout_s)
{
  struct stat st;
  return waitFor([&] { return ::stat(path.c_str(), &st) == 0; }, timeout_s);
}

/// The verdict of a client test: all but two of the wanted fixes within 3 m of the truth, on a vehicle
/// that moved (so a stale or mistimed fix cannot pass).
inline void expectFixesFollowTheVehicle(DrivenVehicle& vehicle, const std::vector<ClientFix>& fixes, int wanted,
                                        const std::string& client)
{
  EXPECT_GE(vehicle.compare(fixes, 3.0, client), wanted - 2);
  EXPECT_GT(vehicle.driven(), 3.0) << "the vehicle drove (so a stale or mistimed fix cannot pass)";
}

}  // namespace romeo_test

#endif  // ROMEO_TEST_ROS_GPS_CLIENT_HELPERS_H
