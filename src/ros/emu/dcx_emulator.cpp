#include "romeo/ros/emu/dcx_emulator.h"

#include "romeo/DriveCommand.h"
#include "romeo/ros/sim/motion_simulator.h"
#include "romeo/ros/common/serial_params.h"

namespace romeo
{

DcxEmulatorConfig readDcxEmulatorConfig(const ros::NodeHandle& pnh)
{
  DcxEmulatorConfig c;
  c.motion = readMotionConfig(pnh);
  c.port = readEmulatedPortConfig(pnh, 115200);
  return c;
}

DcxEmulator::DcxEmulator(ros::NodeHandle nh, ros::NodeHandle pnh, const DcxEmulatorConfig& config,
                         const std::string& log_name)
  : controller_(config.motion.vehicle, config.motion.cmd_timeout)
  , cmd_pub_(nh.advertise<DriveCommand>("hil/cmd", 10))
  , line_(pnh, config.port, [this](const char* d, std::size_t n) { setpoints(d, n); }, log_name,
          "DCX motion controller")
{
  measurement_sub_ = nh.subscribe("hil/dcx", 20, &DcxEmulator::measurementCb, this, ros::TransportHints().tcpNoDelay());
}

void DcxEmulator::setpoints(const char* data, std::size_t size)
{
  std::vector<DriveReference> refs;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::uint64_t errors = parser_.stats().errors();
    const double now = ros::Time::now().toSec();
    for (const dcx::Message& m : parser_.feed(data, size))
      if (const auto* sp = std::get_if<dcx::Setpoint>(&m))
        if (const auto ref = controller_.apply(*sp, now))
          refs.push_back(*ref);
    if (parser_.stats().errors() > errors)
      controller_.rejected();
  }
  // The motors follow at once: the physics gets each set-point as its reference.
  for (const DriveReference& r : refs)
  {
    DriveCommand::Ptr cmd(new DriveCommand);
    cmd->header.stamp = ros::Time::now();
    cmd->speed = r.speed;
    cmd->curvature = r.curvature;
    cmd_pub_.publish(cmd);
  }
}

void DcxEmulator::measurementCb(const DcxState::ConstPtr& msg)
{
  DcxMeasurement m;
  m.speed = msg->speed;
  m.curvature = msg->curvature;
  m.steering_angle = msg->steering_angle;
  m.traction_ticks = msg->traction_ticks;
  m.steering_ticks = msg->steering_ticks;
  std::string line;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double t = msg->header.stamp.toSec();
    if (!started_ || t < start_)
    {
      started_ = true;  // the controller's clock starts with the first measurement (or a restarted simulation)
      start_ = t;
    }
    line = dcx::encodeFeedback(controller_.feedback(m, ros::Time::now().toSec(), t - start_));
  }
  if (!line.empty())
    line_.send(std::move(line));
}

}  // namespace romeo
