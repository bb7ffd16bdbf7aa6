// The example guidance (`rosrun romeo path_follower`, launch/path_follower.launch): a pure-pursuit follower of
// a nav_msgs/Path in the map frame, in its own process and in the lockstep through the exact-participation
// helper (romeo/ros/participation/participant.h), as a user's guidance is. Inputs scan and odom, output
// cmd (romeo/DriveCommand: speed m/s, curvature 1/m) every `period`; the path comes latched on
// reference_path; the pose in map is map -> odom from tf at the odom message's stamp (StampedTf: the same
// bits whenever /tf arrived) composed with the odometry's pose. Topics relative to the node's namespace (the
// robot's, e.g. /romeo1).
#ifndef ROMEO_ROS_GUIDANCE_PATH_FOLLOWER_H
#define ROMEO_ROS_GUIDANCE_PATH_FOLLOWER_H

#include <mutex>
#include <string>

#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include "romeo/DriveCommand.h"
#include "romeo/core/guidance/path_follower_config.h"
#include "romeo/ros/guidance/stamped_tf.h"
#include "romeo/ros/participation/participant.h"

namespace romeo
{

/// Reads the node's private parameters (defaults: PathFollowerConfig's) and validates them; throws
/// ConfigError naming the parameter.
PathFollowerConfig readPathFollowerConfig(const ros::NodeHandle& pnh);

class PathFollower
{
public:
  /// nh: the robot's namespace (topics), on the global callback queue, which another thread spins (tf and
  /// the path arrive there); base_frame: the frame_id of the commands.
  PathFollower(ros::NodeHandle nh, const PathFollowerConfig& config, const std::string& base_frame);

  /// Waits for a path (up to join_timeout), then joins the lockstep; false after a FATAL saying why.
  bool start();

  /// Back to the start of a run: progress 0 on the same path, no scan or odom yet, tf forgotten. What the
  /// participation helper's reset callback calls when the simulation is reset.
  void reset(double t0);

  /// The command answering t (s): from the latest scan and odom handed over up to t.
  DriveCommand::Ptr command(double t);

private:
  void pathCb(const nav_msgs::Path::ConstPtr& msg);
  bool poseInMap(Pose2& pose);

  PathFollowerConfig config_;
  std::string base_frame_;
  LockstepParticipant participant_;
  LockstepParticipant::Output<DriveCommand> cmd_;
  StampedTf tf_;
  PurePursuit pursuit_;
  SafetyStop safety_;
  ros::Subscriber path_sub_;

  std::mutex path_mutex_;              ///< new_path_, have_path_: between the path's thread and the helper's
  nav_msgs::Path::ConstPtr new_path_;  ///< taken at the next step
  bool have_path_ = false;
  std::mutex mutex_;  ///< the rest: steps and reset (the step may wait for tf: never held by the tf thread)
  sensor_msgs::LaserScan::ConstPtr scan_;
  nav_msgs::Odometry::ConstPtr odom_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_GUIDANCE_PATH_FOLLOWER_H
