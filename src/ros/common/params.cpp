#include "romeo/ros/common/params.h"

#include "romeo/core/common/config_check.h"

namespace romeo
{
namespace
{

template <typename T>
void readTyped(const ros::NodeHandle& nh, const std::string& name, T& value, const char* type)
{
  if (!nh.hasParam(name))
    return;
  T read{};
  if (!nh.getParam(name, read))
    throw ConfigError(nh.resolveName(name), std::string("must be of type ") + type);
  value = read;
}

void requireFrameName(const std::string& param, const std::string& frame)
{
  requireNonEmpty(param, frame);
  if (frame.front() == '/')
    throw ConfigError(param, "tf2 frame ids must not start with '/' (got '" + frame + "')");
}

// tf2 wants "romeo3/base_link": no leading or trailing '/' around the prefix.
std::string trimmedPrefix(std::string p)
{
  while (!p.empty() && p.front() == '/')
    p.erase(0, 1);
  while (!p.empty() && p.back() == '/')
    p.pop_back();
  return p;
}

}  // namespace

void readParam(const ros::NodeHandle& nh, const std::string& name, double& value)
{
  readTyped(nh, name, value, "double");
}

void readParam(const ros::NodeHandle& nh, const std::string& name, int& value)
{
  readTyped(nh, name, value, "int");
}

void readParam(const ros::NodeHandle& nh, const std::string& name, bool& value)
{
  readTyped(nh, name, value, "bool");
}

void readParam(const ros::NodeHandle& nh, const std::string& name, std::string& value)
{
  readTyped(nh, name, value, "string");
}

void readParam(const ros::NodeHandle& nh, const std::string& name, std::vector<double>& value)
{
  readTyped(nh, name, value, "list of numbers");
}

void readSeed(const ros::NodeHandle& nh, const std::string& name, std::uint64_t& value)
{
  int seed = static_cast<int>(value);
  readParam(nh, name, seed);
  if (seed < 0)
    throw ConfigError(nh.resolveName(name), "must be a non-negative integer");
  value = static_cast<std::uint64_t>(seed);
}

std::string prefixedFrame(const std::string& prefix, const std::string& name)
{
  const std::string p = trimmedPrefix(prefix);
  return p.empty() ? name : p + "/" + name;
}

std::string RobotFrames::frame(const std::string& link) const
{
  return prefixedFrame(prefix, link);
}

RobotFrames RobotFrames::read(const ros::NodeHandle& private_nh)
{
  // The prefix defaults to the nodelet's namespace, so a vehicle started in /romeo3 gets romeo3/...
  // frames without any configuration; an explicit frame_prefix (searched upwards) wins.
  std::string prefix = ros::names::parentNamespace(private_nh.getNamespace());
  std::string key;
  if (private_nh.searchParam("frame_prefix", key))
    readParam(private_nh, key, prefix);
  std::string odom = "odom", base = "base_link";
  RobotFrames frames;
  readParam(private_nh, "world_frame", frames.world);
  readParam(private_nh, "odom_frame", odom);
  readParam(private_nh, "base_frame", base);
  frames.prefix = trimmedPrefix(prefix);
  frames.odom = prefixedFrame(prefix, odom);
  frames.base = prefixedFrame(prefix, base);
  requireFrameName("world_frame", frames.world);
  requireFrameName("odom_frame", frames.odom);
  requireFrameName("base_frame", frames.base);
  return frames;
}

}  // namespace romeo
