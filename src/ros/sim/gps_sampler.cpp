#include "romeo/ros/sim/gps_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <cmath>
#include <stdexcept>

#include "romeo/core/common/config_check.h"
#include "romeo/ros/common/sensor_seed.h"
#include "romeo/ros/sim/truth_state.h"

namespace romeo
{
namespace
{

// An override of a profile figure: absent leaves the profile's value (std::nullopt).
void readOptional(const ros::NodeHandle& pnh, const std::string& name, std::optional<double>& value)
{
  if (!pnh.hasParam(name))
    return;
  double v = 0.0;
  readParam(pnh, name, v);
  value = v;
}

bool numberOf(const XmlRpc::XmlRpcValue& v, double& out)
{
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    out = static_cast<const double&>(v);
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    out = static_cast<const int&>(v);
  else
    return false;
  return true;
}

GpsOutage parseOutage(const XmlRpc::XmlRpcValue& v, const std::string& name)
{
  GpsOutage o;
  bool ok = false;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeArray && v.size() == 2)
    ok = numberOf(v[0], o.start_s) && numberOf(v[1], o.end_s);
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeStruct && v.size() == 2 && v.hasMember("start") &&
           v.hasMember("end"))
    ok = numberOf(v["start"], o.start_s) && numberOf(v["end"], o.end_s);
  if (!ok)
    throw ConfigError(name, "must be [start, end] or {start: s, end: e}, in seconds");
  return o;
}

}  // namespace

std::vector<GpsOutage> parseOutages(const XmlRpc::XmlRpcValue& value, const std::string& param)
{
  if (value.getType() != XmlRpc::XmlRpcValue::TypeArray)
    throw ConfigError(param, "must be a list of [start, end] pairs (seconds), e.g. [[30, 45], [120, 150]]");
  std::vector<GpsOutage> outages;
  for (int i = 0; i < value.size(); ++i)
    outages.push_back(parseOutage(value[i], param + "[" + std::to_string(i) + "]"));
  return outages;
}

GpsConfig shiftedOutages(const GpsConfig& config, double t0)
{
  GpsConfig c = config;
  for (GpsOutage& o : c.outages)
  {
    o.start_s += t0;
    o.end_s += t0;
  }
  return c;
}

GpsSimulatorConfig readGpsSimulatorConfig(const ros::NodeHandle& pnh)
{
  GpsSimulatorConfig c;
  GpsConfig& g = c.gps;
  readParam(pnh, "datum_lat", g.datum.lat_deg);
  readParam(pnh, "datum_lon", g.datum.lon_deg);
  readParam(pnh, "datum_alt", g.datum.alt_m);
  readParam(pnh, "rate_hz", g.rate_hz);
  readParam(pnh, "latency_s", g.latency_s);
  std::string profile = gpsProfileName(g.profile);
  readParam(pnh, "profile", profile);
  g.profile = gpsProfileFromName(profile, "profile");
  readOptional(pnh, "white_sigma_h", g.white_sigma_h);
  readOptional(pnh, "white_sigma_v", g.white_sigma_v);
  readOptional(pnh, "gm_sigma_h", g.gm_sigma_h);
  readOptional(pnh, "gm_sigma_v", g.gm_sigma_v);
  readOptional(pnh, "gm_tau_h", g.gm_tau_h);
  readOptional(pnh, "gm_tau_v", g.gm_tau_v);
  readParam(pnh, "gm_start_steady_state", g.gm_start_steady_state);
  readParam(pnh, "vel_sigma_h", g.vel_sigma_h);
  readParam(pnh, "vel_sigma_v", g.vel_sigma_v);
  if (pnh.hasParam("outages"))
  {
    XmlRpc::XmlRpcValue outages;
    pnh.getParam("outages", outages);
    g.outages = parseOutages(outages, "outages");
  }
  readParam(pnh, "random_outage_interval_s", g.random_outage_interval_s);
  readParam(pnh, "random_outage_duration_s", g.random_outage_duration_s);
  g.seed = readSensorSeed(pnh, kGpsSeedStream);
  readParam(pnh, "link", c.link);
  readParam(pnh, "robot_id", c.robot_id);
  requireNonEmpty("link", c.link);
  g.validate();
  return c;
}

double feedPeriod(const GpsConfig& g)
{
  // Under the in-process clock the receiver is called at a period that hits both its fix epochs
  // (1/rate_hz) and their release times (+ latency): the greatest common divisor of the two, in ms.
  std::int64_t a = std::llround(1000.0 / g.rate_hz), b = std::llround(1000.0 * g.latency_s);
  if (a <= 0)
    return 0.01;
  while (b != 0)
  {
    const std::int64_t r = a % b;
    a = b;
    b = r;
  }
  return static_cast<double>(std::max<std::int64_t>(a, 1)) / 1000.0;
}

GpsSampler::GpsSampler(const GpsSimulatorConfig& config, const Eigen::Isometry3d& mount,
                             const RobotFrames& frames, const std::string& log_name)
  : config_(config), antenna_(mount.translation()), frames_(frames), log_name_(log_name), model_(config.gps)
{
}

void GpsSampler::restart(double t0)
{
  model_ = GpsModel(shiftedOutages(config_.gps, t0));
  started_ = true;
}

std::vector<GpsFix> GpsSampler::update(const TruthState& truth)
{
  if (!truth.frame_id.empty() && truth.frame_id != frames_.world)
  {
    // The datum anchors the world frame: a truth in another frame would give wrong coordinates.
    ROS_ERROR_THROTTLE(5.0, "[%s] ground_truth in frame '%s', expected '%s': ignored", log_name_.c_str(),
                       truth.frame_id.c_str(), frames_.world.c_str());
    return {};
  }
  const Eigen::Vector3d pos = truth.world_from_base * antenna_;
  const Eigen::Vector3d vel = truth.pointVelocityWorld(antenna_);
  if (!pos.allFinite() || !vel.allFinite())
  {
    // One bad message must not reset the receiver: skip it, the model keeps its state.
    ROS_ERROR_THROTTLE(1.0, "[%s] non-finite ground_truth at %.3f s: ignored", log_name_.c_str(), truth.stamp);
    return {};
  }
  if (!started_)
    restart(truth.stamp);
  try
  {
    return model_.update(truth.stamp, pos, vel);
  }
  catch (const std::invalid_argument& e)
  {
    // Time went backwards (sim time restarted, a bag looped) or jumped too far: start a new run.
    ROS_WARN_THROTTLE(1.0, "[%s] %s: GPS model restarted at %.3f s", log_name_.c_str(), e.what(), truth.stamp);
    restart(truth.stamp);
    return model_.update(truth.stamp, pos, vel);
  }
}

}  // namespace romeo
