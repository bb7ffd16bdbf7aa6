#include "romeo/ros/common/params.h"

#include <cmath>
#include <stdexcept>

#include <ros/master.h>
#include <ros/param.h>
#include <ros/xmlrpc_manager.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include "romeo/core/common/config_check.h"

namespace romeo
{
namespace
{

thread_local ParamBatch* t_batch = nullptr;

using XmlRpc::XmlRpcValue;

// What ros::param::get(key, T&) accepts, for a value already fetched (roscpp's param.cpp: a double takes
// an int; an int takes a double, rounded half away from zero as roscpp does).
bool convert(XmlRpcValue& v, double& out)
{
  if (v.getType() == XmlRpcValue::TypeInt)
    out = static_cast<int>(v);
  else if (v.getType() == XmlRpcValue::TypeDouble)
    out = static_cast<double>(v);
  else
    return false;
  return true;
}

bool convert(XmlRpcValue& v, int& out)
{
  if (v.getType() == XmlRpcValue::TypeInt)
    out = static_cast<int>(v);
  else if (v.getType() == XmlRpcValue::TypeDouble)
  {
    double d = static_cast<double>(v);
    d = std::fmod(d, 1.0) < 0.5 ? std::floor(d) : std::ceil(d);
    out = static_cast<int>(d);
  }
  else
    return false;
  return true;
}

bool convert(XmlRpcValue& v, bool& out)
{
  if (v.getType() != XmlRpcValue::TypeBoolean)
    return false;
  out = static_cast<bool>(v);
  return true;
}

bool convert(XmlRpcValue& v, std::string& out)
{
  if (v.getType() != XmlRpcValue::TypeString)
    return false;
  out = static_cast<std::string>(v);
  return true;
}

bool convert(XmlRpcValue& v, std::vector<double>& out)
{
  if (v.getType() != XmlRpcValue::TypeArray)
    return false;
  std::vector<double> r;
  for (int i = 0; i < v.size(); ++i)
  {
    double d = 0.0;
    if (!convert(v[i], d))
      return false;
    r.push_back(d);
  }
  out = r;
  return true;
}

template <typename T>
void readTyped(const ros::NodeHandle& nh, const std::string& name, T& value, const char* type)
{
  T read{};
  ParamBatch* batch = ParamBatch::active();
  const std::string key = batch ? nh.resolveName(name) : std::string();
  if (batch && batch->covers(key))
  {
    XmlRpcValue v;
    if (!batch->lookup(key, v))
      return;
    if (!convert(v, read))
      throw ConfigError(key, std::string("must be of type ") + type);
    value = read;
    return;
  }
  if (!nh.hasParam(name))
    return;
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

ParamBatch::ParamBatch(const std::string& ns) : ns_(ros::names::resolve(ns, false))
{
  while (ns_.size() > 1 && ns_.back() == '/')
    ns_.pop_back();
  if (!t_batch)
  {
    t_batch = this;
    owner_ = true;
  }
}

ParamBatch::~ParamBatch()
{
  if (owner_)
    t_batch = nullptr;
}

ParamBatch* ParamBatch::active()
{
  return t_batch;
}

bool ParamBatch::covers(const std::string& key) const
{
  return ns_.size() > 1 && key.size() > ns_.size() + 1 && key.compare(0, ns_.size(), ns_) == 0 &&
         key[ns_.size()] == '/';
}

void ParamBatch::set(const std::string& name, const XmlRpcValue& value)
{
  overrides_[name] = value;
}

bool ParamBatch::lookup(const std::string& key, XmlRpcValue& value)
{
  if (!overrides_.empty())
  {
    const auto it = overrides_.find(key.substr(std::min(key.size(), ns_.size() + 1)));
    if (it != overrides_.end())
    {
      value = it->second;
      return true;
    }
  }
  if (!fetched_)
  {
    if (!ros::param::get(ns_, tree_))
      tree_ = XmlRpcValue();  // no such namespace: nothing in it
    fetched_ = true;
  }
  // Down the tree, one name at a time: /romeo3/laser + noise/sigma.
  XmlRpcValue* at = &tree_;
  std::size_t from = ns_.size() + 1;
  while (true)
  {
    const std::size_t slash = key.find('/', from);
    const std::string name = key.substr(from, slash == std::string::npos ? std::string::npos : slash - from);
    if (at->getType() != XmlRpcValue::TypeStruct || !at->hasMember(name))
      return false;
    at = &(*at)[name];
    if (slash == std::string::npos)
      break;
    from = slash + 1;
  }
  value = *at;
  return true;
}

double xmlRpcNumber(XmlRpc::XmlRpcValue& v, const std::string& name)
{
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    return static_cast<int>(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    return static_cast<double>(v);
  throw ConfigError(name, "must be a number");
}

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

void setParams(const std::string& ns, XmlRpc::XmlRpcValue tree)
{
  using XmlRpc::XmlRpcValue;
  XmlRpcValue calls;
  calls.setSize(0);
  std::vector<std::string> names;
  for (auto& kv : tree)
  {
    XmlRpcValue call;
    call["methodName"] = "setParam";
    call["params"][0] = ros::this_node::getName();
    call["params"][1] = ns + "/" + kv.first;
    call["params"][2] = kv.second;
    calls[static_cast<int>(names.size())] = call;
    names.push_back(ns + "/" + kv.first);
  }
  if (names.empty())
    return;
  XmlRpcValue request, response;
  request[0] = calls;  // one argument, the list of calls
  XmlRpc::XmlRpcClient* c =
      ros::XMLRPCManager::instance()->getXMLRPCClient(ros::master::getHost(), ros::master::getPort(), "/");
  const bool sent = c->execute("system.multicall", request, response) && !c->isFault();
  ros::XMLRPCManager::instance()->releaseXMLRPCClient(c);
  if (!sent || response.getType() != XmlRpcValue::TypeArray || response.size() != static_cast<int>(names.size()))
    throw std::runtime_error("could not set the parameters under " + ns + " on the master at " +
                             ros::master::getURI() + " (system.multicall failed)");
  for (int i = 0; i < response.size(); ++i)
  {
    // Each answer is [[code, status, value]], or a fault {faultCode, faultString}.
    XmlRpcValue& r = response[i];
    const bool ok = r.getType() == XmlRpcValue::TypeArray && r.size() == 1 && r[0].getType() == XmlRpcValue::TypeArray &&
                    r[0].size() >= 2 && r[0][0].getType() == XmlRpcValue::TypeInt && static_cast<int>(r[0][0]) == 1;
    if (!ok)
      throw std::runtime_error("the master refused parameter " + names[i] + ": " + r.toXml());
  }
}

}  // namespace romeo
