#include "romeo/ros/sim/sample_schedule.h"

#include <stdexcept>

#include <ros/console.h>

namespace romeo
{

bool advanceSchedule(SampleClock& clock, double rate_hz, double stamp, std::vector<double>& due,
                     const std::string& log_name, const char* what)
{
  due.clear();
  try
  {
    clock.advance(stamp, due);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_WARN("[%s] %s: restarting the %s schedule", log_name.c_str(), e.what(), what);
    clock = SampleClock(rate_hz);
    return false;
  }
  return !due.empty();
}

}  // namespace romeo
