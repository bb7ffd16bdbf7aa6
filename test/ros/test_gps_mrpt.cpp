// MRPT's GPS driver, mrpt::hwdrivers::CGPSInterface (MRPT 2.5, NMEA parser), reads our emulated GPS
// line (gps_mrpt.test: hil.launch with gps_driver:=false), configured as a user would configure it,
// through an ini section. Each GGA it decodes must lie within 3 m of the true antenna position through
// WGS-84; MRPT's `orthometric_altitude` is, despite its name, GGA altitude + geoid separation, i.e.
// the ellipsoidal altitude.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/hwdrivers/CGPSInterface.h>
#include <mrpt/obs/CObservationGPS.h>
#include <ros/ros.h>

#include "gps_client_helpers.h"
#include "romeo/core/devices/nmea/nmea_gps.h"

using romeo_test::ClientFix;

namespace
{

TEST(MrptGpsClient, ReportsFixesWithin3mOfTheTruth)
{
  romeo_test::ClientSetup setup;
  ASSERT_TRUE(romeo_test::readClientSetup(setup));
  const std::string& device = setup.device;
  const int baud = setup.baud, wanted = setup.wanted;
  romeo_test::DrivenVehicle vehicle(setup.ns);
  ASSERT_TRUE(romeo_test::waitForPath(device, 30.0)) << device << " never appeared";
  ASSERT_TRUE(romeo_test::waitFor([&] { return vehicle.truth().size() > 10; }, 30.0)) << "no ground_truth";

  mrpt::config::CConfigFileMemory ini;
  ini.write("GPS", "COM_port_LIN", device);
  ini.write("GPS", "baudRate", baud);
  ini.write("GPS", "parser", std::string("NMEA"));
  mrpt::hwdrivers::CGPSInterface gps;
  gps.loadConfig(ini, "GPS");
  ASSERT_NO_THROW(gps.initialize());

  std::vector<ClientFix> fixes;
  int observations = 0;
  romeo_test::waitFor(
      [&] {
        gps.doProcess();
        for (const auto& o : gps.getObservations())
        {
          const auto g = std::dynamic_pointer_cast<mrpt::obs::CObservationGPS>(o.second);
          if (!g)
            continue;
          ++observations;
          if (!g->has_GGA_datum())
            continue;
          const auto& gga = g->getMsgByClass<mrpt::obs::gnss::Message_NMEA_GGA>().fields;
          EXPECT_EQ(gga.fix_quality, 2) << "DGPS";
          ClientFix f;
          const double tod = gga.UTCTime.hour * 3600.0 + gga.UTCTime.minute * 60.0 + gga.UTCTime.sec;
          f.stamp = romeo::stampFromTimeOfDay(tod, ros::Time::now().toSec());
          f.lat_deg = gga.latitude_degrees;
          f.lon_deg = gga.longitude_degrees;
          f.alt_msl = gga.altitude_meters;
          f.alt_hae = gga.orthometric_altitude;
          f.received = ros::Time::now().toSec();
          fixes.push_back(f);
        }
        return static_cast<int>(fixes.size()) >= wanted;
      },
      40.0);
  ASSERT_GE(static_cast<int>(fixes.size()), wanted) << observations << " observations from CGPSInterface";
  romeo_test::expectFixesFollowTheVehicle(vehicle, fixes, wanted, "MRPT CGPSInterface");
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_gps_mrpt");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
