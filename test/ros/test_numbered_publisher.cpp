// NumberedPublisher delivers what ros::Publisher delivers: the same object to a subscriber of the same
// type in this process (zero-copy), the same bytes to one that needs them serialised (here a ShapeShifter:
// roscpp serialises for it as for a subscriber in another process), and the same subscriber count; and it
// numbers header.seq itself: message n carries n whoever listened before, also where roscpp's own count
// goes wrong (messages taken only by pointer in the process are not counted by roscpp).
#include <vector>

#include <gtest/gtest.h>
#include <ros/serialization.h>
#include <sensor_msgs/Range.h>
#include <topic_tools/shape_shifter.h>

#include "romeo/ros/common/numbered_publisher.h"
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

sensor_msgs::Range deserialised(const std::vector<std::uint8_t>& b)
{
  sensor_msgs::Range m;
  ros::serialization::IStream in(const_cast<std::uint8_t*>(b.data()), static_cast<std::uint32_t>(b.size()));
  ros::serialization::deserialize(in, m);
  return m;
}

void subscribeTyped(ros::NodeHandle& nh, const std::string& topic, Received& r, std::vector<ros::Subscriber>& subs)
{
  subs.push_back(nh.subscribe<sensor_msgs::Range>(topic, 100,
                                                  [&r](const sensor_msgs::Range::ConstPtr& m) { r.typed.push_back(m); }));
}

void subscribeBytes(ros::NodeHandle& nh, const std::string& topic, Received& r, std::vector<ros::Subscriber>& subs)
{
  subs.push_back(nh.subscribe<topic_tools::ShapeShifter>(topic, 100, [&r](const topic_tools::ShapeShifter::ConstPtr& m) {
    std::vector<std::uint8_t> b(m->size());
    ros::serialization::OStream out(b.data(), static_cast<std::uint32_t>(b.size()));
    m->write(out);
    r.bytes.push_back(b);
  }));
}

TEST(NumberedPublisher, DeliversWhatRosPublisherDelivers)
{
  ros::NodeHandle nh;
  romeo::NumberedPublisher numbered = romeo::NumberedPublisher::advertise<sensor_msgs::Range>(nh, "numbered", 100);
  ros::Publisher plain = nh.advertise<sensor_msgs::Range>("plain", 100);
  // Published before anyone listens: counted, not delivered.
  for (int i = 0; i < 3; ++i)
  {
    numbered.publish(reading(i));
    plain.publish(reading(i));
  }
  EXPECT_EQ(numbered.getNumSubscribers(), 0u);
  Received got[2];
  std::vector<ros::Subscriber> subs;
  const char* topics[2] = { "numbered", "plain" };
  for (int k = 0; k < 2; ++k)
  {
    subscribeTyped(nh, topics[k], got[k], subs);
    subscribeBytes(nh, topics[k], got[k], subs);
  }
  // Subscriptions of one process to one topic share one link.
  ASSERT_TRUE(waitFor([&] { return numbered.getNumSubscribers() == 1 && plain.getNumSubscribers() == 1; }, 10.0));
  std::vector<sensor_msgs::Range::Ptr> sent;
  for (int i = 3; i < 8; ++i)
  {
    sent.push_back(reading(i));
    numbered.publish(sent.back());
    plain.publish(reading(i));
  }
  ASSERT_TRUE(waitFor([&] { return got[0].bytes.size() == 5 && got[1].bytes.size() == 5 && got[0].typed.size() == 5 &&
                                   got[1].typed.size() == 5; },
                      10.0));
  for (std::size_t i = 0; i < 5; ++i)
  {
    EXPECT_EQ(got[0].typed[i].get(), sent[i].get()) << "not zero-copy: message " << i;
    EXPECT_EQ(got[0].typed[i]->header.seq, 3u + i) << "in-process copy, message " << i;
    EXPECT_EQ(got[0].bytes[i], got[1].bytes[i]) << "serialised message " << i;
  }
  // The serialised copies carry the sequence numbers: 3..7, after the three nobody heard.
  const sensor_msgs::Range first = deserialised(got[0].bytes[0]);
  EXPECT_EQ(first.header.seq, 3u);
  EXPECT_FLOAT_EQ(first.range, 3.5f);
}

TEST(NumberedPublisher, NumbersWhateverListenedBefore)
{
  ros::NodeHandle nh;
  romeo::NumberedPublisher pub = romeo::NumberedPublisher::advertise<sensor_msgs::Range>(nh, "late", 100);
  // Two nobody hears, two skipped (not published, as a sensor nobody listens to), then a subscriber in
  // this process that takes the messages by pointer: roscpp does not count those.
  pub.publish(reading(0));
  pub.publish(reading(1));
  pub.skip();
  pub.skip();
  Received typed, bytes;
  std::vector<ros::Subscriber> subs;
  subscribeTyped(nh, "late", typed, subs);
  ASSERT_TRUE(waitFor([&] { return pub.getNumSubscribers() == 1; }, 10.0));
  for (int i = 4; i < 7; ++i)
    pub.publish(reading(i));
  ASSERT_TRUE(waitFor([&] { return typed.typed.size() == 3; }, 10.0));
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(typed.typed[i]->header.seq, 4u + i);
  // A subscriber that needs the bytes joins: it sees the numbers continue, not restart where roscpp's
  // count stands.
  subscribeBytes(nh, "late", bytes, subs);
  // Publish until the byte subscriber has received one (it shares the link, which now also serialises).
  int i = 7;
  ASSERT_TRUE(waitFor(
      [&] {
        if (bytes.bytes.empty())
          pub.publish(reading(i++));
        return !bytes.bytes.empty();
      },
      10.0));
  const sensor_msgs::Range got = deserialised(bytes.bytes.front());
  const auto index = static_cast<std::uint32_t>(got.header.stamp.sec - 10);  // it was reading(index)
  EXPECT_GE(index, 7u);
  EXPECT_EQ(got.header.seq, index) << "the bytes carry the publisher's number";
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_numbered_publisher");
  ros::NodeHandle nh;  // keep the node up for the whole test
  return RUN_ALL_TESTS();
}
