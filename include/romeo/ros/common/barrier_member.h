// A nodelet's membership of its manager's StepBarrier: joins on construction, leaves on destruction,
// reports the stamps it has processed. Harmless without a simulated clock (nobody waits on it).
#ifndef ROMEO_ROS_COMMON_BARRIER_MEMBER_H
#define ROMEO_ROS_COMMON_BARRIER_MEMBER_H

#include <functional>
#include <string>

#include <ros/time.h>

#include "romeo/core/time/step_barrier.h"

namespace romeo
{

/// RAII participant; group is the robot namespace (e.g. "/romeo3").
class BarrierMember
{
public:
  BarrierMember(StepBarrier& barrier, const std::string& name, StepBarrier::Role role, const std::string& group)
    : barrier_(barrier), id_(barrier.join(name, role, group))
  {
  }
  ~BarrierMember() { barrier_.leave(id_); }
  BarrierMember(const BarrierMember&) = delete;
  BarrierMember& operator=(const BarrierMember&) = delete;

  /// Everything up to stamp has been processed (and published).
  void report(const ros::Time& stamp) { barrier_.report(id_, stamp.toSec()); }
  /// Producers: be stepped by an in-process clock; handler runs on the clock's thread.
  void onTick(std::function<void(double)> handler) { barrier_.setTickHandler(id_, std::move(handler)); }
  StepBarrier& barrier() const { return barrier_; }

private:
  StepBarrier& barrier_;
  int id_;
};

/// Reports a stamp to a member when it goes out of scope, however the callback returns.
class ScopedReport
{
public:
  ScopedReport(BarrierMember& member, const ros::Time& stamp) : member_(member), stamp_(stamp) {}
  ~ScopedReport() { member_.report(stamp_); }
  ScopedReport(const ScopedReport&) = delete;
  ScopedReport& operator=(const ScopedReport&) = delete;

private:
  BarrierMember& member_;
  ros::Time stamp_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_BARRIER_MEMBER_H
