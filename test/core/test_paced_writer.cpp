// The paced writer and the back-off: bytes leave at the baud rate (not faster, not much slower), the
// queue is bounded with the oldest dropped and counted, a baud change takes effect after its message;
// retry delays grow, cap and reset.
#include <mutex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "romeo/core/serial/backoff.h"
#include "romeo/core/common/config_check.h"
#include "romeo/core/serial/paced_writer.h"
#include "wait_helpers.h"

using romeo::PacedWriter;
using romeo_test::steadyNow;
using romeo_test::waitUntil;

namespace
{

/// Collects what a writer delivers, with the time each slice arrived.
struct Line
{
  std::mutex mutex;
  std::string bytes;
  std::vector<double> times;  ///< arrival of every byte
  PacedWriter::Sink sink()
  {
    return [this](const char* d, std::size_t n) {
      std::lock_guard<std::mutex> lock(mutex);
      bytes.append(d, n);
      times.insert(times.end(), n, steadyNow());
    };
  }
  std::size_t size()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return bytes.size();
  }
};

TEST(PacedWriter, DeliversAtTheBaudRate)
{
  Line line;
  PacedWriter writer(line.sink(), 9600, 8);
  // 960 bytes at 9600 baud 8N1 (960 bytes/s) are one second of line time.
  const double t0 = steadyNow();
  for (int i = 0; i < 8; ++i)
    writer.push(std::string(120, static_cast<char>('a' + i)));
  ASSERT_TRUE(waitUntil([&] { return line.size() == 960; }, 5.0));
  const double elapsed = line.times.back() - t0;
  EXPECT_GT(elapsed, 0.98) << "faster than the line";
  EXPECT_LT(elapsed, 1.3) << "much slower than the line";
  // In order, nothing lost.
  for (int i = 0; i < 8; ++i)
    EXPECT_EQ(line.bytes.substr(i * 120, 120), std::string(120, static_cast<char>('a' + i)));
  // Half the bytes are out after about half the time: paced, not bunched at the end.
  EXPECT_NEAR(line.times[479] - t0, 0.5, 0.1);
  EXPECT_TRUE(waitUntil([&] { return !writer.busy(); }, 1.0));
  EXPECT_EQ(writer.written(), 960u);
}

TEST(PacedWriter, AScanAt38400TakesItsWireTime)
{
  Line line;
  PacedWriter writer(line.sink(), 38400, 8);
  const double t0 = steadyNow();
  writer.push(std::string(732, 'x'));  // a 361-value SICK scan telegram
  ASSERT_TRUE(waitUntil([&] { return line.size() == 732; }, 3.0));
  EXPECT_NEAR(line.times.back() - t0, 0.19, 0.04);
}

TEST(PacedWriter, FullQueueDropsTheOldestAndCounts)
{
  Line line;
  PacedWriter writer(line.sink(), 1200, 2);  // 120 bytes/s: the first message blocks the line
  EXPECT_TRUE(writer.push("first-on-the-wire"));
  ASSERT_TRUE(waitUntil([&] { return line.size() > 0; }, 2.0));
  EXPECT_TRUE(writer.push("A"));
  EXPECT_TRUE(writer.push("B"));
  EXPECT_FALSE(writer.push("C"));  // A goes
  EXPECT_FALSE(writer.push("D"));  // B goes
  EXPECT_EQ(writer.dropped(), 2u);
  ASSERT_TRUE(waitUntil([&] { return !writer.busy(); }, 5.0));
  EXPECT_EQ(line.bytes, "first-on-the-wireCD");
}

TEST(PacedWriter, BaudChangeAfterItsMessage)
{
  Line line;
  PacedWriter writer(line.sink(), 9600, 8);
  writer.push(std::string(48, 'a'), 38400);  // 50 ms at 9600
  EXPECT_EQ(writer.baud(), 9600);
  writer.push(std::string(192, 'b'));        // then 50 ms at 38400 (would be 200 ms at 9600)
  const double t0 = steadyNow();
  ASSERT_TRUE(waitUntil([&] { return line.size() == 240; }, 3.0));
  EXPECT_EQ(writer.baud(), 38400);
  EXPECT_NEAR(line.times.back() - t0, 0.1, 0.04);
}

TEST(PacedWriter, StopsPromptlyWithWorkQueued)
{
  Line line;
  const double t0 = steadyNow();
  {
    PacedWriter writer(line.sink(), 1200, 4);
    writer.push(std::string(1000, 'x'));  // 8 s of line time
    ASSERT_TRUE(waitUntil([&] { return line.size() > 0; }, 2.0));
  }
  EXPECT_LT(steadyNow() - t0, 0.5);
  EXPECT_LT(line.size(), 100u);
}

TEST(Backoff, GrowsCapsAndResets)
{
  romeo::BackoffConfig c;
  c.retry_initial = 0.5;
  c.retry_max = 5.0;
  c.retry_factor = 2.0;
  romeo::Backoff b(c);
  const double expected[] = { 0.5, 1.0, 2.0, 4.0, 5.0, 5.0 };
  for (double e : expected)
    EXPECT_DOUBLE_EQ(b.next(), e);
  EXPECT_EQ(b.failures(), 6);
  b.reset();
  EXPECT_DOUBLE_EQ(b.next(), 0.5);
  EXPECT_EQ(b.failures(), 1);
}

TEST(Backoff, BadConfigNamesTheParameter)
{
  auto message = [](romeo::BackoffConfig c) {
    try
    {
      c.validate();
    }
    catch (const romeo::ConfigError& e)
    {
      return e.param();
    }
    return std::string("(valid)");
  };
  romeo::BackoffConfig c;
  EXPECT_EQ(message(c), "(valid)");
  c.retry_initial = 0.0;
  EXPECT_EQ(message(c), "retry_initial");
  c = romeo::BackoffConfig();
  c.retry_max = 0.1;
  EXPECT_EQ(message(c), "retry_max");
  c = romeo::BackoffConfig();
  c.retry_factor = 0.5;
  EXPECT_EQ(message(c), "retry_factor");
}

}  // namespace
