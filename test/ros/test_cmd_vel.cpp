// Over ROS (cmd_vel.test): geometry_msgs/Twist on cmd_vel, no adapter. A Twist (v, w) drives the circle of
// radius v / w; reversing keeps the yaw rate's sign; a stop holds the steering and a turn in place is
// refused; the newest of cmd and cmd_vel is in force and the watchdog covers both; garbage in any field
// neither moves the vehicle nor keeps it alive; and the messages teleop_twist_keyboard publishes drive it.
// The tests run in order on one vehicle (robot 11); each starts from where the previous one left it.
#include <cmath>
#include <limits>

#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>

#include "romeo/DcxState.h"
#include "romeo/DriveCommand.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;
using romeo_test::yawOf;

namespace
{
constexpr double kWheelbase = 1.65;
const double kMaxCurvature = std::tan(30.0 * M_PI / 180.0) / kWheelbase;  // config/vehicle.yaml: 0.350 1/m

geometry_msgs::Twist twist(double linear_x, double angular_z)
{
  geometry_msgs::Twist t;
  t.linear.x = linear_x;
  t.angular.z = angular_z;
  return t;
}

class CmdVel : public ::testing::Test
{
protected:
  void SetUp() override
  {
    ASSERT_TRUE(waitFor([&] { return !truth_.empty() && !dcx_.empty() && cmd_vel_.getNumSubscribers() > 0 &&
                                     cmd_.getNumSubscribers() > 0; }, 20.0));
  }

  /// Publishes t on cmd_vel every 50 ms from now on (and once at once).
  void streamTwist(const geometry_msgs::Twist& t)
  {
    twist_ = t;
    mode_ = Mode::Twist;
    publish();
  }
  /// Publishes (speed, curvature) on cmd every 50 ms from now on (and once at once).
  void streamCmd(double speed, double curvature)
  {
    cmd_msg_.speed = speed;
    cmd_msg_.curvature = curvature;
    mode_ = Mode::Cmd;
    publish();
  }
  void stopStreams() { mode_ = Mode::None; }
  double speed() const { return truth_.last().twist.twist.linear.x; }
  double yawRate() const { return truth_.last().twist.twist.angular.z; }
  bool settledAt(double v, double tolerance) const { return std::fabs(speed() - v) < tolerance; }

  /// The highest true speed seen while spinning for `seconds` (an observation, not a wait).
  double peakSpeedOver(double seconds)
  {
    double peak = -1e9;
    waitFor(
        [&] {
          peak = std::max(peak, speed());
          return false;
        },
        seconds);
    return peak;
  }

