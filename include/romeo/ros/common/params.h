// Reading parameters strictly: every read has a default, and a parameter that is present but of the
// wrong type is an error naming it (roscpp's param() would silently fall back to the default).
#ifndef ROMEO_ROS_COMMON_PARAMS_H
#define ROMEO_ROS_COMMON_PARAMS_H

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <ros/names.h>
#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>

namespace romeo
{

/// Parameters in bulk. While a ParamBatch for a namespace exists on a thread, readParam on that thread
/// answers every parameter under that namespace from one copy of it, fetched with one XML-RPC call on the
/// first read, instead of asking the master twice per parameter (has, get): starting a fleet of a thousand
/// vehicles is then not a hundred thousand calls. Parameters elsewhere are asked for as before.
/// startComponent holds one for the nodelet's private namespace while the nodelet starts, so the copy
/// lives only as long as the nodelet's reading of its configuration. Batches nest (the outer one holds).
class ParamBatch
{
public:
  explicit ParamBatch(const std::string& ns);
  ~ParamBatch();
  ParamBatch(const ParamBatch&) = delete;
  ParamBatch& operator=(const ParamBatch&) = delete;

  /// The batch of this thread, or null.
  static ParamBatch* active();
  /// Whether a resolved parameter name is under the batch's namespace.
  bool covers(const std::string& key) const;
  /// The value of a resolved parameter name the batch covers; false when it is absent.
  bool lookup(const std::string& key, XmlRpc::XmlRpcValue& value);
  /// XML-RPC calls made so far (0 or 1).
  int fetches() const { return fetched_ ? 1 : 0; }
  /// Answers the parameter `name` (relative to the namespace) with value instead of the server's: a reset
  /// with a new seed builds a component as a launch with that `seed` would have.
  void set(const std::string& name, const XmlRpc::XmlRpcValue& value);

private:
  bool owner_ = false;
  bool fetched_ = false;
  std::string ns_;  ///< resolved, no trailing '/'
  XmlRpc::XmlRpcValue tree_;
  std::map<std::string, XmlRpc::XmlRpcValue> overrides_;  ///< by name relative to ns_
};

/// Writes each member of tree as the parameter `ns`/<member> (ns resolved, no trailing '/'), all in one
/// request to the master (an XML-RPC system.multicall of one setParam per member): a member replaces what
/// was under its own name, and the namespace's other parameters stay, e.g. those of a guidance node that
/// lives in it, set in the same launch or one started beside. Throws std::runtime_error naming the
/// parameter when the master refuses one, or when it cannot be asked.
void setParams(const std::string& ns, XmlRpc::XmlRpcValue tree);

/// Reads `name` from nh into value (left untouched when absent); throws ConfigError on a wrong type.
void readParam(const ros::NodeHandle& nh, const std::string& name, double& value);
/// An int or a double of a parameter read whole (a list or struct of the fleet file, a script): the
/// value; throws ConfigError(name, "must be a number") for any other type.
double xmlRpcNumber(XmlRpc::XmlRpcValue& value, const std::string& name);
void readParam(const ros::NodeHandle& nh, const std::string& name, int& value);
void readParam(const ros::NodeHandle& nh, const std::string& name, bool& value);
void readParam(const ros::NodeHandle& nh, const std::string& name, std::string& value);
/// A list of numbers (ints are accepted as doubles).
void readParam(const ros::NodeHandle& nh, const std::string& name, std::vector<double>& value);
/// Seeds are non-negative integers on the parameter server (XmlRpc has 32-bit ints only).
void readSeed(const ros::NodeHandle& nh, const std::string& name, std::uint64_t& value);

/// Per-robot tf frame names: `<frame_prefix>/<name>`. frame_prefix is looked up upwards from nh
/// (like robot_state_publisher's tf_prefix) and defaults to the namespace, e.g. "romeo3".
struct RobotFrames
{
  std::string world = "map";  ///< shared world frame (ENU), no prefix
  std::string odom;           ///< e.g. romeo3/odom
  std::string base;           ///< e.g. romeo3/base_link
  std::string prefix;         ///< e.g. romeo3 (empty: no prefix)

  /// The robot's frame for a URDF link, e.g. frame("gps_link") = "romeo3/gps_link".
  std::string frame(const std::string& link) const;

  /// Reads frame_prefix, world_frame, odom_frame, base_frame; throws ConfigError on bad names.
  static RobotFrames read(const ros::NodeHandle& private_nh);
};

/// `prefix/name`, or `name` when the prefix is empty; never a leading '/' (tf2 rejects it).
std::string prefixedFrame(const std::string& prefix, const std::string& name);

}  // namespace romeo

#endif  // ROMEO_ROS_COMMON_PARAMS_H
