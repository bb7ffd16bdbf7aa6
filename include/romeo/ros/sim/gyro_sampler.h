// The gyro model driven by the simulation's heartbeat, shared by the gyro simulator (which publishes
// its samples) and the DSP-3000 emulator (which writes them onto a serial line): ground_truth -> the
// true rate about the sensing axis (the URDF mount's z) -> core GyroModel -> samples at their epochs.
// A non-finite message is skipped; time going backwards (a restarted simulation) restarts the model.
#ifndef ROMEO_ROS_SIM_GYRO_SAMPLER_H
#define ROMEO_ROS_SIM_GYRO_SAMPLER_H

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "romeo/core/noise/gyro_model.h"
#include "romeo/ros/common/model_params.h"
#include "romeo/ros/common/params.h"
#include "romeo/ros/sim/truth_state.h"

namespace romeo
{

/// Everything the gyro simulator is configured with.
struct GyroSimulatorConfig
{
  GyroConfig gyro;                 ///< the model
  std::string link = "gyro_link";  ///< URDF link of the gyro: mount (its z is the sensing axis) and frame id
  int robot_id = 0;                ///< this vehicle (its truth in the FleetRegistry)
};

/// Reads every parameter (each optional, see config/gyro.yaml) from the private node handle and
/// validates it; throws ConfigError naming the parameter. The model seed comes from `seed` and
/// `robot_id` (readSensorSeed, gyro stream).
GyroSimulatorConfig readGyroSimulatorConfig(const ros::NodeHandle& private_nh);

/// The model fed by ground_truth (see the file comment).
class GyroSampler
{
public:
  /// mount: the gyro in base_link (its z is the sensing axis).
  GyroSampler(const GyroSimulatorConfig& config, const Eigen::Isometry3d& mount, const std::string& log_name);

  /// Feeds one true state; returns the samples due by its stamp, oldest first.
  std::vector<GyroSample> update(const TruthState& truth);

  const GyroModel& model() const { return model_; }

private:
  GyroSimulatorConfig config_;
  Eigen::Vector3d axis_;  ///< the sensing axis (the gyro's z) in base_link axes, unit
  std::string log_name_;
  GyroModel model_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_GYRO_SAMPLER_H
