#include <stdexcept>

#include <gtest/gtest.h>

#include "romeo/core/vehicle/ham_args.h"

namespace romeo
{
namespace
{

TEST(HamArgs, ParsesTheSeedsFourArguments)
{
  const HamArgs a = parseHamArgs({ "3", "10", "-5.5", "90" });
  EXPECT_EQ(a.robot_id, 3);
  EXPECT_DOUBLE_EQ(a.x, 10.0);
  EXPECT_DOUBLE_EQ(a.y, -5.5);
  EXPECT_DOUBLE_EQ(a.orientation_deg, 90.0);
  EXPECT_TRUE(a.launch_args.empty());
  EXPECT_FALSE(a.help);
}

TEST(HamArgs, PassesLaunchArgumentsThrough)
{
  const HamArgs a = parseHamArgs({ "1", "0", "0", "0", "world:=/tmp/w.bt" });
  ASSERT_EQ(a.launch_args.size(), 1u);
  EXPECT_EQ(a.launch_args[0], "world:=/tmp/w.bt");
}

TEST(HamArgs, RejectsWrongArguments)
{
  using V = std::vector<std::string>;
  for (const V& bad : { V{}, V{ "1", "2", "3" }, V{ "1", "2", "3", "4", "5" }, V{ "x", "0", "0", "0" },
                        V{ "-1", "0", "0", "0" }, V{ "1.5", "0", "0", "0" }, V{ "10000", "0", "0", "0" },
                        V{ "1", "nan", "0", "0" }, V{ "1", "0", "inf", "0" }, V{ "1", "0", "0", "9O" },
                        V{ "1", " 2", "0", "0" }, V{ "1", "2m", "0", "0" }, V{ "1", "", "0", "0" },
                        V{ "1", "1e999", "0", "0" }, V{ "1", "0", "0", "0", "x:=4" } })
  {
    EXPECT_THROW(parseHamArgs(bad), std::invalid_argument) << ::testing::PrintToString(bad);
  }
}

TEST(HamArgs, HelpNeedsNothingElse)
{
  EXPECT_TRUE(parseHamArgs({ "--help" }).help);
  EXPECT_TRUE(parseHamArgs({ "-h" }).help);
  EXPECT_NE(hamUsage("ham_simulator").find("<robot id> <x> <y> <orientation in degrees>"), std::string::npos);
}

}  // namespace
}  // namespace romeo
