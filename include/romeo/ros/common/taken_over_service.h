// A service of a component that a reset rebuilds (start_component.h): the new component is built while the
// old one still runs, and a process can advertise a name only once, so the new one takes the name over: the
// old one's server is shut down first (it is going; the clock holds while this happens, so no call is lost
// to a running simulation).
#ifndef ROMEO_ROS_COMMON_TAKEN_OVER_SERVICE_H
#define ROMEO_ROS_COMMON_TAKEN_OVER_SERVICE_H

#include <memory>
#include <string>

#include <ros/ros.h>

namespace romeo
{

class TakenOverService
{
public:
  TakenOverService() = default;

  /// nh.advertiseService(name, cb, obj), after shutting down whoever in this process serves that name now.
  template <class T, class MReq, class MRes>
  static TakenOverService advertise(ros::NodeHandle& nh, const std::string& name, bool (T::*cb)(MReq&, MRes&), T* obj)
  {
    const std::string resolved = nh.resolveName(name);
    shutDownHolder(resolved);
    TakenOverService s;
    s.server_ = std::make_shared<ros::ServiceServer>(nh.advertiseService(name, cb, obj));
    hold(resolved, s.server_);
    return s;
  }

private:
  static void shutDownHolder(const std::string& resolved);
  static void hold(const std::string& resolved, const std::shared_ptr<ros::ServiceServer>& server);

  std::shared_ptr<ros::ServiceServer> server_;  ///< the registry holds it weakly: it goes with its owner
};

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_TAKEN_OVER_SERVICE_H
