// What benchmark consumers received, counted per second of simulated time, so that a benchmark can check
// that everything the sensors are configured to produce was delivered (not just that time ran). Each
// message is counted in the whole second of its stamp; a second is complete once every stream has
// delivered a message stamped later, so a lost message shows as a short count, never as a wait.
// ROS-free: the ROS layer (romeo/ros/sim/sensor_consumer.h) feeds it.
#ifndef ROMEO_CORE_FLEET_CONSUMER_TALLY_H
#define ROMEO_CORE_FLEET_CONSUMER_TALLY_H

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace romeo
{

/// Messages and values delivered with stamps in one second of simulated time.
struct ConsumedCounts
{
  std::uint64_t scans = 0;         ///< sensor_msgs/LaserScan messages
  std::uint64_t scan_ranges = 0;   ///< range values in them
  std::uint64_t sonar_ranges = 0;  ///< sensor_msgs/Range messages (one value each)
  std::uint64_t fixes = 0;         ///< sensor_msgs/NavSatFix
  std::uint64_t gyros = 0;         ///< sensor_msgs/Imu
  std::uint64_t odoms = 0;         ///< nav_msgs/Odometry
  std::uint64_t dcxs = 0;          ///< romeo/DcxState
  double checksum = 0.0;           ///< sum of every finite value read (the consumer really reads them)

  ConsumedCounts& operator+=(const ConsumedCounts& o);
  bool operator==(const ConsumedCounts& o) const;  ///< counts only, not the checksum
  /// Every message counted.
  std::uint64_t messages() const { return scans + sonar_ranges + fixes + gyros + odoms + dcxs; }
};

/// One completed second: [second, second + 1) of simulated time.
using CountedSecond = std::pair<std::int64_t, ConsumedCounts>;

/// One vehicle's streams (channels: e.g. scan, sonar/0..7, gps/fix, gyro, odom, dcx).
class VehicleTally
{
public:
  explicit VehicleTally(std::size_t channels);

  /// Counts from `first_second` on (earlier ones may have been partly missed while connecting).
  void begin(std::int64_t first_second);
  bool begun() const { return begun_; }
  /// A message on `channel` stamped in `second`, adding `delta`. Appends to `completed`, oldest first,
  /// every second that is now complete (every channel has delivered a later stamp), including seconds in
  /// which nothing arrived (zero counts).
  void add(std::size_t channel, std::int64_t second, const ConsumedCounts& delta, std::vector<CountedSecond>& completed);

private:
  bool begun_ = false;
  std::int64_t next_ = 0;                ///< the oldest second not yet completed
  std::vector<std::int64_t> latest_;     ///< per channel: second of the latest stamp
  std::map<std::int64_t, ConsumedCounts> open_;
};

/// Sums the vehicles' completed seconds; a second is complete once `vehicles` of them reported it. With
/// no vehicles (nothing consumed), seconds complete as the clock passes them (tick()).
class FleetTally
{
public:
  explicit FleetTally(std::size_t vehicles);

  /// One vehicle's completed second. Appends the fleet's newly completed seconds to `completed`.
  void add(const CountedSecond& vehicle_second, std::vector<CountedSecond>& completed);
  /// Simulated time now (s): with no vehicles, completes every second before it.
  void tick(double now, std::vector<CountedSecond>& completed);
  std::size_t vehicles() const { return vehicles_; }

private:
  std::size_t vehicles_;
  std::int64_t emitted_ = -1;  ///< newest second handed out
  std::map<std::int64_t, std::pair<ConsumedCounts, std::size_t>> open_;
};

}  // namespace romeo

#endif  // ROMEO_CORE_FLEET_CONSUMER_TALLY_H
