// Stamping what arrives on a line: several lines in one read get the times their ends arrived, and a
// device clock mapped onto the host's keeps the device's spacing through the reader's jitter.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/core/time/device_clock.h"
#include "romeo/core/serial/line_timing.h"

using namespace romeo;

namespace
{

TEST(LineTiming, EachPieceGetsItsEndTime)
{
  // Three 10-byte lines and a partial one, read at t = 100 s at 9600 baud (1.04 ms a byte).
  const std::string chunk = "123456789\n123456789\n123456789\n1234";
  std::vector<std::string> pieces;
  std::vector<double> ends;
  forEachPiece(chunk.data(), chunk.size(), '\n', 100.0, 9600, [&](const char* d, std::size_t n, double t) {
    pieces.emplace_back(d, n);
    ends.push_back(t);
  });
  ASSERT_EQ(pieces.size(), 4u);
  EXPECT_EQ(pieces[0], "123456789\n");
  EXPECT_EQ(pieces[3], "1234");
  EXPECT_DOUBLE_EQ(ends[3], 100.0);
  EXPECT_DOUBLE_EQ(ends[2], 100.0 - lineTime(4, 9600));
  EXPECT_DOUBLE_EQ(ends[0], 100.0 - lineTime(24, 9600));
  EXPECT_LT(ends[0], ends[1]);
}

TEST(DeviceClock, KeepsTheDeviceSpacingThroughJitter)
{
  DeviceClock clock;
  // The device samples every 50 ms; the host reads them 1 to 9 ms late, irregularly.
  const double offset = 1000.0;
  const double delays[] = { 0.009, 0.004, 0.007, 0.001, 0.006, 0.008, 0.002, 0.005, 0.003, 0.009 };
  std::vector<double> stamps;
  for (int k = 0; k < 10; ++k)
  {
    const double device = 0.05 * k;
    stamps.push_back(clock.stamp(device, offset + device + delays[k]));
  }
  // After the least delayed sample (k = 3), every stamp is the device time plus offset + 1 ms, up to
  // the drift the estimate allows (1e-4 s/s: 5 us per sample).
  for (int k = 3; k < 10; ++k)
  {
    EXPECT_GE(stamps[k], offset + 0.05 * k + 0.001 - 1e-9) << k;
    EXPECT_LE(stamps[k], offset + 0.05 * k + 0.001 + 1e-4 * 0.05 * (k - 3) + 1e-9) << k;
  }
  for (int k = 1; k < 10; ++k)
    EXPECT_GT(stamps[k], stamps[k - 1]);
}

TEST(DeviceClock, RestartsWhenTheDeviceClockGoesBack)
{
  DeviceClock clock;
  clock.stamp(10.0, 510.0);
  clock.stamp(10.05, 510.05);
  // The controller restarted: its clock is back at 0.
  EXPECT_DOUBLE_EQ(clock.stamp(0.0, 520.0), 520.0);
  EXPECT_NEAR(clock.stamp(0.05, 520.06), 520.05, 1e-5);  // the earlier offset, plus its allowed drift
}

TEST(DeviceClock, AMuchBetterSampleLowersTheOffsetGradually)
{
  DeviceClock clock;
  const double first = clock.stamp(0.0, 0.2);  // the first sample came 200 ms late
  double last = first;
  for (int k = 1; k < 20; ++k)
  {
    const double s = clock.stamp(0.05 * k, 0.05 * k + 0.001);
    EXPECT_GT(s, last) << "stamps never go back";
    last = s;
  }
  EXPECT_NEAR(last, 0.05 * 19 + 0.001, 1e-9) << "converged to the smallest delay";
}

}  // namespace
