// The one ROS-side component that publishes the DCX motor controller's data, in simulation
// (MotionSimulator's DcxMeasurementModel) and on the vehicle (DcxDriver, from the controller's feedback).
// Topic, relative to the robot's namespace:
//   dcx  romeo/DcxState, frame <ns>/base_link: measured speed (m/s), curvature (1/m), steering angle
//        (rad), traction and steering encoder counts.
#ifndef ROMEO_ROS_COMMON_DCX_PUBLISHER_H
#define ROMEO_ROS_COMMON_DCX_PUBLISHER_H

#include <string>

#include <ros/ros.h>

#include "romeo/DcxState.h"
#include "romeo/core/vehicle/dcx_measurement.h"
#include "romeo/ros/common/numbered_publisher.h"

namespace romeo
{

/// The message of one measurement.
DcxState dcxStateOf(const ros::Time& stamp, const DcxMeasurement& m, const std::string& frame_id);

/// Advertises `dcx` on nh and publishes measurements on it.
class DcxPublisher
{
public:
  /// frame_id: the vehicle's base frame, e.g. romeo1/base_link.
  DcxPublisher(ros::NodeHandle nh, const std::string& frame_id);

  void publish(const ros::Time& stamp, const DcxMeasurement& m);
  /// Every topic has a subscriber (a replay waiting for its listeners: wait_for_subscribers).
  bool subscribed() const { return pub_.getNumSubscribers() > 0; }

private:
  std::string frame_id_;
  NumberedPublisher pub_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_DCX_PUBLISHER_H
