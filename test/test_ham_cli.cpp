// The original HAM's command line: wrong or missing arguments print the usage and exit non-zero before anything
// starts (no master needed: nothing may be started at all).
#include <gtest/gtest.h>

#include "process_helpers.h"

using romeo_test::Child;
using romeo_test::groupGone;
using romeo_test::slurp;
using romeo_test::spawnInGroup;
using romeo_test::waitExit;

namespace
{

int run(const std::vector<std::string>& args, std::string& output)
{
  std::vector<std::string> argv = { HAM_SIMULATOR_PATH };
  argv.insert(argv.end(), args.begin(), args.end());
  const Child c = spawnInGroup(argv, "/tmp/romeo_test_ham_cli.out");
  const int status = waitExit(c, 5.0);
  EXPECT_TRUE(groupGone(c.pid, 1.0)) << "the command left processes behind";
  output = slurp(c.output_path);
  return status;
}

TEST(HamCli, BadArgumentsPrintUsageAndExitNonZero)
{
  using V = std::vector<std::string>;
  for (const V& bad : { V{}, V{ "3" }, V{ "3", "10", "-5" }, V{ "three", "10", "-5", "90" },
                        V{ "3", "ten", "-5", "90" }, V{ "3", "10", "-5", "ninety" }, V{ "-3", "10", "-5", "90" },
                        V{ "3", "10", "-5", "90", "extra" }, V{ "3", "nan", "0", "0" } })
  {
    std::string out;
    const int status = run(bad, out);
    ASSERT_NE(status, -1) << "did not exit";
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << ::testing::PrintToString(bad);
    EXPECT_NE(out.find("usage: ham_simulator <robot id> <x> <y> <orientation in degrees>"), std::string::npos) << out;
    EXPECT_EQ(out.find("roslaunch server"), std::string::npos) << "something was started: " << out;
  }
}

TEST(HamCli, HelpExitsZero)
{
  std::string out;
  const int status = run({ "--help" }, out);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_NE(out.find("usage:"), std::string::npos);
}

}  // namespace
