// Keyboard teleop logic: bytes to keys (arrow sequences split across reads), steps within the limits.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/core/common/config_check.h"
#include "romeo/core/display/teleop_keys.h"

namespace romeo
{
namespace
{

using Keys = std::vector<TeleopKey>;

Keys decode(TeleopKeyDecoder& d, const std::string& bytes)
{
  return d.feed(bytes.data(), bytes.size());
}

TEST(TeleopKeyDecoder, LettersSpaceAndQuitKeys)
{
  TeleopKeyDecoder d;
  EXPECT_EQ(decode(d, "wsadx q"), (Keys{ TeleopKey::Faster, TeleopKey::Slower, TeleopKey::Left, TeleopKey::Right,
                                         TeleopKey::Straight, TeleopKey::Stop, TeleopKey::Quit }));
  EXPECT_EQ(decode(d, "WSAD"), (Keys{ TeleopKey::Faster, TeleopKey::Slower, TeleopKey::Left, TeleopKey::Right }));
  EXPECT_EQ(decode(d, "\x03"), Keys{ TeleopKey::Quit });  // Ctrl+C, read as a byte
  EXPECT_EQ(decode(d, "\x04"), Keys{ TeleopKey::Quit });  // Ctrl+D
  EXPECT_TRUE(decode(d, "zp1\r\n").empty());              // anything else is ignored
}

TEST(TeleopKeyDecoder, ArrowKeysInBothTerminalModes)
{
  TeleopKeyDecoder d;
  EXPECT_EQ(decode(d, "\x1b[A\x1b[B\x1b[C\x1b[D"),
            (Keys{ TeleopKey::Faster, TeleopKey::Slower, TeleopKey::Right, TeleopKey::Left }));
  EXPECT_EQ(decode(d, "\x1bOA\x1bOD"), (Keys{ TeleopKey::Faster, TeleopKey::Left }));
}

TEST(TeleopKeyDecoder, SequencesSplitAcrossReads)
{
  TeleopKeyDecoder d;
  EXPECT_TRUE(decode(d, "\x1b").empty());
  EXPECT_TRUE(decode(d, "[").empty());
  EXPECT_EQ(decode(d, "Aw"), (Keys{ TeleopKey::Faster, TeleopKey::Faster }));
}

TEST(TeleopKeyDecoder, OtherSequencesAreSwallowedWhole)
{
  TeleopKeyDecoder d;
  // F5 (ESC [ 1 5 ~) and Page Up (ESC [ 5 ~): their digits and '~' must not leak out as keys.
  EXPECT_TRUE(decode(d, "\x1b[15~\x1b[5~").empty());
  // A 'q' inside a sequence's final byte position would end it, not quit: CSI q is a sequence.
  EXPECT_TRUE(decode(d, "\x1b[q").empty());
  EXPECT_EQ(decode(d, "q"), Keys{ TeleopKey::Quit });
  // ESC then a plain key (Alt+key): the key counts.
  EXPECT_EQ(decode(d, "\x1bw"), Keys{ TeleopKey::Faster });
}

class TeleopCommandTest : public ::testing::Test
{
protected:
  TeleopCommand press(TeleopKey key, int times = 1)
  {
    for (int i = 0; i < times; ++i)
      cmd_ = applyKey(key, cmd_, config_);
    return cmd_;
  }
  TeleopConfig config_;  // -1..5 m/s, |curvature| <= 0.35 1/m, steps 0.5 m/s and 0.05 1/m
  TeleopCommand cmd_;
};

TEST_F(TeleopCommandTest, SpeedStepsStopAtTheLimits)
{
  EXPECT_DOUBLE_EQ(press(TeleopKey::Faster, 3).speed, 1.5);
  EXPECT_DOUBLE_EQ(press(TeleopKey::Faster, 20).speed, 5.0);
  EXPECT_DOUBLE_EQ(press(TeleopKey::Slower, 40).speed, -1.0);
  EXPECT_DOUBLE_EQ(press(TeleopKey::Faster, 2).speed, 0.0);
}

TEST_F(TeleopCommandTest, CurvatureStepsLandOnTheGridAndStopAtTheLimit)
{
  // Seven additions of 0.05 are not 0.35 in binary; the grid makes them exact.
  EXPECT_DOUBLE_EQ(press(TeleopKey::Left, 3).curvature, 0.15);
  EXPECT_DOUBLE_EQ(press(TeleopKey::Left, 10).curvature, 0.35);
  EXPECT_DOUBLE_EQ(press(TeleopKey::Right, 20).curvature, -0.35);
  EXPECT_DOUBLE_EQ(press(TeleopKey::Straight).curvature, 0.0);
}

TEST_F(TeleopCommandTest, AVehicleLimitOffTheGridIsHonoured)
{
  config_.max_curvature = 0.3499;  // tan(30 deg) / 1.65
  config_.max_speed = 4.8;
  EXPECT_DOUBLE_EQ(press(TeleopKey::Left, 8).curvature, 0.3499);
  EXPECT_DOUBLE_EQ(press(TeleopKey::Right).curvature, 0.30);
  EXPECT_DOUBLE_EQ(press(TeleopKey::Faster, 12).speed, 4.8);
  EXPECT_DOUBLE_EQ(press(TeleopKey::Slower).speed, 4.5);
}

TEST_F(TeleopCommandTest, SpaceStopsAndHoldsTheSteering)
{
  press(TeleopKey::Faster, 4);
  press(TeleopKey::Right, 2);
  const TeleopCommand c = press(TeleopKey::Stop);
  EXPECT_EQ(c.speed, 0.0);
  EXPECT_DOUBLE_EQ(c.curvature, -0.10);
  EXPECT_DOUBLE_EQ(press(TeleopKey::Quit).curvature, -0.10);  // quit changes nothing here
}

TEST(TeleopText, HelpAndStatus)
{
  const std::string help = teleopHelp(TeleopConfig(), "/romeo3/cmd");
  EXPECT_NE(help.find("/romeo3/cmd"), std::string::npos);
  EXPECT_NE(help.find("space"), std::string::npos);
  EXPECT_NE(help.find("+5.00 m/s"), std::string::npos);
  EXPECT_EQ(teleopStatus(TeleopCommand{ 1.5, 0.1 }), "speed +1.50 m/s   curvature +0.100 1/m (radius 10.0 m left)");
  EXPECT_EQ(teleopStatus(TeleopCommand{ -0.5, -0.2 }), "speed -0.50 m/s   curvature -0.200 1/m (radius 5.0 m right)");
  EXPECT_EQ(teleopStatus(TeleopCommand{ 0.0, 0.0 }), "speed +0.00 m/s   curvature +0.000 1/m (straight)");
}

TEST(TeleopConfig, RejectsNonsenseByName)
{
  auto rejected = [](TeleopConfig c) -> std::string {
    try
    {
      c.validate();
    }
    catch (const ConfigError& e)
    {
      return e.param();
    }
    return "";
  };
  EXPECT_EQ(rejected(TeleopConfig()), "");
  TeleopConfig c;
  c.min_speed = 0.5;
  EXPECT_EQ(rejected(c), "min_speed");
  c = TeleopConfig();
  c.max_speed = -0.5;
  EXPECT_EQ(rejected(c), "max_speed");
  c = TeleopConfig();
  c.max_curvature = -1.0;
  EXPECT_EQ(rejected(c), "max_curvature");
  c = TeleopConfig();
  c.speed_step = 0.0;
  EXPECT_EQ(rejected(c), "speed_step");
  c = TeleopConfig();
  c.curvature_step = std::nan("");
  EXPECT_EQ(rejected(c), "curvature_step");
  c = TeleopConfig();
  c.rate = -10.0;
  EXPECT_EQ(rejected(c), "rate");
}

}  // namespace
}  // namespace romeo
