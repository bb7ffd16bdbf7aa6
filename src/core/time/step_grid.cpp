#include "romeo/core/time/step_grid.h"

#include <stdexcept>

namespace romeo
{
namespace
{
constexpr std::int64_t kSlackNs = 1000;
}  // namespace

StepGrid::StepGrid(std::int64_t step_ns, std::int64_t max_catch_up) : step_ns_(step_ns), max_catch_up_(max_catch_up)
{
  if (step_ns <= 0 || max_catch_up < 1)
    throw std::invalid_argument("StepGrid: step_ns and max_catch_up must be positive");
}

std::vector<std::int64_t> StepGrid::due(std::int64_t now_ns)
{
  if (!started_ || now_ns < last_ || now_ns - last_ > max_catch_up_ * step_ns_)
  {
    started_ = true;
    last_ = now_ns;
    return { now_ns };
  }
  std::vector<std::int64_t> steps;
  while (last_ + step_ns_ <= now_ns + kSlackNs)
  {
    last_ += step_ns_;
    steps.push_back(last_);
  }
  return steps;
}

}  // namespace romeo
