#include "romeo/ros/sim/truth_batch_publisher.h"

#include <algorithm>

#include "romeo/core/vehicle/kinematics.h"

namespace romeo
{

TruthBatchPublisher::TruthBatchPublisher(ros::NodeHandle& nh, const std::string& world_frame,
                                         const std::string& base_frame, int steps_per_batch)
  : pub_(NumberedPublisher::advertise<TruthBatch>(nh, "ground_truth_batch", 100))
  , world_frame_(world_frame)
  , base_frame_(base_frame)
  , steps_per_batch_(steps_per_batch)
  , batch_(fresh())
{
}

TruthBatch::Ptr TruthBatchPublisher::fresh() const
{
  TruthBatch::Ptr b(new TruthBatch);
  b->header.frame_id = world_frame_;
  b->child_frame_id = base_frame_;
  const std::size_t n = static_cast<std::size_t>(std::max(1, steps_per_batch_));
  b->stamps.reserve(n);
  b->x.reserve(n);
  b->y.reserve(n);
  b->yaw.reserve(n);
  b->speed.reserve(n);
  b->yaw_rate.reserve(n);
  return b;
}

void TruthBatchPublisher::add(const ros::Time& stamp, const VehicleState& state)
{
  batch_->stamps.push_back(stamp);
  batch_->x.push_back(state.pose.x);
  batch_->y.push_back(state.pose.y);
  batch_->yaw.push_back(rep103YawFromHam(state.pose.theta));
  batch_->speed.push_back(state.speed);
  batch_->yaw_rate.push_back(state.yaw_rate);
}

void TruthBatchPublisher::publish()
{
  if (batch_->stamps.empty())
    return;
  if (pub_.getNumSubscribers() == 0)
  {
    // Nobody listens (every vehicle of a fleet, mostly): its number is used up all the same, and the
    // batch is emptied in place rather than a new one allocated every control period.
    pub_.skip();
    for (auto* v : { &batch_->x, &batch_->y, &batch_->yaw, &batch_->speed, &batch_->yaw_rate })
      v->clear();
    batch_->stamps.clear();
    return;
  }
  batch_->header.stamp = batch_->stamps.back();
  pub_.publish(batch_);  // handed on (zero copy in the manager), so the next batch is a new one
  batch_ = fresh();
}

}  // namespace romeo
