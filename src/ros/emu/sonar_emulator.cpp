#include "romeo/ros/emu/sonar_emulator.h"

#include "romeo/ros/sim/truth_state.h"

#include <cmath>

#include "romeo/core/devices/sonar_line/sonar_line.h"
#include "romeo/ros/common/serial_params.h"

namespace romeo
{

SonarEmulatorConfig readSonarEmulatorConfig(const ros::NodeHandle& pnh)
{
  SonarEmulatorConfig c;
  c.sonar = readSonarSimConfig(pnh);
  c.port = readEmulatedPortConfig(pnh, 38400);
  return c;
}

std::string sonarLines(const std::vector<float>& ranges)
{
  std::string out;
  for (std::size_t i = 0; i < ranges.size(); ++i)
  {
    const float r = ranges[i];
    out += (std::isinf(r) && r < 0.0f) ? sonar_line::encodeReading(static_cast<int>(i), 0.0) :
                                         sonar_line::encodeReading(static_cast<int>(i), r);
  }
  return out;
}

SonarEmulator::SonarEmulator(ros::NodeHandle nh, ros::NodeHandle pnh, ManagerContext& context,
                             const SonarEmulatorConfig& config, std::vector<Eigen::Isometry3d> mounts,
                             const std::string& log_name)
  : model_(config.sonar.sonar, config.sonar.seed, context.worlds.acquire(config.sonar.world), context.fleet,
           std::move(mounts), config.sonar.robot_id, log_name)
  , line_(pnh, config.port, nullptr, log_name, "sonar ring")
{
  truth_sub_ = nh.subscribe("ground_truth", 20, &SonarEmulator::truthCb, this);
}

void SonarEmulator::truthCb(const nav_msgs::Odometry::ConstPtr& msg)
{
  // Nobody on the line, no casting; the schedule still advances.
  if (!model_.due(truthFromOdometry(*msg)) || !line_.listening())
    return;
  model_.fire(truthFromOdometry(*msg), ranges_);
  line_.send(sonarLines(ranges_));
}

}  // namespace romeo
