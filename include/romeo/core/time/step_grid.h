// The physics clock: fixed steps on a grid anchored at the first tick, whatever the timer that
// drives it does. A ROS timer that falls more than a period behind (a loaded machine) skips the ticks
// it missed and goes on off the grid; the grid says which steps are due by each tick, so none is
// lost. ROS-free; times in integer nanoseconds.
#ifndef ROMEO_CORE_TIME_STEP_GRID_H
#define ROMEO_CORE_TIME_STEP_GRID_H

#include <cstdint>
#include <vector>

namespace romeo
{

class StepGrid
{
public:
  /// step_ns > 0; a jump of more than max_catch_up steps (or back) restarts the grid.
  StepGrid(std::int64_t step_ns, std::int64_t max_catch_up);

  /// The stamps (ns) of the steps due by a tick at now_ns, oldest first: every grid point after the
  /// last one stepped, up to now (1 us of slack). The first tick, time going back, or a jump beyond
  /// max_catch_up steps: just now, which anchors the grid anew.
  std::vector<std::int64_t> due(std::int64_t now_ns);

private:
  std::int64_t step_ns_;
  std::int64_t max_catch_up_;
  bool started_ = false;
  std::int64_t last_ = 0;
};

}  // namespace romeo

#endif  // ROMEO_CORE_TIME_STEP_GRID_H
