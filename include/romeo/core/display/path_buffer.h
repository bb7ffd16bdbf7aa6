// Display support: a bounded, thinned history of poses (a vehicle's track) for nav_msgs/Path.
// ROS-free; stamps are seconds on the caller's clock, positions metres in the caller's frame.
#ifndef ROMEO_CORE_DISPLAY_PATH_BUFFER_H
#define ROMEO_CORE_DISPLAY_PATH_BUFFER_H

#include <cstddef>
#include <deque>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace romeo
{

/// Parameters of a path recorder (romeo/PathRecorder).
struct PathConfig
{
  int max_poses = 1000;       ///< poses kept per path; the oldest go first (>= 2)
  double min_spacing = 0.25;  ///< m between stored poses (>= 0; 0 keeps every pose)
  double publish_rate = 2.0;  ///< Hz at which the paths are published while someone listens

  /// Throws ConfigError naming max_poses, min_spacing or publish_rate.
  void validate() const;
};

/// One stored pose.
struct PathPose
{
  double stamp = 0.0;                                          ///< s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();          ///< m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// The track of one source. Stored poses are at least min_spacing apart (3-D distance); the newest
/// pose is always the last element (a moving "tip" that is kept once it is min_spacing away from
/// the pose before it), so a drawn path ends exactly at the vehicle.
class PathBuffer
{
public:
  /// config must be valid (PathConfig::validate()).
  explicit PathBuffer(const PathConfig& config);

  /// Offers a pose. Non-finite stamps, positions or orientations are refused (returns false). A
  /// stamp earlier than the newest one (a restarted simulation, a looped bag) clears the track
  /// first. Returns true when the pose is now the tip of the track.
  bool add(const PathPose& pose);
  /// Oldest first; at most max_poses.
  const std::deque<PathPose>& poses() const { return poses_; }
  void clear();

private:
  std::size_t max_poses_;
  double min_spacing_;
  std::deque<PathPose> poses_;
  bool tip_floating_ = false;  ///< the last pose is the tip, closer than min_spacing to the one before
};

}  // namespace romeo

#endif  // ROMEO_CORE_DISPLAY_PATH_BUFFER_H
