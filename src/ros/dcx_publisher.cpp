#include "romeo/ros/dcx_publisher.h"

namespace romeo
{

DcxState dcxStateOf(const ros::Time& stamp, const DcxMeasurement& m, const std::string& frame_id)
{
  DcxState s;
  s.header.stamp = stamp;
  s.header.frame_id = frame_id;
  s.speed = m.speed;
  s.curvature = m.curvature;
  s.steering_angle = m.steering_angle;
  s.traction_ticks = m.traction_ticks;
  s.steering_ticks = m.steering_ticks;
  return s;
}

DcxPublisher::DcxPublisher(ros::NodeHandle nh, const std::string& frame_id) : frame_id_(frame_id)
{
  pub_ = NumberedPublisher::advertise<DcxState>(nh, "dcx", 50);  // about a second: subscribers elsewhere may stall
}

void DcxPublisher::publish(const ros::Time& stamp, const DcxMeasurement& m)
{
  // A shared pointer, never touched after publish(): zero copy to the odometry in the same manager.
  pub_.publish(DcxState::Ptr(new DcxState(dcxStateOf(stamp, m, frame_id_))));
}

}  // namespace romeo
