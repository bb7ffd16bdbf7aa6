// The drivers' line logger (SessionLogger, period = the `error_repeat` parameter): a failure is logged
// the first time, then, while the same failure repeats, at most once per error_repeat with the attempt
// count; a different failure is news at once. The log lines are caught with a rosconsole appender (no
// master needed). The logger reads the wall clock, so the periods here are chosen far from any call
// spacing: 1000 s (nothing repeats within the test) and 1 ns (every call is a period later).
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <ros/console.h>

#include "romeo/ros/common/serial_params.h"

namespace romeo
{
namespace
{

class Catch : public ros::console::LogAppender
{
public:
  std::vector<std::pair<ros::console::Level, std::string>> lines;
  void log(ros::console::Level level, const char* str, const char*, const char*, int) override
  {
    lines.emplace_back(level, str);
  }
};

class SessionLoggerTest : public ::testing::Test
{
protected:
  void SetUp() override { ros::console::register_appender(&catch_); }
  void TearDown() override { ros::console::deregister_appender(&catch_); }
  // Lines of this logger (other code may log too).
  std::vector<std::pair<ros::console::Level, std::string>> mine(const std::string& name) const
  {
    std::vector<std::pair<ros::console::Level, std::string>> out;
    for (const auto& l : catch_.lines)
      if (l.second.find("[" + name + "]") != std::string::npos)
        out.push_back(l);
    return out;
  }
  Catch catch_;
};

TEST_F(SessionLoggerTest, TheSameFailureIsLoggedOncePerErrorRepeat)
{
  SessionLogger log("gps_driver", 1000.0);
  for (int i = 0; i < 5; ++i)
    log(SessionEvent::OpenFailed, "port '/dev/x': cannot open (No such file or directory); retrying in 0.5 s", 0.5);
  auto l = mine("gps_driver");
  ASSERT_EQ(l.size(), 1u) << "five identical failures within error_repeat: one line";
  EXPECT_EQ(l[0].first, ros::console::levels::Error);
  EXPECT_NE(l[0].second.find("[gps_driver] port '/dev/x': cannot open"), std::string::npos) << l[0].second;
  // Another kind of failure is news at once, and so is the first kind when it comes back.
  log(SessionEvent::Lost, "port '/dev/x': hang-up; retrying in 0.5 s", 0.5);
  log(SessionEvent::Lost, "port '/dev/x': hang-up; retrying in 0.5 s", 0.5);
  log(SessionEvent::OpenFailed, "port '/dev/x': cannot open (No such file or directory); retrying in 1 s", 1.0);
  log(SessionEvent::Silent, "port '/dev/x': no data for 2 s; reopening", 0.5);
  l = mine("gps_driver");
  ASSERT_EQ(l.size(), 4u);
  EXPECT_NE(l[1].second.find("hang-up"), std::string::npos);
  EXPECT_NE(l[2].second.find("cannot open"), std::string::npos);
  EXPECT_EQ(l[3].first, ros::console::levels::Warn);
}

TEST_F(SessionLoggerTest, AShortErrorRepeatLogsEveryRepeatWithTheAttemptCount)
{
  // error_repeat 1 ns: the logger must use the configured period, not a fixed one.
  SessionLogger log("dcx_driver", 1e-9);
  for (int i = 0; i < 3; ++i)
    log(SessionEvent::OpenFailed, "port '/dev/y': cannot open (Permission denied); retrying in 1 s", 1.0);
  auto l = mine("dcx_driver");
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0].second.find("attempts"), std::string::npos) << l[0].second;
  EXPECT_NE(l[1].second.find("(2 attempts so far)"), std::string::npos) << l[1].second;
  EXPECT_NE(l[2].second.find("(3 attempts so far)"), std::string::npos) << l[2].second;
  // Connected clears the count: the next failure is a first one again.
  log(SessionEvent::Connected, "port '/dev/y': connected", 0.0);
  log(SessionEvent::OpenFailed, "port '/dev/y': cannot open (Permission denied); retrying in 1 s", 1.0);
  l = mine("dcx_driver");
  ASSERT_EQ(l.size(), 5u);
  EXPECT_EQ(l[3].first, ros::console::levels::Info);
  EXPECT_EQ(l[4].second.find("attempts"), std::string::npos) << l[4].second;
}

}  // namespace
}  // namespace romeo
