#include "romeo/ros/guidance/path_follower.h"

#include <chrono>
#include <cmath>
#include <thread>

namespace romeo
{
namespace
{
double yawOf(const geometry_msgs::Quaternion& q)
{
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

ScanRanges rangesOf(const sensor_msgs::LaserScan& scan)
{
  ScanRanges r;
  r.angle_min = scan.angle_min;
  r.angle_increment = scan.angle_increment;
  r.range_min = scan.range_min;
  r.ranges = scan.ranges;
  return r;
}
}  // namespace

PathFollowerConfig readPathFollowerConfig(const ros::NodeHandle& pnh)
{
  PathFollowerConfig c;
  PurePursuitConfig& p = c.pursuit;
  SafetyStopConfig& s = c.safety;
  pnh.param("lookahead_min", p.lookahead_min, p.lookahead_min);
  pnh.param("lookahead_gain", p.lookahead_gain, p.lookahead_gain);
  pnh.param("lookahead_max", p.lookahead_max, p.lookahead_max);
  pnh.param("max_curvature", p.max_curvature, p.max_curvature);
  pnh.param("max_speed", p.max_speed, p.max_speed);
  pnh.param("max_lateral_acceleration", p.max_lateral_acceleration, p.max_lateral_acceleration);
  pnh.param("braking_deceleration", p.braking_deceleration, p.braking_deceleration);
  s.braking_deceleration = p.braking_deceleration;
  pnh.param("goal_tolerance", p.goal_tolerance, p.goal_tolerance);
  pnh.param("search_window", p.search_window, p.search_window);
  pnh.param("speed_lag", p.speed_lag, p.speed_lag);
  pnh.param("safety_stop", c.safety_stop, c.safety_stop);
  pnh.param("stop_margin", s.stop_margin, s.stop_margin);
  pnh.param("half_width", s.half_width, s.half_width);
  pnh.param("corridor_margin", s.corridor_margin, s.corridor_margin);
  pnh.param("front", s.front, s.front);
  pnh.param("laser_x", s.laser_x, s.laser_x);
  pnh.param("laser_y", s.laser_y, s.laser_y);
  pnh.param("laser_yaw", s.laser_yaw, s.laser_yaw);
  pnh.param("period", c.period, c.period);
  pnh.param("lag", c.lag, c.lag);
  pnh.param("tf_timeout", c.tf_timeout, c.tf_timeout);
  pnh.param("join_timeout", c.join_timeout, c.join_timeout);
  pnh.param("map_frame", c.map_frame, c.map_frame);
  c.validate();
  return c;
}

PathFollower::PathFollower(ros::NodeHandle nh, const PathFollowerConfig& config, const std::string& base_frame)
  : config_(config)
  , base_frame_(base_frame)
  , participant_(config.period, config.lag, nh)
  , tf_(nh)
  , pursuit_(config.pursuit)
  , safety_(config.safety)
{
  participant_.subscribe<sensor_msgs::LaserScan>("scan", [this](const sensor_msgs::LaserScan::ConstPtr& m) { scan_ = m; });
  participant_.subscribe<nav_msgs::Odometry>("odom", [this](const nav_msgs::Odometry::ConstPtr& m) { odom_ = m; });
  cmd_ = participant_.advertise<DriveCommand>("cmd", 100);
  participant_.onStep([this](double t) { cmd_.publish(command(t)); });
  // sim_clock/reset: the run starts over at t0; the path stays, the rest of what it knew goes.
  participant_.onReset([this](double t0) { reset(t0); });
  path_sub_ = nh.subscribe("reference_path", 1, &PathFollower::pathCb, this);
}

void PathFollower::pathCb(const nav_msgs::Path::ConstPtr& msg)
{
  if (msg->header.frame_id != config_.map_frame)
  {
    ROS_ERROR("path_follower: a path in frame '%s' ignored: it must be in '%s'", msg->header.frame_id.c_str(),
              config_.map_frame.c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(path_mutex_);
  new_path_ = msg;
  have_path_ = true;
}

bool PathFollower::start()
{
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                               std::chrono::duration<double>(config_.join_timeout));
  while (ros::ok())
  {
    {
      std::lock_guard<std::mutex> lock(path_mutex_);
      if (have_path_)
        break;
    }
    if (std::chrono::steady_clock::now() > deadline)
    {
      ROS_FATAL("path_follower: no path on %s within %.0f s", path_sub_.getTopic().c_str(), config_.join_timeout);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return participant_.join(config_.join_timeout);
}

void PathFollower::reset(double t0)
{
  std::lock_guard<std::mutex> lock(mutex_);
  pursuit_.reset();
  scan_.reset();
  odom_.reset();
  tf_.clear(ros::Time(t0));
}

bool PathFollower::poseInMap(Pose2& pose)
{
  geometry_msgs::TransformStamped map_odom;
  std::string why;
  if (!tf_.lookup(config_.map_frame, odom_->header.frame_id, odom_->header.stamp, config_.tf_timeout, map_odom, why))
  {
    ROS_ERROR_THROTTLE(1.0, "path_follower: no %s -> %s at the odom stamp %.3f s within %.1f s: stopping (%s)",
                       config_.map_frame.c_str(), odom_->header.frame_id.c_str(), odom_->header.stamp.toSec(),
                       config_.tf_timeout, why.c_str());
    return false;
  }
  // map -> base = map -> odom * odom -> base, in the plane.
  const double a = yawOf(map_odom.transform.rotation), ca = std::cos(a), sa = std::sin(a);
  const auto& p = odom_->pose.pose.position;
  pose.x = map_odom.transform.translation.x + ca * p.x - sa * p.y;
  pose.y = map_odom.transform.translation.y + sa * p.x + ca * p.y;
  pose.yaw = a + yawOf(odom_->pose.pose.orientation);
  return true;
}

DriveCommand::Ptr PathFollower::command(double /*t: the helper stamps the command with it*/)
{
  std::lock_guard<std::mutex> lock(mutex_);
  nav_msgs::Path::ConstPtr path;
  {
    std::lock_guard<std::mutex> path_lock(path_mutex_);
    path.swap(new_path_);
  }
  if (path)
  {
    std::vector<Eigen::Vector2d> points;
    for (const auto& ps : path->poses)
      points.emplace_back(ps.pose.position.x, ps.pose.position.y);
    try
    {
      pursuit_.setPath(Polyline(points));
    }
    catch (const std::invalid_argument& e)
    {
      ROS_ERROR("path_follower: path refused: %s", e.what());
    }
  }
  auto cmd = boost::make_shared<DriveCommand>();
  cmd->header.frame_id = base_frame_;
  Pose2 pose;
  if (!pursuit_.hasPath() || !odom_ || !poseInMap(pose))
    return cmd;  // speed 0, straight: nothing to follow yet
  const PursuitCommand pc = pursuit_.command(pose, odom_->twist.twist.linear.x);
  cmd->curvature = pc.curvature;
  cmd->speed = pc.speed;
  if (config_.safety_stop && scan_)
    cmd->speed = safety_.limit(rangesOf(*scan_), pc.curvature, pc.speed);
  return cmd;
}

}  // namespace romeo
