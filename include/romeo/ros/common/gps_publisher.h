// The one ROS-side component that publishes a GPS receiver's output, in simulation (GpsSimulator feeds
// it the core model's fixes) and on the vehicle (the NMEA driver feeds it decoded fixes), so both
// publish identical topics. Topics, relative to the robot's namespace:
//   gps/fix  sensor_msgs/NavSatFix: WGS-84 degrees, altitude above the ellipsoid, covariance ENU m²;
//   gps/vel  geometry_msgs/TwistWithCovarianceStamped: velocity in east/north/up axes, m/s.
#ifndef ROMEO_ROS_COMMON_GPS_PUBLISHER_H
#define ROMEO_ROS_COMMON_GPS_PUBLISHER_H

#include <string>

#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/NavSatFix.h>

#include "romeo/core/noise/gps_model.h"
#include "romeo/ros/common/numbered_publisher.h"

namespace romeo
{

/// How the GPS topics are labelled.
struct GpsPublisherConfig
{
  std::string frame_id;  ///< the antenna's frame, e.g. romeo1/gps_link (both topics)
};

/// NavSatStatus status for a fix type: NO_FIX −1, FIX 0 (standalone), SBAS_FIX 1, GBAS_FIX 2 (dgps, rtk).
int navSatStatusOf(GpsFixType type);

/// The NavSatFix of one fix, stamped with its time of validity (fix.stamp). A valid fix carries the
/// position and the diagonal ENU covariance position_sigma², of the type fix.covariance says
/// (DIAGONAL_KNOWN from the model or a receiver's GST, APPROXIMATED from HDOP; UNKNOWN: zeros). A fix
/// outside coverage (outage) is STATUS_NO_FIX with latitude, longitude, altitude and covariance all zero
/// and COVARIANCE_TYPE_UNKNOWN: no NaN, and nothing a consumer checking the status would use.
sensor_msgs::NavSatFix navSatFixOf(const GpsFix& fix, const GpsPublisherConfig& config);

/// The velocity of a valid fix: linear = (east, north, up) m/s in the axes of `map` (which equal the
/// receiver's local ENU to within the meridian convergence, < 0.01° within 1 km of the datum), labelled
/// with the antenna frame as GPS drivers do (nmea_navsat_driver); covariance diag(velocity_sigma²) for
/// the linear part and kUnmeasuredVariance for the angular part, which a GPS does not measure.
geometry_msgs::TwistWithCovarianceStamped velocityOf(const GpsFix& fix, const GpsPublisherConfig& config);

/// True when the stamp is a valid ros::Time (finite, 0 ... TIME_MAX s) and every field navSatFixOf()
/// and velocityOf() read is finite.
bool publishable(const GpsFix& fix);

/// Variance marking a quantity the device does not measure, as dead reckoning's odom does.
constexpr double kUnmeasuredVariance = 1e6;

/// Advertises gps/fix and gps/vel on nh and publishes receiver fixes on them.
class GpsPublisher
{
public:
  GpsPublisher(ros::NodeHandle nh, const GpsPublisherConfig& config);

  /// Publishes gps/fix for every fix, and gps/vel only for valid ones (an outage has no velocity
  /// either; publishing zeros would claim "standing still"). Returns false, publishing nothing, when
  /// publishable(fix) is false (the caller logs it).
  bool publish(const GpsFix& fix);
  /// Every topic has a subscriber (a replay waiting for its listeners: wait_for_subscribers).
  bool subscribed() const { return fix_pub_.getNumSubscribers() > 0 && vel_pub_.getNumSubscribers() > 0; }

private:
  GpsPublisherConfig config_;
  NumberedPublisher fix_pub_, vel_pub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_GPS_PUBLISHER_H
