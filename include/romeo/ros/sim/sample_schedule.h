// The casting samplers' schedule step (laser, sonar): which epochs of the sensor's rate the truth's stamp
// has reached, with time going backwards (a restarted clock) restarting the schedule, said once.
#ifndef ROMEO_ROS_SIM_SAMPLE_SCHEDULE_H
#define ROMEO_ROS_SIM_SAMPLE_SCHEDULE_H

#include <string>
#include <vector>

#include "romeo/core/time/sample_clock.h"

namespace romeo
{

/// Advances clock to stamp (s), the epochs reached into due (cleared first); true if any. If the stamp
/// cannot be taken (earlier than the last, or too far ahead), warns "[log_name] ...: restarting the
/// <what> schedule", restarts the clock at rate_hz and reports none.
bool advanceSchedule(SampleClock& clock, double rate_hz, double stamp, std::vector<double>& due,
                     const std::string& log_name, const char* what);

}  // namespace romeo

#endif  // ROMEO_ROS_SIM_SAMPLE_SCHEDULE_H
