// DirectPublisher delivers what ros::Publisher delivers: the same object to a subscriber of the same type
// in this process (zero-copy), the same bytes to one that needs them serialised (here a ShapeShifter:
// roscpp serialises for it as for a subscriber in another process), header.seq counted the same way
// (also for messages published while nobody listened), and the same subscriber count.
#include <vector>

#include <gtest/gtest.h>
#include <ros/serialization.h>
#include <sensor_msgs/Range.h>
#include <topic_tools/shape_shifter.h>

#include "romeo/ros/direct_publisher.h"
#include "test_helpers.h"

using romeo_test::waitFor;

namespace
{

struct Received
{
  std::vector<sensor_msgs::Range::ConstPtr> typed;
  std::vector<std::vector<std::uint8_t>> bytes;
};

sensor_msgs::Range::Ptr reading(int i)
{
  sensor_msgs::Range::Ptr m(new sensor_msgs::Range);
  m->header.stamp = ros::Time(10 + i);
  m->header.frame_id = "romeo1/sonar_0_link";
  m->range = 0.5f + static_cast<float>(i);
  return m;
}

TEST(DirectPublisher, DeliversWhatRosPublisherDelivers)
{
  ros::NodeHandle nh;
  romeo::DirectPublisher direct = nh.advertise<sensor_msgs::Range>("direct", 100);
  ros::Publisher plain = nh.advertise<sensor_msgs::Range>("plain", 100);
  // Published before anyone listens: counted, not delivered.
  for (int i = 0; i < 3; ++i)
  {
    direct.publish(reading(i));
    plain.publish(reading(i));
  }
  EXPECT_EQ(direct.getNumSubscribers(), 0u);
  Received got[2];
  std::vector<ros::Subscriber> subs;
  const char* topics[2] = { "direct", "plain" };
  for (int k = 0; k < 2; ++k)
  {
    Received& r = got[k];
    subs.push_back(nh.subscribe<sensor_msgs::Range>(topics[k], 100,
                                                    [&r](const sensor_msgs::Range::ConstPtr& m) { r.typed.push_back(m); }));
    subs.push_back(nh.subscribe<topic_tools::ShapeShifter>(
        topics[k], 100, [&r](const topic_tools::ShapeShifter::ConstPtr& m) {
          std::vector<std::uint8_t> b(m->size());
          ros::serialization::OStream out(b.data(), b.size());
          m->write(out);
          r.bytes.push_back(b);
        }));
  }
  // Subscriptions of one process to one topic share one link.
  ASSERT_TRUE(waitFor([&] { return direct.getNumSubscribers() == 1 && plain.getNumSubscribers() == 1; }, 10.0));
  std::vector<sensor_msgs::Range::Ptr> sent;
  for (int i = 3; i < 8; ++i)
  {
    sent.push_back(reading(i));
    direct.publish(sent.back());
    plain.publish(reading(i));
  }
  ASSERT_TRUE(waitFor([&] { return got[0].bytes.size() == 5 && got[1].bytes.size() == 5 && got[0].typed.size() == 5 &&
                                   got[1].typed.size() == 5; },
                      10.0));
  for (std::size_t i = 0; i < 5; ++i)
  {
    EXPECT_EQ(got[0].typed[i].get(), sent[i].get()) << "not zero-copy: message " << i;
    EXPECT_EQ(got[0].bytes[i], got[1].bytes[i]) << "serialised message " << i;
  }
  // The serialised copies carry the sequence numbers: 3..7, after the three nobody heard.
  sensor_msgs::Range first;
  ros::serialization::IStream in(got[0].bytes[0].data(), got[0].bytes[0].size());
  ros::serialization::deserialize(in, first);
  EXPECT_EQ(first.header.seq, 3u);
  EXPECT_FLOAT_EQ(first.range, 3.5f);
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_direct_publisher");
  ros::NodeHandle nh;  // keep the node up for the whole test
  return RUN_ALL_TESTS();
}
