// The ROS side of one vehicle's collision check (simulation only): the core Collider stepped with the
// model, and its reports. Composed by MotionSimulator, whose step() hands it each physics step.
// Topics (robot namespace): collision (romeo/Collision, at each contact's begin and end), clearance
// (romeo/Clearance, every control period), collision_markers (visualization_msgs/MarkerArray, latched: a
// red sphere at each contact point with its impact speed); service clear_collision (std_srvs/Trigger:
// releases a latch). Diagnostics "<nodelet>: collision": ERROR while in contact. One ROS_ERROR per contact.
// Parameters (the motion nodelet's): collision, collision_padding, ground_clearance, clearance_horizon,
// world, unknown_space (docs/parameters.md).
#ifndef ROMEO_ROS_SIM_COLLISION_MONITOR_H
#define ROMEO_ROS_SIM_COLLISION_MONITOR_H

#include <memory>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <visualization_msgs/MarkerArray.h>

#include "romeo/core/collision/collider.h"
#include "romeo/core/common/manager_context.h"
#include "romeo/ros/common/diagnostics.h"
#include "romeo/ros/common/numbered_publisher.h"
#include "romeo/ros/common/params.h"
#include "romeo/ros/common/taken_over_service.h"
#include "romeo/ros/common/urdf_mount.h"

namespace romeo
{

/// What the collision check is configured with.
struct CollisionSetup
{
  CollisionConfig config;
  std::string world;                                ///< OctoMap file; empty: other vehicles only
  UnknownSpace unknown_space = UnknownSpace::Free;  ///< the world's caster policy (its cache key)
  std::shared_ptr<const ObstacleGrid> grid;         ///< the world's columns (loadCollisionWorld)
};

/// Reads collision, collision_padding, ground_clearance (absent: the box's underside), clearance_horizon,
/// world and unknown_space from the motion nodelet's private namespace; throws ConfigError naming them.
CollisionSetup readCollisionSetup(const ros::NodeHandle& private_nh);

/// Loads setup's world (shared through the manager's WorldCache) and its obstacle columns for body's band
/// into setup.grid, unless the check is off or there is no world. Before the motion nodelet joins the
/// lockstep: a first load takes a second or more. Throws ConfigError or WorldError naming the file.
void loadCollisionWorld(ManagerContext& context, CollisionSetup& setup, const BodyBox& body);

class CollisionMonitor
{
public:
  /// nh: the robot's namespace; robot_id and body as registered in context.fleet (with setup's padding);
  /// diagnostics: the motion nodelet's (it outlives this); setup.grid loaded (loadCollisionWorld).
  CollisionMonitor(ros::NodeHandle nh, ManagerContext& context, const CollisionSetup& setup,
                   const VehicleConfig& vehicle, const RobotFrames& frames, const std::string& log_name,
                   int robot_id, const BodyBox& body, Diagnostics& diagnostics);

  /// The physics step [stamp - dt, stamp]: steps the model (with the response) and reports.
  void step(VehicleModel& model, const DriveReference& reference, const ros::Time& stamp, double dt);
  /// The vehicle was moved (set_pose): a latch is released; a contact ends at the next step if it is over.
  void teleported();
  /// Every control period: the clearance at stamp.
  void control(const VehicleState& state, const ros::Time& stamp);

private:
  void report(const ContactEvent& e);
  void status(DiagnosticStatus& s);
  bool clearCb(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  std::string what(int other) const;

  const FleetRegistry& fleet_;  ///< names the actors hit (nameOf)
  std::string log_name_, robot_;
  RobotFrames frames_;
  double z_mid_;  ///< m, height the contact points are reported at
  std::unique_ptr<Collider> collider_;
  NumberedPublisher collision_pub_, clearance_pub_;
  ros::Publisher marker_pub_;
  TakenOverService clear_srv_;  // a reset's new monitor takes it over
  visualization_msgs::MarkerArray markers_;
  std::string world_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_COLLISION_MONITOR_H
