#include "romeo/core/vehicle/command_script.h"

#include <cmath>
#include <string>

#include "romeo/core/common/config_check.h"

namespace romeo
{

void CommandScriptConfig::validate() const
{
  if (commands.empty())
    throw ConfigError("commands", "must list at least one [t, speed, curvature] entry");
  for (std::size_t i = 0; i < commands.size(); ++i)
  {
    const std::string name = "commands[" + std::to_string(i) + "]";
    requireNonNegative(name + ".t", commands[i].t);
    requireFinite(name + ".speed", commands[i].speed);
    requireFinite(name + ".curvature", commands[i].curvature);
    if (i > 0 && commands[i].t < commands[i - 1].t)
      throw ConfigError(name + ".t", "times must not decrease");
  }
  requireInRange("rate", rate_hz, 0.1, 1000.0);
  requireNonNegative("lead", lead);
}

CommandScript::CommandScript(const CommandScriptConfig& config)
  : config_(config)
  , next_k_(static_cast<std::int64_t>(std::ceil(config.commands.front().t * config.rate_hz - 1e-9)))
  , last_k_(static_cast<std::int64_t>(std::floor(config.commands.back().t * config.rate_hz + 1e-9)))
{
}

ScriptedCommand CommandScript::at(double t) const
{
  ScriptedCommand c;
  c.t = t;
  for (const ScriptedCommand& s : config_.commands)
  {
    if (s.t > t + 1e-9)
      break;
    c.speed = s.speed;
    c.curvature = s.curvature;
  }
  return c;
}

std::vector<ScriptedCommand> CommandScript::due(double now)
{
  std::vector<ScriptedCommand> out;
  // Emission times are k / rate from the index, never accumulated, so every run stamps identically.
  while (next_k_ <= last_k_ && static_cast<double>(next_k_) / config_.rate_hz <= now + config_.lead + 1e-9)
  {
    out.push_back(at(static_cast<double>(next_k_) / config_.rate_hz));
    ++next_k_;
  }
  finished_ = next_k_ > last_k_;
  return out;
}

}  // namespace romeo