  ros::NodeHandle nh_{ "romeo11" };
  Recorder<nav_msgs::Odometry> truth_{ nh_, "ground_truth" };
  Recorder<romeo::DcxState> dcx_{ nh_, "dcx" };
  ros::Publisher cmd_vel_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  ros::Publisher cmd_ = nh_.advertise<romeo::DriveCommand>("cmd", 10);

private:
  enum class Mode
  {
    None,
    Twist,
    Cmd
  };
  void publish()
  {
    if (mode_ == Mode::Twist)
      cmd_vel_.publish(twist_);
    else if (mode_ == Mode::Cmd)
      cmd_.publish(cmd_msg_);
  }
  Mode mode_ = Mode::None;
  geometry_msgs::Twist twist_;
  romeo::DriveCommand cmd_msg_;
  ros::WallTimer timer_ = nh_.createWallTimer(ros::WallDuration(0.05), [this](const ros::WallTimerEvent&) { publish(); });
};

TEST_F(CmdVel, ATwistTracesTheCircleOfRadiusLinearOverAngular)
{
  const double v = 2.0, w = 0.4, r = v / w;  // 5 m to the left (not 1/w = 2.5 m, nor anything else)
  streamTwist(twist(v, w));
  // Wait until the lags have settled (speed within 1 mm/s), then observe two more seconds.
  ASSERT_TRUE(waitFor([&] { return settledAt(v, 1e-3); }, 20.0)) << speed();
  truth_.clear();
  ASSERT_TRUE(waitFor([&] { return truth_.msgs().size() >= 200; }, 10.0));
  const nav_msgs::Odometry& first = *truth_.msgs().front();
  const double yaw0 = yawOf(first);
  const double cx = first.pose.pose.position.x - r * std::sin(yaw0);
  const double cy = first.pose.pose.position.y + r * std::cos(yaw0);
  for (const auto& m : truth_.msgs())
  {
    EXPECT_NEAR(std::hypot(m->pose.pose.position.x - cx, m->pose.pose.position.y - cy), r, 0.01);
    EXPECT_NEAR(m->twist.twist.angular.z, w, 1e-3);  // the vehicle's yaw rate is the Twist's
  }
  // The controller's view: curvature w / v = 0.2 1/m, steering left.
  EXPECT_NEAR(dcx_.last().curvature, w / v, 0.005);
  EXPECT_GT(dcx_.last().steering_angle, 0.0);
}

TEST_F(CmdVel, ReversingKeepsTheYawRateAndSteersTheOtherWay)
{
  // Backing up with angular.z > 0: curvature w / v < 0 (wheels right), and the nose swings left.
  streamTwist(twist(-0.5, 0.1));
  ASSERT_TRUE(waitFor([&] { return settledAt(-0.5, 2e-3); }, 20.0)) << speed();
  truth_.clear();
  ASSERT_TRUE(waitFor([&] { return truth_.msgs().size() >= 100; }, 10.0));
  for (const auto& m : truth_.msgs())
    EXPECT_NEAR(m->twist.twist.angular.z, 0.1, 1e-3) << "counter-clockwise, as angular.z says";
  EXPECT_NEAR(dcx_.last().curvature, -0.2, 0.005);
  EXPECT_LT(dcx_.last().steering_angle, 0.0);
}

TEST_F(CmdVel, AStopHoldsTheSteeringAndATurnInPlaceIsRefused)
{
  const double held = dcx_.last().curvature;  // -0.2 from the previous test
  streamTwist(twist(0.0, 0.0));
  ASSERT_TRUE(waitFor([&] { return settledAt(0.0, 0.005); }, 15.0)) << speed();
  EXPECT_NEAR(dcx_.last().steering_angle, std::atan(held * kWheelbase), 0.01) << "the wheels swung at the stop";

  // A car cannot turn in place: linear.x 0 with angular.z 0.5 leaves it standing, the steering held
  // (not swung to full lock, not straightened).
  const double x0 = truth_.last().pose.pose.position.x, y0 = truth_.last().pose.pose.position.y;
  const double yaw0 = yawOf(truth_.last());
  streamTwist(twist(0.0, 0.5));
  dcx_.clear();
  romeo_test::spinFor(1.5);
  ASSERT_FALSE(dcx_.empty());
  for (const auto& m : dcx_.msgs())
    EXPECT_NEAR(m->curvature, held, 0.005);
  EXPECT_LT(std::hypot(truth_.last().pose.pose.position.x - x0, truth_.last().pose.pose.position.y - y0), 0.01);
  EXPECT_NEAR(yawOf(truth_.last()), yaw0, 0.002);
  EXPECT_LT(std::fabs(speed()), 0.005);
}

TEST_F(CmdVel, TheNewestOfCmdAndCmdVelIsInForceAndTheWatchdogCoversBoth)
{
  // On cmd at 1 m/s; then one Twist at 2 m/s, 0.1 s after the last cmd (fresh for another 0.4 s): it
  // takes over at once, so the vehicle speeds up for its 0.5 s (to about 1.4 m/s) before the watchdog
  // stops it. Were cmd to win while fresh, the peak would stay at 1 m/s.
  streamCmd(1.0, 0.0);
  ASSERT_TRUE(waitFor([&] { return settledAt(1.0, 0.01); }, 15.0)) << speed();
  stopStreams();
  romeo_test::spinFor(0.1);
  cmd_vel_.publish(twist(2.0, 0.0));
  EXPECT_GT(peakSpeedOver(1.5), 1.2) << "the Twist did not take over from a fresh cmd";
  // The Twist is under the watchdog too: no more commands, the vehicle comes to rest.
  ASSERT_TRUE(waitFor([&] { return settledAt(0.0, 0.01); }, 12.0)) << "cmd_vel escaped the watchdog: " << speed();

  // And the other way round: a DriveCommand after a fresh Twist stream takes over at once.
  streamTwist(twist(1.0, 0.0));
  ASSERT_TRUE(waitFor([&] { return settledAt(1.0, 0.01); }, 15.0)) << speed();
  stopStreams();
  romeo_test::spinFor(0.1);
  romeo::DriveCommand c;
  c.speed = 2.0;
  cmd_.publish(c);
  EXPECT_GT(peakSpeedOver(1.5), 1.2) << "the cmd did not take over from a fresh cmd_vel";
  ASSERT_TRUE(waitFor([&] { return settledAt(0.0, 0.01); }, 12.0)) << speed();
}

TEST_F(CmdVel, GarbageInAnyFieldNeitherMovesTheVehicleNorKeepsItAlive)
{
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  // Each with a NaN or Inf somewhere, two of them with a perfectly good linear.x of 1 m/s.
  std::vector<geometry_msgs::Twist> garbage(4, twist(1.0, 0.1));
  garbage[0].linear.x = nan;
  garbage[1].angular.z = inf;
  garbage[2].linear.y = nan;
  garbage[3].angular.x = -inf;
  ASSERT_TRUE(waitFor([&] { return settledAt(0.0, 0.005); }, 12.0)) << speed();
  const double x0 = truth_.last().pose.pose.position.x, y0 = truth_.last().pose.pose.position.y;
  int sent = 0;
  ros::WallTimer junk = nh_.createWallTimer(ros::WallDuration(0.05), [&](const ros::WallTimerEvent&) {
    cmd_vel_.publish(garbage[sent++ % garbage.size()]);
  });
  ASSERT_TRUE(waitFor([&] { return sent >= 40; }, 10.0));
  EXPECT_LT(std::fabs(speed()), 0.005);
  EXPECT_LT(std::hypot(truth_.last().pose.pose.position.x - x0, truth_.last().pose.pose.position.y - y0), 0.01);
  EXPECT_TRUE(std::isfinite(truth_.last().pose.pose.position.x));

  // Valid Twists still work after it...
  junk.stop();
  streamTwist(twist(1.0, 0.0));
  ASSERT_TRUE(waitFor([&] { return speed() > 0.5; }, 10.0)) << speed();
  // ...and garbage does not feed the watchdog: the vehicle comes to rest under a stream of it.
  stopStreams();
  junk.start();
  ASSERT_TRUE(waitFor([&] { return settledAt(0.0, 0.01); }, 12.0)) << "garbage kept it going: " << speed();
  junk.stop();
}

// What teleop_twist_keyboard (ros-teleop/teleop_twist_keyboard, started with _repeat_rate:=10 in the
// robot's namespace) publishes: geometry_msgs/Twist on cmd_vel, linear = (x, y, z) * speed, angular =
// (0, 0, th * turn), speed 0.5 and turn 1.0 by default; keys as in its moveBindings; anything else stops.
struct Key
{
  char key;
  double x, y, z, th;
};
geometry_msgs::Twist keyboardTwist(const Key& k, double speed = 0.5, double turn = 1.0)
{
  geometry_msgs::Twist t;
  t.linear.x = k.x * speed;
  t.linear.y = k.y * speed;
  t.linear.z = k.z * speed;
  t.angular.x = 0;
  t.angular.y = 0;
  t.angular.z = k.th * turn;
  return t;
}

TEST_F(CmdVel, TeleopTwistKeyboardDrivesIt)
{
  const Key i{ 'i', 1, 0, 0, 0 }, u{ 'u', 1, 0, 0, 1 }, o{ 'o', 1, 0, 0, -1 }, comma{ ',', -1, 0, 0, 0 },
      m{ 'm', -1, 0, 0, -1 }, shift_j{ 'J', 0, 1, 0, 0 }, t{ 't', 0, 0, 1, 0 }, k{ 'k', 0, 0, 0, 0 };
  // i: straight ahead at 0.5 m/s.
  streamTwist(keyboardTwist(i));
  ASSERT_TRUE(waitFor([&] { return settledAt(0.5, 0.01); }, 15.0)) << speed();
  EXPECT_NEAR(yawRate(), 0.0, 1e-3);
  // u: forward and left at 1 rad/s, a 0.5 m radius: beyond the car, so full lock left, 0.175 rad/s.
  streamTwist(keyboardTwist(u));
  ASSERT_TRUE(waitFor([&] { return std::fabs(yawRate() - 0.5 * kMaxCurvature) < 2e-3; }, 10.0)) << yawRate();
  EXPECT_NEAR(dcx_.last().curvature, kMaxCurvature, 0.005);
  // o: full lock right.
  streamTwist(keyboardTwist(o));
  ASSERT_TRUE(waitFor([&] { return std::fabs(yawRate() + 0.5 * kMaxCurvature) < 2e-3; }, 10.0)) << yawRate();
  // J (holonomic, shift): sideways only. Not for a car: linear.x 0 stops it, steering held.
  streamTwist(keyboardTwist(shift_j));
  ASSERT_TRUE(waitFor([&] { return settledAt(0.0, 0.01); }, 12.0)) << speed();
  EXPECT_NEAR(dcx_.last().curvature, -kMaxCurvature, 0.005);
  // t (up, +z): ignored as well.
  streamTwist(keyboardTwist(t));
  romeo_test::spinFor(0.5);
  EXPECT_LT(std::fabs(speed()), 0.01);
  // , : straight back.
  streamTwist(keyboardTwist(comma));
  ASSERT_TRUE(waitFor([&] { return settledAt(-0.5, 0.01); }, 15.0)) << speed();
  EXPECT_NEAR(dcx_.last().curvature, 0.0, 0.005);
  // m: back and clockwise (angular.z -1): wheels full left, the nose swings right.
  streamTwist(keyboardTwist(m));
  ASSERT_TRUE(waitFor([&] { return std::fabs(yawRate() + 0.5 * kMaxCurvature) < 2e-3; }, 10.0)) << yawRate();
  // dcx (20 Hz) trails the truth the yaw rate comes from (100 Hz) by up to a control period, in which
  // the steering lag still moves the curvature by ~0.005: wait for the measurement to get there too.
  EXPECT_TRUE(waitFor([&] { return std::fabs(dcx_.last().curvature - kMaxCurvature) < 0.005; }, 2.0))
      << dcx_.last().curvature;
  // k (anything else): stop; and the zero Twist it sends on exit keeps it stopped.
  streamTwist(keyboardTwist(k));
  ASSERT_TRUE(waitFor([&] { return settledAt(0.0, 0.01); }, 12.0)) << speed();
  EXPECT_NEAR(dcx_.last().curvature, kMaxCurvature, 0.005) << "steering held at the stop";
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_cmd_vel");
  return RUN_ALL_TESTS();
}
