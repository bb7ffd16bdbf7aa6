// The benchmark's consumers count what the sensors really deliver: in each completed simulated second,
// per vehicle, as many scans (of `beams` ranges), sonar readings, fixes, gyro samples, odometry and DCX
// messages as the vehicles' own parameters configure; both for the consumer nodelets in the manager
// (/benchmark/consumed) and for the external process (/benchmark/external/consumed).
#include <map>

#include <gtest/gtest.h>

#include "romeo/ConsumedSecond.h"
#include "test_helpers.h"

using romeo_test::waitFor;

namespace
{

double param(const std::string& name)
{
  double v = 0.0;
  int i = 0;
  if (ros::param::get(name, v))
    return v;
  if (ros::param::get(name, i))
    return i;
  ADD_FAILURE() << "no parameter " << name;
  return 0.0;
}

void expectFullSeconds(const std::string& topic)
{
  ros::NodeHandle nh;
  std::map<std::uint32_t, romeo::ConsumedSecond> seconds;
  ros::Subscriber sub = nh.subscribe<romeo::ConsumedSecond>(
      topic, 1000, [&](const romeo::ConsumedSecond::ConstPtr& m) { seconds[m->second] = *m; });
  // Every second published is complete (the consumers count from a second they saw whole).
  ASSERT_TRUE(waitFor([&] { return seconds.size() >= 3; }, 60.0)) << topic << ": " << seconds.size() << " seconds";
  const int vehicles = 2;
  double rates[6] = {};  // per vehicle and second: scans, sonar readings, fixes, gyro, odom, dcx
  rates[0] = param("/romeo31/laser/rate");
  rates[1] = param("/romeo31/sonar/rate") * param("/romeo31/sonar/count");
  rates[2] = param("/romeo31/gps_simulator/rate_hz");
  rates[3] = param("/romeo31/gyro_simulator/rate_hz");
  rates[4] = rates[5] = 1.0 / param("/romeo31/motion/control_period");
  const double beams = param("/romeo31/laser/beams");
  int checked = 0;
  for (const auto& kv : seconds)
  {
    const romeo::ConsumedSecond& s = kv.second;
    SCOPED_TRACE(topic + " second " + std::to_string(s.second));
    EXPECT_EQ(s.vehicles, static_cast<std::uint32_t>(vehicles));
    EXPECT_EQ(s.scans, std::llround(vehicles * rates[0]));
    EXPECT_EQ(s.scan_ranges, std::llround(vehicles * rates[0] * beams));
    EXPECT_EQ(s.sonar_ranges, std::llround(vehicles * rates[1]));
    EXPECT_EQ(s.fixes, std::llround(vehicles * rates[2]));
    EXPECT_EQ(s.gyros, std::llround(vehicles * rates[3]));
    EXPECT_EQ(s.odoms, std::llround(vehicles * rates[4]));
    EXPECT_EQ(s.dcxs, std::llround(vehicles * rates[5]));
    EXPECT_NE(s.checksum, 0.0);  // values were read
    EXPECT_GT(s.wall_time, 1e9);
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(BenchmarkConsumers, NodeletsInTheManagerReceiveEverySecondInFull)
{
  expectFullSeconds("/benchmark/consumed");
}

TEST(BenchmarkConsumers, TheExternalConsumerReceivesEverySecondInFull)
{
  expectFullSeconds("/benchmark/external/consumed");
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_benchmark_consumers");
  return RUN_ALL_TESTS();
}
