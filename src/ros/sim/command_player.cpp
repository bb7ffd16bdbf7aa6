#include "romeo/ros/sim/command_player.h"

#include "romeo/DriveCommand.h"
#include "romeo/core/common/config_check.h"
#include "romeo/ros/common/params.h"

namespace romeo
{

CommandScriptConfig readCommandScriptConfig(const ros::NodeHandle& pnh)
{
  CommandScriptConfig c;
  XmlRpc::XmlRpcValue list;
  if (pnh.getParam("commands", list))
  {
    if (list.getType() != XmlRpc::XmlRpcValue::TypeArray)
      throw ConfigError("commands", "must be a list of [t, speed, curvature]");
    for (int i = 0; i < list.size(); ++i)
    {
      const std::string name = "commands[" + std::to_string(i) + "]";
      if (list[i].getType() != XmlRpc::XmlRpcValue::TypeArray || list[i].size() != 3)
        throw ConfigError(name, "must be [t, speed, curvature]");
      c.commands.push_back(
          ScriptedCommand{ xmlRpcNumber(list[i][0], name + ".t"), xmlRpcNumber(list[i][1], name + ".speed"),
                           xmlRpcNumber(list[i][2], name + ".curvature") });
    }
  }
  readParam(pnh, "rate", c.rate_hz);
  readParam(pnh, "lead", c.lead);
  c.validate();
  return c;
}

CommandPlayer::CommandPlayer(ros::NodeHandle nh, ManagerContext& context, const CommandScriptConfig& config, int robot_id,
                             const std::string& log_name)
  : log_name_(log_name)
  , script_(config)
  , cmd_pub_(NumberedPublisher::advertise<DriveCommand>(nh, "cmd", 100))
  , feed_(nh, context, log_name, robot_id, 1.0 / config.rate_hz, [this](const TruthState& t) { onTruth(t); })
{
}

void CommandPlayer::onTruth(const TruthState& truth)
{
  if (script_.finished())
    return;
  if (!started_)
  {
    // Script times count from the start of the simulation (the first step seen), not from ROS time zero,
    // which is the Unix epoch on wall time.
    start_ = truth.time;
    started_ = true;
  }
  for (const ScriptedCommand& c : script_.due((truth.time - start_).toSec()))
  {
    DriveCommand::Ptr cmd(new DriveCommand);
    cmd->header.stamp = start_ + ros::Duration(c.t);
    cmd->speed = c.speed;
    cmd->curvature = c.curvature;
    cmd_pub_.publish(cmd);
  }
  if (script_.finished())
    ROS_INFO("[%s] script finished at %.3f s", log_name_.c_str(), truth.stamp);
}

}  // namespace romeo
