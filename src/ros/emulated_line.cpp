#include "romeo/ros/emulated_line.h"

#include "romeo/core/serial_port.h"

namespace romeo
{

EmulatedLine::EmulatedLine(ros::NodeHandle pnh, const EmulatedPortConfig& config, EmulatedPort::Receiver receiver,
                           const std::string& log_name, const std::string& device)
  : pnh_(pnh)
  , config_(config)
  , log_name_(log_name)
  , device_(device)
  , port_(config, std::move(receiver))
  , diagnostics_(pnh, log_name, config.port.empty() ? std::string("pseudo-terminal") : config.port,
                 readDiagnosticPeriod(pnh))
{
  port_.open();
  announce();
  connected_srv_ = pnh_.advertiseService("connected", &EmulatedLine::connectedCb, this);
  diagnostics_.add("line", [this](DiagnosticStatus& s) { lineStatus(s); });
}

void EmulatedLine::lineStatus(DiagnosticStatus& s)
{
  using Level = diagnostic_msgs::DiagnosticStatus;
  const bool plugged = port_.isOpen(), listening = port_.listening();
  const EmulatedPortStats st = port_.stats();
  const std::string slave = port_.slavePath();
  if (!plugged)
    s.summary(Level::WARN, "unplugged (~connected false)");
  else if (st.messages_dropped > dropped_reported_)
    s.summaryf(Level::WARN, "the line cannot keep up at %d baud: %llu messages dropped since the last report",
               port_.baud(), static_cast<unsigned long long>(st.messages_dropped - dropped_reported_));
  else if (!listening)
    s.summary(Level::WARN, "no host has the port open");
  else
    s.summary(Level::OK, "a host has " + slave + " open");
  dropped_reported_ = st.messages_dropped;
  s.add("device", device_);
  s.add("port", config_.port.empty() ? std::string("none (no symlink)") : config_.port);
  s.add("pseudo-terminal", slave.empty() ? std::string("none (unplugged)") : slave);
  s.add("plugged", plugged);
  s.add("host listening", listening);
  s.add("baud", port_.baud());
  s.add("bytes sent", st.bytes_sent);
  s.add("bytes unheard (no host)", st.bytes_unheard);
  s.add("bytes received", st.bytes_received);
  s.add("bytes garbled (baud mismatch)", st.bytes_garbled);
  s.add("messages dropped", st.messages_dropped);
  s.add("queue limit", config_.queue_limit);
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
