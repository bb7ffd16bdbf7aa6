// romeo/Actors: the scripted actors of this manager (simulation only, actors.h).
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "romeo/nodelets/start_resettable.h"
#include "romeo/ros/actors/actors.h"
#include "romeo/ros/common/manager_context.h"

namespace romeo
{

class ActorsNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    reset_ = startResettable(getName(), impl_, managerContext(), [this] {
      return std::make_unique<Actors>(getPrivateNodeHandle(), managerContext(), readActorsConfig(getPrivateNodeHandle()),
                                      getName());
    });
  }
  std::unique_ptr<Actors> impl_;
  ResetRegistration reset_;  // after impl_: goes first
};

}  // namespace romeo

PLUGINLIB_EXPORT_CLASS(romeo::ActorsNodelet, nodelet::Nodelet)
