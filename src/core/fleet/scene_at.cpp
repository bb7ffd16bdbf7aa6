#include "romeo/core/fleet/scene_at.h"

namespace romeo
{

CastScene sceneAt(const World& world, const FleetRegistry& fleet, double t, int self, const Eigen::Vector3d& near,
                  double radius)
{
  return CastScene(&world.caster(), fleet.bodiesAt(t, self, near, radius));
}

}  // namespace romeo
