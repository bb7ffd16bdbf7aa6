// Simulation only: broadcasts map -> <ns>/odom such that <ns>/base_link lands on the true pose, so rviz
// (fixed frame `map`) shows where the vehicle really is while odom -> base_link stays the dead
// reckoning. It plays the part a perfect localiser would play under REP-105.
#ifndef ROMEO_ROS_GROUND_TRUTH_TF_H
#define ROMEO_ROS_GROUND_TRUTH_TF_H

#include <map>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_ros/transform_broadcaster.h>

namespace romeo
{

/// Pairs ground_truth and odom messages of the same stamp and publishes map -> odom.
class GroundTruthTf
{
public:
  explicit GroundTruthTf(ros::NodeHandle nh);

private:
  void truthCb(const nav_msgs::Odometry::ConstPtr& msg);
  void odomCb(const nav_msgs::Odometry::ConstPtr& msg);
  void match(const ros::Time& stamp);

  std::map<ros::Time, nav_msgs::Odometry::ConstPtr> truth_, odom_;
  ros::Subscriber truth_sub_, odom_sub_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_GROUND_TRUTH_TF_H
