#include "romeo/ros/display/path_recorder.h"

#include <cmath>

#include <nav_msgs/Path.h>

#include "romeo/core/common/config_check.h"
#include "romeo/ros/common/params.h"

namespace romeo
{
namespace
{
PathPose poseOf(const nav_msgs::Odometry& msg)
{
  const auto& p = msg.pose.pose.position;
  const auto& q = msg.pose.pose.orientation;
  PathPose pose;
  pose.position = Eigen::Vector3d(p.x, p.y, p.z);
  pose.orientation = Eigen::Quaterniond(q.w, q.x, q.y, q.z);
  return pose;
}
}  // namespace

PathRecorderConfig readPathRecorderConfig(const ros::NodeHandle& pnh)
{
  PathRecorderConfig c;
  readParam(pnh, "max_poses", c.path.max_poses);
  readParam(pnh, "min_spacing", c.path.min_spacing);
  readParam(pnh, "gps_min_spacing", c.gps_min_spacing);
  readParam(pnh, "publish_rate", c.path.publish_rate);
  readParam(pnh, "datum_lat", c.datum.lat_deg);
  readParam(pnh, "datum_lon", c.datum.lon_deg);
  readParam(pnh, "datum_alt", c.datum.alt_m);
  readParam(pnh, "world_frame", c.world_frame);
  readParam(pnh, "robot_id", c.robot_id);
  c.path.validate();
  requireNonNegative("gps_min_spacing", c.gps_min_spacing);
  c.datum.validate();
  requireNonEmpty("world_frame", c.world_frame);
  return c;
}

bool fixToMap(const sensor_msgs::NavSatFix& fix, const EnuGeodesy& geodesy, Eigen::Vector3d& enu)
{
  // During an outage the receiver publishes NO_FIX with zeros (not NaN): those are not positions.
  if (fix.status.status < sensor_msgs::NavSatStatus::STATUS_FIX)
    return false;
  if (!std::isfinite(fix.latitude) || !std::isfinite(fix.longitude) || !std::isfinite(fix.altitude))
    return false;
  GeodeticPoint point;
  point.lat_deg = fix.latitude;
  point.lon_deg = fix.longitude;
  point.alt_m = fix.altitude;
  enu = geodesy.toEnu(point);
  return enu.allFinite();
}

PathRecorder::PathRecorder(ros::NodeHandle nh, ManagerContext& context, const PathRecorderConfig& config)
  : config_(config)
  , geodesy_(config.datum)
  , truth_(config.path)
  , odom_(config.path)
  , gps_(PathConfig{ config.path.max_poses, config.gps_min_spacing, config.path.publish_rate })
  , truth_feed_(nh, context, "path_recorder", config.robot_id, 0.05, [this](const TruthState& t) { truthCb(t); })
{
  gps_.frame_id = config.world_frame;
  truth_.pub = NumberedPublisher::advertise<nav_msgs::Path>(nh, "path/ground_truth", 1);
  odom_.pub = NumberedPublisher::advertise<nav_msgs::Path>(nh, "path/odom", 1);
  gps_.pub = NumberedPublisher::advertise<nav_msgs::Path>(nh, "path/gps", 1);
  odom_sub_ = nh.subscribe("odom", 20, &PathRecorder::odomCb, this);
  fix_sub_ = nh.subscribe("gps/fix", 20, &PathRecorder::fixCb, this);
}

void PathRecorder::add(Track& track, const std::string& frame_id, const ros::Time& stamp, PathPose pose)
{
  pose.stamp = stamp.toSec();
  // A path is drawn in one frame: a source that changes frames starts a new track.
  if (frame_id != track.frame_id)
  {
    track.buffer.clear();
    track.frame_id = frame_id;
  }
  if (track.buffer.add(pose))
    track.newest = stamp;
  // Each path is published when its own source passes the next publication time: timed by the data's
  // stamps, not by a timer, so that a replayed run publishes the same paths.
  if (stamp.toSec() >= track.next_publish)
  {
    publish(track);
    track.next_publish = (std::floor(stamp.toSec() * config_.path.publish_rate + 1e-9) + 1.0) / config_.path.publish_rate;
  }
}

void PathRecorder::truthCb(const TruthState& truth)
{
  PathPose pose;
  pose.position = truth.world_from_base.translation();
  pose.orientation = Eigen::Quaterniond(truth.world_from_base.linear());
  add(truth_, truth.frame_id.empty() ? config_.world_frame : truth.frame_id, truth.time, pose);
}

void PathRecorder::odomCb(const nav_msgs::Odometry::ConstPtr& msg)
{
  add(odom_, msg->header.frame_id, msg->header.stamp, poseOf(*msg));
}

void PathRecorder::fixCb(const sensor_msgs::NavSatFix::ConstPtr& msg)
{
  PathPose pose;
  if (!fixToMap(*msg, geodesy_, pose.position))
    return;
  // Drawn on the ground: the vertical error (about twice the horizontal one) would hide the track.
  pose.position.z() = 0.0;
  add(gps_, config_.world_frame, msg->header.stamp, pose);
}

void PathRecorder::publish(const Track& track) const
{
  const auto& poses = track.buffer.poses();
  if (poses.empty())
    return;
  // Nobody listening: not built, but numbered, so the next path is the same bytes as if it had been.
  if (track.pub.getNumSubscribers() == 0)
  {
    track.pub.skip();
    return;
  }
  nav_msgs::Path::Ptr path(new nav_msgs::Path);
  // Stamped with the newest pose, so rviz draws the path through the transform of that moment.
  path->header.stamp = track.newest;
  path->header.frame_id = track.frame_id;
  path->poses.resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
  {
    geometry_msgs::PoseStamped& p = path->poses[i];
    p.header.stamp.fromSec(poses[i].stamp);
    p.header.frame_id = track.frame_id;
    p.pose.position.x = poses[i].position.x();
    p.pose.position.y = poses[i].position.y();
    p.pose.position.z = poses[i].position.z();
    p.pose.orientation.w = poses[i].orientation.w();
    p.pose.orientation.x = poses[i].orientation.x();
    p.pose.orientation.y = poses[i].orientation.y();
    p.pose.orientation.z = poses[i].orientation.z();
  }
  track.pub.publish(path);
}

}  // namespace romeo
