// romeo/SensorConsumer: reads every sensor message of one vehicle and reports per simulated second on
// vehicle_counts (sensor_consumer.h); what a planner nodelet per vehicle would cost, for benchmarks.
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_resettable.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/common/numbered_publisher.h"
#include "romeo/ros/common/params.h"
#include "romeo/ros/sim/sensor_consumer.h"

namespace romeo
{

class SensorConsumerNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    reset_ = startResettable(getName(), impl_, managerContext(), [this] {
      // As many sonars as the vehicle's sonar simulator has, unless told.
      int sonars = 8, queue_size = 10000;  // falls behind, catches up: nothing lost
      readParam(getNodeHandle(), "sonar/count", sonars);
      readParam(getPrivateNodeHandle(), "sonars", sonars);
      readParam(getPrivateNodeHandle(), "queue_size", queue_size);
      ros::NodeHandle nh = getNodeHandle();
      pub_ = NumberedPublisher::advertise<ConsumedSecond>(nh, "vehicle_counts", 100);
      return std::make_unique<SensorConsumer>(getNodeHandle(), sonars, queue_size, [this](const CountedSecond& s) {
        pub_.publish(ConsumedSecond::Ptr(new ConsumedSecond(consumedSecondOf(s, 1, ros::WallTime::now().toSec()))));
      });
    });
  }
  NumberedPublisher pub_;
  std::unique_ptr<SensorConsumer> impl_;
  ResetRegistration reset_;  // after impl_: goes first
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::SensorConsumerNodelet, nodelet::Nodelet)
