// The one start-up path of every romeo nodelet: build the ROS-layer object, or say why not and fail the
// load, so a bad configuration never leaves a half-running component behind.
#ifndef ROMEO_NODELETS_START_COMPONENT_H
#define ROMEO_NODELETS_START_COMPONENT_H

#include <exception>
#include <memory>
#include <stdexcept>
#include <string>

#include <ros/console.h>

#include "romeo/ros/common/params.h"

namespace romeo
{

/// Calls make() (its readParam calls fetch in bulk: ParamBatch); on any exception logs a FATAL line with the nodelet's name (as NODELET_FATAL does) and
/// rethrows as
/// std::runtime_error, which makes the manager refuse the load (it keeps running).
template <typename T, typename Make>
void startComponent(const std::string& name, std::unique_ptr<T>& out, Make make)
{
  try
  {
    const ParamBatch batch(name);  // its configuration in a few XML-RPC calls, not two per parameter
    out = make();
  }
  catch (const std::exception& e)
  {
    out.reset();
    ROS_FATAL_NAMED(name, "%s: cannot start: %s", name.c_str(), e.what());
    throw std::runtime_error(name + ": cannot start: " + e.what());
  }
}

}  // namespace romeo

#endif  // ROMEO_NODELETS_START_COMPONENT_H
