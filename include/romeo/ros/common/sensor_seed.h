// Seeds of the simulated sensors' noise streams. One user-facing `seed` (the launch file's) feeds every
// robot and every sensor; each (robot, sensor) pair gets its own stream, so two robots started with the
// same seed do not carry the same GPS error, and the GPS and gyro of one robot are independent.
#ifndef ROMEO_ROS_COMMON_SENSOR_SEED_H
#define ROMEO_ROS_COMMON_SENSOR_SEED_H

#include <cstdint>

#include <ros/node_handle.h>

namespace romeo
{

/// Stream index of each simulated sensor.
constexpr std::uint64_t kDcxSeedStream = 0;
constexpr std::uint64_t kGpsSeedStream = 1;
constexpr std::uint64_t kGyroSeedStream = 2;
constexpr std::uint64_t kLaserSeedStream = 3;
constexpr std::uint64_t kSonarSeedStream = 4;

/// deriveSeed(deriveSeed(seed, robot_id), stream): the model seed of one sensor of one robot.
std::uint64_t sensorSeed(std::uint64_t seed, std::uint64_t robot_id, std::uint64_t stream);

/// Reads `seed` and `robot_id` (non-negative ints, default 0) from the private node handle and returns
/// sensorSeed(); throws ConfigError naming the parameter on a wrong type or a negative value.
std::uint64_t readSensorSeed(const ros::NodeHandle& private_nh, std::uint64_t stream);

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_SENSOR_SEED_H
