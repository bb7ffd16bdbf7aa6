// ground_truth_batch (romeo/TruthBatch): every physics step's true state of one vehicle, one message per
// control period instead of one per step, for a subscriber outside the manager that records every step
// (the scenario runner: with an Odometry message per step over TCP, rospy's and the manager's cost per
// message made a seed some 10-20 % dearer; docs/performance.md). Samples are gathered whether anyone
// listens or not, so that a batch holds the same steps whenever its subscriber came; published only to
// subscribers.
// Units: s, m, rad, m/s, rad/s; pose of the base frame in the world frame, yaw REP-103.
#ifndef ROMEO_ROS_SIM_TRUTH_BATCH_PUBLISHER_H
#define ROMEO_ROS_SIM_TRUTH_BATCH_PUBLISHER_H

#include <string>

#include <ros/ros.h>

#include "romeo/core/vehicle/vehicle_model.h"
#include "romeo/ros/common/numbered_publisher.h"
#include <romeo/TruthBatch.h>

namespace romeo
{

/// Not thread-safe: add() and publish() from the vehicle's step (one thread at a time).
class TruthBatchPublisher
{
public:
  /// Advertises ground_truth_batch in nh's namespace; steps_per_batch reserves room (the control period's).
  TruthBatchPublisher(ros::NodeHandle& nh, const std::string& world_frame, const std::string& base_frame,
                      int steps_per_batch);
  /// The state at stamp, after the step (what ground_truth stamped stamp carries).
  void add(const ros::Time& stamp, const VehicleState& state);
  /// The steps added since the last call, as one message (if anyone subscribes); starts the next batch.
  void publish();

private:
  TruthBatch::Ptr fresh() const;

  NumberedPublisher pub_;
  std::string world_frame_, base_frame_;
  int steps_per_batch_;
  TruthBatch::Ptr batch_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_TRUTH_BATCH_PUBLISHER_H
