// `rosrun romeo teleop` in a pseudo-terminal: the keys change the command within the limits read from
// the robot's motion parameters, the command repeats at a steady rate and moves the simulated vehicle,
// and q, Ctrl+C or SIGTERM end it with status 0 and the terminal restored. Bounded waits only.
#include <fcntl.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/DriveCommand.h"
#include "test_helpers.h"

using romeo_test::Recorder;
using romeo_test::waitFor;

namespace
{

/// The teleop running on the slave side of a pty; the test holds the master side.
class TeleopProcess
{
public:
  explicit TeleopProcess(int robot_id)
  {
    pid_ = forkpty(&master_, nullptr, nullptr, nullptr);
    if (pid_ == 0)
    {
      const std::string id = "_robot_id:=" + std::to_string(robot_id);
      execl(TELEOP_PATH, TELEOP_PATH, id.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    if (master_ >= 0)
      fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
  }
  ~TeleopProcess()
  {
    if (pid_ > 0 && !exited_)
    {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (master_ >= 0)
      close(master_);
  }
  bool started() const { return pid_ > 0 && master_ >= 0; }
  void type(const std::string& keys) { ASSERT_EQ(write(master_, keys.data(), keys.size()), static_cast<ssize_t>(keys.size())); }
  void signal(int sig) { kill(pid_, sig); }

  /// Everything the teleop has written to its terminal so far.
  const std::string& screen()
  {
    char buf[512];
    ssize_t n;
    while ((n = read(master_, buf, sizeof buf)) > 0)
      screen_.append(buf, static_cast<std::size_t>(n));
    return screen_;
  }
  bool shows(const std::string& text) { return screen().find(text) != std::string::npos; }

  /// Waits (bounded) for the process to end; true with its exit status when it did.
  bool waitExit(double timeout_s, int& status)
  {
    const bool done = waitFor(
        [&] {
          screen();  // keep draining the terminal so the teleop never blocks on output
          if (!exited_ && waitpid(pid_, &status_, WNOHANG) == pid_)
            exited_ = true;
          return exited_;
        },
        timeout_s);
    screen();
    status = status_;
    return done;
  }

  /// The terminal settings now (the pty master shares them with the slave).
  termios settings() const
  {
    termios t{};
    tcgetattr(master_, &t);
    return t;
  }

private:
  pid_t pid_ = -1;
  int master_ = -1;
  bool exited_ = false;
  int status_ = 0;
  std::string screen_;
};

bool cooked(const termios& t)
{
  return (t.c_lflag & ICANON) && (t.c_lflag & ECHO) && (t.c_lflag & ISIG);
}

class Teleop : public ::testing::Test
{
protected:
  ros::NodeHandle nh_;
};

TEST_F(Teleop, KeysStepTheCommandWithinTheRobotsLimitsAtASteadyRate)
{
  Recorder<romeo::DriveCommand> cmd(nh_, "/romeo8/cmd");
  TeleopProcess teleop(8);
  ASSERT_TRUE(teleop.started());
  ASSERT_TRUE(waitFor([&] { return !cmd.empty() && teleop.shows("space"); }, 20.0)) << teleop.screen();
  EXPECT_TRUE(teleop.shows("/romeo8/cmd")) << teleop.screen();
  EXPECT_TRUE(teleop.shows("up to +1.00 m/s")) << "limit from /romeo8/motion/max_speed:\n" << teleop.screen();
  EXPECT_FALSE(cooked(teleop.settings())) << "the teleop reads the terminal raw";
  EXPECT_EQ(cmd.last().speed, 0.0);

  // Three steps of 0.5 m/s, clamped at the robot's max_speed of 1.0 m/s (not the default 5).
  teleop.type("www");
  ASSERT_TRUE(waitFor([&] { return cmd.last().speed == 1.0; }, 5.0)) << cmd.last().speed;
  // Arrow keys too; |curvature| <= tan(0.2) / 1.65 (max_steering_angle and the default wheelbase).
  const double k = std::tan(0.2) / 1.65;
  teleop.type("\x1b[D\x1b[D\x1b[D");
  ASSERT_TRUE(waitFor([&] { return std::fabs(cmd.last().curvature - k) < 1e-9; }, 5.0)) << cmd.last().curvature;
  EXPECT_TRUE(waitFor([&] { return teleop.shows("curvature +0.123 1/m"); }, 5.0)) << teleop.screen();
  // Reverse is limited by min_speed = -0.5 m/s.
  teleop.type("ssssss");
  ASSERT_TRUE(waitFor([&] { return cmd.last().speed == -0.5; }, 5.0)) << cmd.last().speed;
  // Space stops and holds the steering.
  teleop.type(" ");
  ASSERT_TRUE(waitFor([&] { return cmd.last().speed == 0.0; }, 5.0));
  EXPECT_NEAR(cmd.last().curvature, k, 1e-9);

  // The command repeats at 10 Hz while no key is pressed: 20 messages span about 1.9 s.
  cmd.clear();
  const ros::WallTime start = ros::WallTime::now();
  ASSERT_TRUE(waitFor([&] { return cmd.msgs().size() >= 21; }, 10.0));
  const double span = (cmd.msgs()[20]->header.stamp - cmd.msgs()[0]->header.stamp).toSec();
  EXPECT_NEAR(span, 2.0, 0.2) << "20 periods";
  EXPECT_LT((ros::WallTime::now() - start).toSec(), 3.0);

  teleop.type("q");
  int status = -1;
  ASSERT_TRUE(teleop.waitExit(10.0, status));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_TRUE(teleop.shows("bye")) << teleop.screen();
  EXPECT_TRUE(cooked(teleop.settings())) << "terminal not restored";
}

TEST_F(Teleop, CtrlCQuitsAndRestoresTheTerminal)
{
  TeleopProcess teleop(8);
  ASSERT_TRUE(teleop.started());
  ASSERT_TRUE(waitFor([&] { return teleop.shows("space"); }, 20.0)) << teleop.screen();
  teleop.type("\x03");  // Ctrl+C arrives as a byte: the teleop turned ISIG off
  int status = -1;
  ASSERT_TRUE(teleop.waitExit(10.0, status));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_TRUE(cooked(teleop.settings()));
}

TEST_F(Teleop, SigtermQuitsAndRestoresTheTerminal)
{
  TeleopProcess teleop(8);
  ASSERT_TRUE(teleop.started());
  ASSERT_TRUE(waitFor([&] { return teleop.shows("space"); }, 20.0)) << teleop.screen();
  teleop.signal(SIGTERM);
  int status = -1;
  ASSERT_TRUE(teleop.waitExit(10.0, status));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_TRUE(cooked(teleop.settings()));
}

TEST_F(Teleop, KeysMoveTheSimulatedVehicle)
{
  Recorder<nav_msgs::Odometry> truth(nh_, "/romeo7/ground_truth");
  ASSERT_TRUE(waitFor([&] { return !truth.empty(); }, 30.0));
  TeleopProcess teleop(7);
  ASSERT_TRUE(teleop.started());
  ASSERT_TRUE(waitFor([&] { return teleop.shows("space"); }, 20.0)) << teleop.screen();
  const double y0 = truth.last().pose.pose.position.y;
  teleop.type("wwww");  // 2 m/s
  ASSERT_TRUE(waitFor([&] { return truth.last().twist.twist.linear.x > 1.5; }, 10.0));
  teleop.type(" ");
  ASSERT_TRUE(waitFor([&] { return std::fabs(truth.last().twist.twist.linear.x) < 0.05; }, 10.0));
  // The default start faces +y (north).
  EXPECT_GT(truth.last().pose.pose.position.y - y0, 1.0);
  teleop.type("q");
  int status = -1;
  ASSERT_TRUE(teleop.waitExit(10.0, status));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

TEST(TeleopWithoutTerminal, RefusesToStart)
{
  const pid_t pid = fork();
  if (pid == 0)
  {
    const int null = open("/dev/null", O_RDONLY);
    dup2(null, STDIN_FILENO);
    execl(TELEOP_PATH, TELEOP_PATH, "_robot_id:=8", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = -1;
  bool exited = false;  // waitFor asks again at the end: reap once
  ASSERT_TRUE(waitFor([&] { return exited || (exited = waitpid(pid, &status, WNOHANG) == pid); }, 20.0));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status;
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_teleop");
  ros::NodeHandle keep_alive;
  return RUN_ALL_TESTS();
}
