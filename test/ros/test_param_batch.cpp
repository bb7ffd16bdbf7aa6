// readParam answers the same with and without a ParamBatch (parameters in bulk): every type, ints for
// doubles and doubles for ints as roscpp takes them, nested names, absent names (the default stays),
// wrong types (the same ConfigError), names outside the batch's namespace (asked for directly); and the
// batch asks the master once.
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>

#include "romeo/core/common/config_check.h"
#include "romeo/ros/common/params.h"

namespace
{

template <typename T>
std::string readAs(const ros::NodeHandle& nh, const std::string& name, T value)
{
  try
  {
    romeo::readParam(nh, name, value);
  }
  catch (const romeo::ConfigError& e)
  {
    return std::string("error: ") + e.what();
  }
  std::ostringstream out;
  if constexpr (std::is_same_v<T, std::vector<double>>)
    for (double d : value)
      out << d << ",";
  else
    out << value;
  return out.str();
}

template <typename T>
void same(const std::string& name, T def)
{
  ros::NodeHandle pnh("/pb/node");
  const std::string direct = readAs(pnh, name, def);
  std::string batched;
  {
    romeo::ParamBatch batch("/pb/node");
    batched = readAs(pnh, name, def);
  }
  EXPECT_EQ(batched, direct) << name;
}

TEST(ParamBatch, ReadsWhatReadParamReads)
{
  ros::param::set("/pb/node/d", 1.5);
  ros::param::set("/pb/node/i", 3);
  ros::param::set("/pb/node/i_as_d", 2.6);
  ros::param::set("/pb/node/b", true);
  ros::param::set("/pb/node/s", std::string("romeo"));
  ros::param::set("/pb/node/list", std::vector<double>{ 1.0, 2.5 });
  XmlRpc::XmlRpcValue ints;
  ints[0] = 1;
  ints[1] = 2;
  ros::param::set("/pb/node/int_list", ints);
  ros::param::set("/pb/node/noise/sigma", 0.25);
  ros::param::set("/pb/other/x", 7.0);
  for (const char* n : { "d", "i", "i_as_d", "b", "s", "list", "noise/sigma", "absent", "noise/absent", "/pb/other/x",
                         "/pb/other/absent" })
  {
    same<double>(n, -1.0);
    same<int>(n, -1);
    same<bool>(n, false);
    same<std::string>(n, "default");
  }
  same<std::vector<double>>("list", { 9.0 });
  same<std::vector<double>>("int_list", { 9.0 });
  same<std::vector<double>>("d", { 9.0 });
  same<std::vector<double>>("absent", { 9.0 });
  // The values themselves (so that "the same" is not the same wrong answer).
  {
    romeo::ParamBatch batch("/pb/node");
    ros::NodeHandle pnh("/pb/node");
    EXPECT_EQ(readAs<double>(pnh, "i", 0.0), "3");
    EXPECT_EQ(readAs<int>(pnh, "i_as_d", 0), "3");
    EXPECT_EQ(readAs<double>(pnh, "noise/sigma", 0.0), "0.25");
    EXPECT_EQ(readAs<double>(pnh, "absent", 4.5), "4.5");
    EXPECT_EQ(readAs<std::vector<double>>(pnh, "int_list", {}), "1,2,");
    const std::string wrong = readAs<bool>(pnh, "s", false);
    EXPECT_EQ(wrong.rfind("error: ", 0), 0u) << wrong;
    EXPECT_NE(wrong.find("/pb/node/s"), std::string::npos) << wrong;
    EXPECT_EQ(readAs<double>(pnh, "/pb/other/x", 0.0), "7");
    EXPECT_EQ(batch.fetches(), 1);
  }
}

TEST(ParamBatch, CoversItsNamespaceOnly)
{
  romeo::ParamBatch batch("/pb/node");
  EXPECT_TRUE(batch.covers("/pb/node/x"));
  EXPECT_TRUE(batch.covers("/pb/node/a/b"));
  EXPECT_FALSE(batch.covers("/pb/node"));
  EXPECT_FALSE(batch.covers("/pb/nodes/x"));
  EXPECT_FALSE(batch.covers("/pb/other/x"));
  romeo::ParamBatch inner("/pb/other");
  EXPECT_EQ(romeo::ParamBatch::active(), &batch);  // nested: the outer one holds
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_param_batch");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
