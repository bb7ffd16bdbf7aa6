#include "romeo/ros/emulated_line.h"

#include "romeo/core/serial_port.h"

namespace romeo
{

EmulatedLine::EmulatedLine(ros::NodeHandle pnh, const EmulatedPortConfig& config, EmulatedPort::Receiver receiver,
                           const std::string& log_name, const std::string& device)
  : pnh_(pnh), config_(config), log_name_(log_name), device_(device), port_(config, std::move(receiver))
{
  port_.open();
  announce();
  connected_srv_ = pnh_.advertiseService("connected", &EmulatedLine::connectedCb, this);
}

EmulatedLine::~EmulatedLine()
{
  connected_srv_.shutdown();  // no service call may arrive while the port goes
}

void EmulatedLine::announce()
{
  const std::string slave = port_.slavePath();
  pnh_.setParam("slave_path", slave);
  const std::string link = config_.port.empty() ? std::string() : " (" + config_.port + ")";
  ROS_INFO("[%s] emulating the %s on %s%s at %d baud", log_name_.c_str(), device_.c_str(), slave.c_str(),
           link.c_str(), config_.baud);
}

void EmulatedLine::send(std::string bytes, int baud_after)
{
  if (port_.send(std::move(bytes), baud_after))
    return;
  std::lock_guard<std::mutex> lock(log_mutex_);
  if (drop_log_.ready(ros::WallTime::now().toSec()))
    ROS_WARN("[%s] the line cannot keep up at %d baud: %llu messages dropped so far", log_name_.c_str(),
             port_.baud(), static_cast<unsigned long long>(port_.stats().messages_dropped));
}

bool EmulatedLine::connectedCb(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res)
{
  try
  {
    if (req.data && !port_.isOpen())
    {
      port_.open();
      announce();
    }
    else if (!req.data && port_.isOpen())
    {
      port_.close();
      pnh_.setParam("slave_path", std::string());
      ROS_WARN("[%s] line unplugged (%s)", log_name_.c_str(), config_.port.c_str());
    }
    res.success = true;
    res.message = req.data ? port_.slavePath() : "unplugged";
  }
  catch (const SerialError& e)
  {
    res.success = false;
    res.message = e.what();
  }
  return true;
}

}  // namespace romeo
