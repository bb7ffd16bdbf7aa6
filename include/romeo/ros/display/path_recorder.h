// Display support: the tracks of a vehicle as nav_msgs/Path for rviz — the true pose (ground_truth,
// frame `map`), the dead reckoning (odom, frame <ns>/odom) and the GPS fixes (gps/fix, converted to
// `map` ENU around the GPS datum, drawn at z = 0) on path/ground_truth, path/odom and path/gps. Bounded and thinned
// by the core PathBuffer; published at a modest rate, and only while someone listens.
#ifndef ROMEO_ROS_DISPLAY_PATH_RECORDER_H
#define ROMEO_ROS_DISPLAY_PATH_RECORDER_H

#include <string>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/NavSatFix.h>

#include "romeo/ros/sim/truth_feed.h"
#include "romeo/core/world/geodesy.h"
#include "romeo/core/display/path_buffer.h"
#include "romeo/ros/common/numbered_publisher.h"

namespace romeo
{

/// Everything the path recorder is configured with.
struct PathRecorderConfig
{
  PathConfig path;          ///< max_poses, min_spacing (m), publish_rate (Hz)
  /// m between stored GPS fixes: wider than min_spacing, or a standing vehicle's fixes (white noise
  /// of a few decimetres) pile up into a tangle.
  double gps_min_spacing = 1.0;
  GeodeticDatum datum;      ///< WGS-84 origin of `map` (datum_lat, datum_lon in deg, datum_alt in m)
  std::string world_frame = "map";  ///< frame of the GPS path
  int robot_id = 0;                 ///< the vehicle (its true pose when the in-process clock runs)
};

/// Reads max_poses, min_spacing, gps_min_spacing, publish_rate, datum_lat, datum_lon, datum_alt and
/// world_frame (each optional) from the private node handle and validates them; throws ConfigError naming the parameter.
PathRecorderConfig readPathRecorderConfig(const ros::NodeHandle& private_nh);

/// The sensor_msgs/NavSatFix -> `map` conversion: false (and no position) without a fix or with a
/// non-finite field; otherwise the antenna's ENU position in metres.
bool fixToMap(const sensor_msgs::NavSatFix& fix, const EnuGeodesy& geodesy, Eigen::Vector3d& enu);

/// Subscribes ground_truth, odom and gps/fix in nh's namespace; publishes path/ground_truth,
/// path/odom and path/gps. Callbacks run on the nodelet's single-threaded queue: no locking.
class PathRecorder
{
public:
  /// context: the manager's (the simulated vehicle's truth comes from it; it outlives this).
  PathRecorder(ros::NodeHandle nh, ManagerContext& context, const PathRecorderConfig& config);

private:
  /// One source: its buffer, the frame its poses are in, and its publisher.
  struct Track
  {
    explicit Track(const PathConfig& config) : buffer(config) {}
    PathBuffer buffer;
    std::string frame_id;
    ros::Time newest;  ///< exact stamp of the newest pose (the buffer keeps seconds as doubles)
    NumberedPublisher pub;
    double next_publish = 0.0;  ///< s: published at the first sample at or after this time
  };

  void add(Track& track, const std::string& frame_id, const ros::Time& stamp, PathPose pose);
  void truthCb(const TruthState& truth);
  void odomCb(const nav_msgs::Odometry::ConstPtr& msg);
  void fixCb(const sensor_msgs::NavSatFix::ConstPtr& msg);
  void publish(const Track& track) const;

  PathRecorderConfig config_;
  EnuGeodesy geodesy_;
  Track truth_, odom_, gps_;
  ros::Subscriber odom_sub_, fix_sub_;
  TruthFeed truth_feed_;  ///< last: it calls back as soon as it exists
};

}  // namespace romeo

#endif  // ROMEO_ROS_DISPLAY_PATH_RECORDER_H
