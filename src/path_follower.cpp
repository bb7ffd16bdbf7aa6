// `rosrun romeo path_follower` (launch/path_follower.launch): the example guidance, a pure-pursuit path
// follower with a laser safety stop in the lockstep (romeo/ros/guidance/path_follower.h; parameters in
// docs/parameters.md, "path_follower"). Run it in the robot's namespace (__ns:=romeo1).
#include <ros/ros.h>

#include "romeo/core/common/config_check.h"
#include "romeo/ros/guidance/path_follower.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "path_follower");
  ros::NodeHandle nh, pnh("~");
  romeo::PathFollowerConfig config;
  try
  {
    config = romeo::readPathFollowerConfig(pnh);
  }
  catch (const romeo::ConfigError& e)
  {
    ROS_FATAL("path_follower: %s", e.what());
    return 1;
  }
  std::string ns = nh.getNamespace();
  while (!ns.empty() && ns.front() == '/')
    ns.erase(0, 1);
  const std::string base_frame = pnh.param<std::string>("base_frame", ns.empty() ? "base_link" : ns + "/base_link");
  ros::AsyncSpinner spinner(1);  // the global queue: /tf, the path, /clock (the helper has its own thread)
  spinner.start();
  romeo::PathFollower follower(nh, config, base_frame);
  if (!follower.start())
    return 1;
  ros::waitForShutdown();
  return 0;
}
