#include "contract_probe.h"

#include <regex>
#include <sstream>

#include <ros/master.h>

namespace romeo_test
{

std::string normalised(const std::string& name, const std::string& ns)
{
  const std::string bare = ns.substr(1);  // "romeo21"
  std::string s = std::regex_replace(name, std::regex("^/" + bare + "(/|$)"), "<ns>$1");
  return std::regex_replace(s, std::regex("^" + bare + "/"), "<ns>/");
}

std::string Contract::yaml() const
{
  std::ostringstream y;
  y << "topics:\n";
  for (const auto& t : types)
  {
    y << "  " << t.first << ": {type: " << t.second << ", publishers: " << publishers.at(t.first) << ", frames: [";
    if (frames.count(t.first))
      for (const std::string& f : frames.at(t.first))
        y << "'" << f << "', ";
    y << "]}\n";
  }
  y << "inputs: [";
  for (const std::string& i : inputs)
    y << i << ", ";
  y << "]\ntf:\n";
  for (const std::string& e : tf)
    y << "  - '" << e << "'\n";
  y << "odom: {x: " << odom_x << ", y: " << odom_y << ", var_x: " << odom_var_x << ", var_y: " << odom_var_y << "}\n";
  y << "gps_at_rest: {east: " << gps_e << ", north: " << gps_n << ", var: " << gps_var << "}\n";
  y << "truth: {x: " << truth_x << ", y: " << truth_y << "}\n";
  return y.str();
}

FrameRecorder::FrameRecorder(ros::NodeHandle& nh, const std::string& ns) : nh_(nh), ns_(ns)
{
  for (const char* t : { "/tf", "/tf_static" })
    subs_.push_back(nh_.subscribe<tf2_msgs::TFMessage>(t, 100, [this](const tf2_msgs::TFMessage::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& tr : m->transforms)
      {
        const std::string p = normalised(tr.header.frame_id, ns_), c = normalised(tr.child_frame_id, ns_);
        if (p.rfind("<ns>", 0) == 0 || c.rfind("<ns>", 0) == 0)
          tf_.insert(p + " -> " + c);
      }
    }));
}

void FrameRecorder::add(const std::string& topic, const std::string& frame)
{
  std::lock_guard<std::mutex> lock(mutex_);
  frames_[normalised(topic, ns_)].insert(normalised(frame, ns_));
}

template <typename Msg>
void FrameRecorder::subscribe(const std::string& topic)
{
  subs_.push_back(nh_.subscribe<Msg>(topic, 20, [this, topic](const typename Msg::ConstPtr& m) {
    add(topic, m->header.frame_id);
  }));
}

template <>
void FrameRecorder::subscribe<nav_msgs::Odometry>(const std::string& topic)
{
  subs_.push_back(nh_.subscribe<nav_msgs::Odometry>(topic, 20, [this, topic](const nav_msgs::Odometry::ConstPtr& m) {
    add(topic, m->header.frame_id);
    add(topic, "child:" + normalised(m->child_frame_id, ns_));
  }));
}

bool FrameRecorder::watch(const std::string& topic, const std::string& type)
{
  if (!watched_.insert(topic).second)
    return true;
  if (type == "nav_msgs/Odometry")
    subscribe<nav_msgs::Odometry>(topic);
  else if (type == "sensor_msgs/NavSatFix")
    subscribe<sensor_msgs::NavSatFix>(topic);
  else if (type == "geometry_msgs/TwistWithCovarianceStamped")
    subscribe<geometry_msgs::TwistWithCovarianceStamped>(topic);
  else if (type == "sensor_msgs/Imu")
    subscribe<sensor_msgs::Imu>(topic);
  else if (type == "sensor_msgs/LaserScan")
    subscribe<sensor_msgs::LaserScan>(topic);
  else if (type == "sensor_msgs/Range")
    subscribe<sensor_msgs::Range>(topic);
  else if (type == "sensor_msgs/JointState")
    subscribe<sensor_msgs::JointState>(topic);
  else if (type == "romeo/DcxState")
    subscribe<romeo::DcxState>(topic);
  else
    return false;
  return true;
}

std::map<std::string, std::set<std::string>> FrameRecorder::frames() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return frames_;
}

std::set<std::string> FrameRecorder::tf() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return tf_;
}

Graph readGraph(const std::string& ns)
{
  Graph g;
  const std::string me = ros::this_node::getName();
  XmlRpc::XmlRpcValue request, response, payload;
  request[0] = me;
  if (!ros::master::execute("getSystemState", request, response, payload, false))
    return g;
  auto inNs = [&](const std::string& t) { return t.rfind(ns + "/", 0) == 0; };
  auto others = [&](XmlRpc::XmlRpcValue& nodes) {
    int n = 0;
    for (int j = 0; j < nodes.size(); ++j)
      n += static_cast<std::string>(nodes[j]) != me;
    return n;
  };
  for (int i = 0; i < payload[0].size(); ++i)
  {
    const std::string t = payload[0][i][0];
    const int n = others(payload[0][i][1]);
    if (inNs(t) && n > 0)
      g.publishers[t] = n;
  }
  for (int i = 0; i < payload[1].size(); ++i)
  {
    const std::string t = payload[1][i][0];
    if (inNs(t) && others(payload[1][i][1]) > 0)
      g.subscribed.insert(t);
  }
  ros::master::V_TopicInfo topics;
  ros::master::getTopics(topics);
  for (const ros::master::TopicInfo& t : topics)
    if (g.publishers.count(t.name))
      g.types[t.name] = t.datatype;
  return g;
}

}  // namespace romeo_test
