#include "romeo/ros/emu/dsp3000_emulator.h"

#include "romeo/ros/sim/truth_state.h"

#include <cmath>

#include "romeo/ros/common/serial_params.h"

namespace romeo
{

Dsp3000EmulatorConfig readDsp3000EmulatorConfig(const ros::NodeHandle& pnh)
{
  Dsp3000EmulatorConfig c;
  c.gyro = readGyroSimulatorConfig(pnh);
  c.port = readEmulatedPortConfig(pnh, 38400);
  return c;
}

Dsp3000Emulator::Dsp3000Emulator(ros::NodeHandle nh, ros::NodeHandle pnh, const Dsp3000EmulatorConfig& config,
                                 const Eigen::Isometry3d& mount, const std::string& log_name)
  : config_(config)
  , model_(config.gyro, mount, log_name)
  , line_(pnh, config.port, [this](const char* d, std::size_t n) { commands(d, n); }, log_name,
          "KVH DSP-3000 gyro")
{
  truth_sub_ = nh.subscribe("ground_truth", 100, &Dsp3000Emulator::truthCb, this, ros::TransportHints().tcpNoDelay());
}

void Dsp3000Emulator::commands(const char* data, std::size_t size)
{
  std::lock_guard<std::mutex> lock(mutex_);
  for (dsp3000::Command c : commands_.feed(data, size))
    device_.command(c);
}

void Dsp3000Emulator::truthCb(const nav_msgs::Odometry::ConstPtr& msg)
{
  const double period = model_.model().period();
  for (const GyroSample& s : model_.update(truthFromOdometry(*msg)))
  {
    std::string line;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      line = device_.line(s.rate_z * 180.0 / M_PI, period, true);
    }
    line_.send(std::move(line));
  }
}

}  // namespace romeo
