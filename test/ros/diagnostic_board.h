// /diagnostics as a test sees it: the latest status of every name, and when each arrived (a task's
// "Node starting up" placeholder left out).
#ifndef ROMEO_TEST_ROS_DIAGNOSTIC_BOARD_H
#define ROMEO_TEST_ROS_DIAGNOSTIC_BOARD_H

#include <map>
#include <string>
#include <vector>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>

namespace romeo_test
{

class DiagnosticBoard
{
public:
  explicit DiagnosticBoard(ros::NodeHandle& nh)
  {
    sub_ = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 1000,
                                                          [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
                                                            const double now = ros::WallTime::now().toSec();
                                                            for (const auto& s : m->status)
                                                            {
                                                              if (placeholder(s))
                                                                continue;
                                                              latest_[s.name] = s;
                                                              arrivals_[s.name].push_back(now);
                                                            }
                                                          });
  }
  bool has(const std::string& name) const { return latest_.count(name) > 0; }
  /// The latest status of name (an empty one, level 255, if none came).
  diagnostic_msgs::DiagnosticStatus get(const std::string& name) const
  {
    auto it = latest_.find(name);
    if (it != latest_.end())
      return it->second;
    diagnostic_msgs::DiagnosticStatus none;
    none.level = 255;
    return none;
  }
  /// The latest status of name has level `level` (and, if given, a message containing `text`).
  bool is(const std::string& name, std::uint8_t level, const std::string& text = "") const
  {
    const auto s = get(name);
    return has(name) && s.level == level && s.message.find(text) != std::string::npos;
  }
  /// A value of the latest status ("" if absent).
  std::string value(const std::string& name, const std::string& key) const
  {
    for (const auto& kv : get(name).values)
      if (kv.key == key)
        return kv.value;
    return "";
  }
  /// Wall times (s) at which statuses of name arrived.
  std::vector<double> arrivals(const std::string& name) const
  {
    auto it = arrivals_.find(name);
    return it == arrivals_.end() ? std::vector<double>() : it->second;
  }
  /// Every name seen that starts with prefix.
  std::vector<std::string> names(const std::string& prefix) const
  {
    std::vector<std::string> out;
    for (const auto& kv : latest_)
      if (kv.first.rfind(prefix, 0) == 0)
        out.push_back(kv.first);
    return out;
  }
  /// One line per status, for failure messages.
  std::string dump(const std::string& prefix = "") const
  {
    std::string out;
    for (const auto& kv : latest_)
      if (kv.first.rfind(prefix, 0) == 0)
        out += kv.first + " [" + std::to_string(kv.second.level) + "] " + kv.second.message + " (" +
               kv.second.hardware_id + ")\n";
    return out;
  }

private:
  /// diagnostic_updater's first status of a task, before the task has run: OK, "Node starting up", no
  /// hardware id and no values. Taken as the task's report it would pass a wait for OK.
  static bool placeholder(const diagnostic_msgs::DiagnosticStatus& s)
  {
    return s.message == "Node starting up" && s.values.empty();
  }

  ros::Subscriber sub_;
  std::map<std::string, diagnostic_msgs::DiagnosticStatus> latest_;
  std::map<std::string, std::vector<double>> arrivals_;
};

}  // namespace romeo_test

#endif  // ROMEO_TEST_ROS_DIAGNOSTIC_BOARD_H
