#include "romeo/ros/sim/truth_feed.h"

#include "romeo/ros/common/barrier_member.h"
#include "romeo/ros/common/queue_call.h"

namespace romeo
{
namespace
{
std::uint64_t ownerId(const void* p)
{
  return reinterpret_cast<std::uint64_t>(p);
}
}  // namespace

TruthFeed::TruthFeed(ros::NodeHandle nh, ManagerContext& context, const std::string& name, int robot_id, double period,
                     Callback callback)
  : context_(context)
  , robot_id_(robot_id)
  , callback_(std::move(callback))
  , queue_(nh.getCallbackQueue())
  , member_(context.barrier.reservePeriodic(name, nh.getNamespace(), period, BarrierMember::probe(&queue_)))
{
  // Under this manager's clock the subscription is never used (scheduled() drops it): a component that a
  // reset rebuilds, once the clock runs, does not make one (two master calls per sensor and reset).
  if (!context_.barrier.claimed())
    truth_sub_ = queue_.handle(nh).subscribe("ground_truth", 100, &TruthFeed::truthCb, this,
                                             ros::TransportHints().tcpNoDelay());
  // Last, with member_ already set: the clock may hand out a time (and a worker run it) at once.
  context_.barrier.activate(member_, [this](double t) {
    queueCall(&queue_, ownerId(this), [this, t] {
      context_.barrier.begin(member_, t);
      scheduled(t);
    });
  });
}

TruthFeed::~TruthFeed()
{
  context_.barrier.leave(member_);
  queue_.removeByID(ownerId(this));
}

void TruthFeed::truthCb(const nav_msgs::Odometry::ConstPtr& msg)
{
  if (context_.barrier.claimed())
    return;  // the in-process clock feeds this sensor directly
  callback_(truthFromOdometry(*msg));
}

void TruthFeed::scheduled(double t)
{
  // The subscription is no longer needed: 100 callbacks a second for nothing, per sensor.
  if (truth_sub_)
    truth_sub_.shutdown();
  BodyState s;
  if (context_.fleet.stateAt(robot_id_, t, s))
  {
    TruthState truth;
    truth.stamp = t;
    truth.time = ros::Time(t);
    truth.world_from_base = s.world_from_base;
    truth.linear_velocity_base = Eigen::Vector3d(s.speed, 0.0, 0.0);
    truth.angular_velocity_base = Eigen::Vector3d(0.0, 0.0, s.yaw_rate);
    callback_(truth);
  }
  context_.barrier.finish(member_, t);
}

}  // namespace romeo
