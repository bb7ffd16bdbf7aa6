// romeo/WorldMarkers: the shared world as a latched MarkerArray (simulation only, world_markers.h).
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_component.h"
#include "romeo/ros/common/manager_context.h"
#include "romeo/ros/display/world_markers.h"

namespace romeo
{

class WorldMarkersNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    startComponent(getName(), impl_, [this] {
      const WorldMarkersConfig config = readWorldMarkersConfig(getPrivateNodeHandle());
      return std::make_unique<WorldMarkers>(getNodeHandle(), config, managerContext().worlds.acquire(config.world), getName());
    });
  }
  std::unique_ptr<WorldMarkers> impl_;
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::WorldMarkersNodelet, nodelet::Nodelet)
