// `rosrun romeo lockstep_guidance_cpp`: scripts/lockstep_guidance's exact mode in C++, through the header-only
// client helper (romeo/ros/participation/participant.h), for the participant benchmark and as an example
// (docs/fleets.md, "Guidance in the loop"). It reads its vehicle's scan and odom (~all_sensors: also
// sonar/0..7, gps/fix and gyro) and answers every ~period with a DriveCommand on cmd: ~speed ahead, slower
// when the scan sees something in front, turning towards the more open side, damped by a filter over the
// gyro's and odometry's yaw rates in the order they are handed to it (the Python node's rule, so both drive
// alike). Parameters as the Python node's: ~robot (romeo1),
// ~period, ~lag (0.05 s), ~speed (1.5 m/s), ~delay_min, ~delay_max (wall s slept per answer, ~seed), ~stats
// (JSON file written once simulated time reaches ~stats_at and at shutdown: per input topic the messages
// received, first and last header.seq, gaps), ~join_timeout (60 s).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <thread>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/Range.h>

#include "romeo/DriveCommand.h"
#include "romeo/ros/participation/participant.h"

namespace
{
struct Counts
{
  std::uint64_t received = 0;
  std::int64_t first = -1, last = -1, gaps = 0;
};

class Guidance
{
public:
  explicit Guidance(ros::NodeHandle& pnh)
  {
    pnh.param<std::string>("robot", robot_, "romeo1");
    pnh.param("speed", speed_, 1.5);
    pnh.param("delay_min", delay_min_, 0.0);
    pnh.param("delay_max", delay_max_, 0.0);
    pnh.param("stats_at", stats_at_, 0.0);
    pnh.param<std::string>("stats", stats_path_, "");
    int seed = 0;
    pnh.param("seed", seed, 0);
    random_.seed(static_cast<unsigned>(seed));
  }

  template <class M>
  void count(const std::string& topic, const M& m)
  {
    Counts& c = counts_[topic];
    if (c.last >= 0 && m.header.seq != c.last + 1)
      c.gaps += m.header.seq - c.last - 1;
    if (c.first < 0)
      c.first = m.header.seq;
    c.last = m.header.seq;
    ++c.received;
  }

  /// The command answering t, from the latest scan and odom (scripts/lockstep_guidance's command()).
  romeo::DriveCommand::Ptr command(double t) const
  {
    auto cmd = boost::make_shared<romeo::DriveCommand>();
    cmd->header.frame_id = robot_ + "/base_link";
    double front = 30.0, left = 0.0, right = 0.0;
    if (scan_)
      for (std::size_t i = 0; i < scan_->ranges.size(); ++i)
      {
        const double r = std::isfinite(scan_->ranges[i]) ? scan_->ranges[i] : scan_->range_max;
        const double a = scan_->angle_min + i * scan_->angle_increment;
        if (std::fabs(a) < 0.26)
          front = std::min(front, r);
        else if (a > 0.5 && a < 1.6)
          left += r;
        else if (a > -1.6 && a < -0.5)
          right += r;
      }
    cmd->speed = speed_ * std::min(1.0, std::max(0.2, (front - 2.0) / 8.0));
    cmd->curvature = std::max(-0.3, std::min(0.3, 0.002 * (left - right) - 0.1 * yaw_rate_));
    (void)t;  // the helper stamps it with t
    return cmd;
  }

  void computeTime()
  {
    if (delay_max_ > 0.0)
      std::this_thread::sleep_for(std::chrono::duration<double>(std::uniform_real_distribution<double>(delay_min_, delay_max_)(random_)));
  }

  void writeStats() const
  {
    if (stats_path_.empty())
      return;
    std::ofstream out(stats_path_);
    out << "{";
    bool first = true;
    for (const auto& kv : counts_)
    {
      out << (first ? "" : ", ") << "\"" << kv.first << "\": {\"received\": " << kv.second.received
          << ", \"first_seq\": " << kv.second.first << ", \"last_seq\": " << kv.second.last
          << ", \"gaps\": " << kv.second.gaps << "}";
      first = false;
    }
    out << "}\n";
  }

  std::string robot_;
  double speed_ = 1.5, delay_min_ = 0.0, delay_max_ = 0.0, stats_at_ = 0.0;
  std::string stats_path_;
  std::mt19937 random_;
  void filterYawRate(double z) { yaw_rate_ = 0.7 * yaw_rate_ + 0.3 * z; }
  /// The simulation started over (sim_clock/reset): what it knew of the old run goes.
  void reset()
  {
    scan_.reset();
    yaw_rate_ = 0.0;
  }

  sensor_msgs::LaserScan::ConstPtr scan_;
  double yaw_rate_ = 0.0;  ///< rad/s, filtered over gyro and odom in the order received
  std::map<std::string, Counts> counts_;
  std::atomic<bool> done_{ false };
};

template <class M>
void input(romeo::LockstepParticipant& p, Guidance& g, const std::string& topic,
           std::function<void(const boost::shared_ptr<const M>&)> use = {})
{
  p.subscribe<M>(topic, [&g, topic, use](const boost::shared_ptr<const M>& m) {
    g.count(topic, *m);
    if (use)
      use(m);
  });
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "lockstep_guidance_cpp");
  ros::NodeHandle pnh("~");
  Guidance g(pnh);
  double period = 0.05, lag = 0.05, join_timeout = 60.0;
  bool all_sensors = false;
  pnh.param("period", period, period);
  pnh.param("lag", lag, lag);
  pnh.param("join_timeout", join_timeout, join_timeout);
  pnh.param("all_sensors", all_sensors, false);
  romeo::LockstepParticipant p(period, lag);
  const std::string ns = "/" + g.robot_ + "/";
  input<sensor_msgs::LaserScan>(p, g, ns + "scan", [&g](const sensor_msgs::LaserScan::ConstPtr& m) { g.scan_ = m; });
  input<nav_msgs::Odometry>(p, g, ns + "odom",
                            [&g](const nav_msgs::Odometry::ConstPtr& m) { g.filterYawRate(m->twist.twist.angular.z); });
  if (all_sensors)
  {
    for (int i = 0; i < 8; ++i)
      input<sensor_msgs::Range>(p, g, ns + "sonar/" + std::to_string(i));
    input<sensor_msgs::NavSatFix>(p, g, ns + "gps/fix");
    input<sensor_msgs::Imu>(p, g, ns + "gyro",
                            [&g](const sensor_msgs::Imu::ConstPtr& m) { g.filterYawRate(m->angular_velocity.z); });
  }
  auto cmd = p.advertise<romeo::DriveCommand>(ns + "cmd", 100);
  p.onStep([&](double t) {
    const auto c = g.command(t);  // from what it has now; then the time it takes
    g.computeTime();
    cmd.publish(c);
    if (g.stats_at_ > 0.0 && t >= g.stats_at_ - 1e-9 && !g.done_.exchange(true))
      g.writeStats();
  });
  p.onReset([&g](double) { g.reset(); });
  ros::AsyncSpinner spinner(1);  // the node's own queue (/clock, rosout): the helper has its own thread
  spinner.start();
  if (!p.join(join_timeout))
    return 1;
  ros::waitForShutdown();
  g.writeStats();
  return 0;
}
