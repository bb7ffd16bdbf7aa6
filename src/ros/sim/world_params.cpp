#include "romeo/ros/sim/world_params.h"

#include "romeo/ros/common/params.h"

namespace romeo
{

WorldConfig readWorldConfig(const ros::NodeHandle& pnh)
{
  WorldConfig c;
  readParam(pnh, "world", c.path);
  std::string unknown = toString(c.caster.unknown_space);
  readParam(pnh, "unknown_space", unknown);
  c.caster.unknown_space = parseUnknownSpace("unknown_space", unknown);
  c.validate();
  return c;
}

}  // namespace romeo
