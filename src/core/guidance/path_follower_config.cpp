#include "romeo/core/guidance/path_follower_config.h"

#include "romeo/core/common/config_check.h"

namespace romeo
{

void PathFollowerConfig::validate() const
{
  pursuit.validate();
  safety.validate();
  requirePositive("period", period);
  requirePositive("lag", lag);
  requirePositive("tf_timeout", tf_timeout);
  requirePositive("join_timeout", join_timeout);
  requireNonEmpty("map_frame", map_frame);
}

}  // namespace romeo
