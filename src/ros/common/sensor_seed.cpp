#include "romeo/ros/common/sensor_seed.h"

#include "romeo/core/common/random.h"
#include "romeo/ros/common/params.h"

namespace romeo
{

std::uint64_t sensorSeed(std::uint64_t seed, std::uint64_t robot_id, std::uint64_t stream)
{
  // Two SplitMix64 rounds: the robot picks a family of streams, the sensor one stream in it.
  return deriveSeed(deriveSeed(seed, robot_id), stream);
}

std::uint64_t readSensorSeed(const ros::NodeHandle& pnh, std::uint64_t stream)
{
  std::uint64_t seed = 0, robot_id = 0;
  readSeed(pnh, "seed", seed);
  readSeed(pnh, "robot_id", robot_id);
  return sensorSeed(seed, robot_id, stream);
}

}  // namespace romeo
