#include "romeo/ros/sim/collision_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <tf2/LinearMath/Quaternion.h>

#include "romeo/Clearance.h"
#include "romeo/Collision.h"
#include "romeo/core/common/config_check.h"

namespace romeo
{
namespace
{
constexpr std::size_t kMarkedContacts = 50;  // the latest contacts shown in rviz

std::string collisionName(int robot_id)
{
  return robot_id < 0 ? "world" : "romeo" + std::to_string(robot_id);
}
}  // namespace

CollisionSetup readCollisionSetup(const ros::NodeHandle& pnh)
{
  CollisionSetup s;
  std::string mode = toString(s.config.mode);
  // YAML 1.1 (rosparam's) reads a bare `collision: off` as false: take it for what the user wrote.
  XmlRpc::XmlRpcValue raw;
  if (pnh.getParam("collision", raw) && raw.getType() == XmlRpc::XmlRpcValue::TypeBoolean)
    mode = static_cast<bool>(raw) ? "true" : "off";
  else
    readParam(pnh, "collision", mode);
  s.config.mode = parseCollisionMode("collision", mode);
  readParam(pnh, "collision_padding", s.config.padding);
  readParam(pnh, "ground_clearance", s.config.ground_clearance);
  readParam(pnh, "clearance_horizon", s.config.clearance_horizon);
  readParam(pnh, "world", s.world);
  std::string unknown = toString(s.unknown_space);
  readParam(pnh, "unknown_space", unknown);
  s.unknown_space = parseUnknownSpace("unknown_space", unknown);
  s.config.validate();
  return s;
}

void loadCollisionWorld(ManagerContext& context, CollisionSetup& setup, const BodyBox& body)
{
  if (setup.config.mode == CollisionMode::Off || setup.world.empty())
    return;
  WorldConfig w;
  w.path = setup.world;
  w.caster.unknown_space = setup.unknown_space;
  w.validate();
  const CollisionShape shape = CollisionShape::fromBox(body.min, body.max, setup.config.padding);
  setup.grid = context.obstacles.acquire(context.worlds.acquire(w), heightBand(shape, setup.config));
}

CollisionMonitor::CollisionMonitor(ros::NodeHandle nh, ManagerContext& context, const CollisionSetup& setup,
                                   const VehicleConfig& vehicle, const RobotFrames& frames,
                                   const std::string& log_name, int robot_id, const BodyBox& body,
                                   Diagnostics& diagnostics)
  : fleet_(context.fleet), log_name_(log_name), robot_(collisionName(robot_id)), frames_(frames), world_(setup.world)
{
  const CollisionShape shape = CollisionShape::fromBox(body.min, body.max, setup.config.padding);
  z_mid_ = 0.5 * (std::max(shape.z_min, heightBand(shape, setup.config).ground_clearance) + shape.z_max);
  collider_ = std::make_unique<Collider>(setup.config, vehicle, robot_id, shape, context.fleet, setup.grid);
  if (setup.config.mode == CollisionMode::Off)
    return;
  if (setup.world.empty())
    ROS_INFO("%s: collision %s with other vehicles only (no `world` parameter)", log_name_.c_str(),
             toString(setup.config.mode));
  collision_pub_ = NumberedPublisher::advertise<romeo::Collision>(nh, "collision", 100);
  clearance_pub_ = NumberedPublisher::advertise<romeo::Clearance>(nh, "clearance", 100);
  marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("collision_markers", 1, true);
  clear_srv_ = TakenOverService::advertise(nh, "clear_collision", &CollisionMonitor::clearCb, this);
  diagnostics.add("collision", [this](DiagnosticStatus& s) { status(s); });
}

void CollisionMonitor::step(VehicleModel& model, const DriveReference& reference, const ros::Time& stamp, double dt)
{
  for (const ContactEvent& e : collider_->step(model, reference, stamp.toSec() - dt, dt))
    report(e);
}

void CollisionMonitor::teleported()
{
  collider_->clearLatch();
}

void CollisionMonitor::control(const VehicleState& state, const ros::Time& stamp)
{
  if (collider_->config().mode == CollisionMode::Off)
    return;
  // Nothing else reads it: skipped while nobody listens, numbered as if published (STYLE.md 11).
  if (clearance_pub_.getNumSubscribers() == 0)
  {
    clearance_pub_.skip();
    return;
  }
  romeo::Clearance::Ptr m(new romeo::Clearance);
  m->header.stamp = stamp;
  m->header.frame_id = frames_.world;
  m->distance = collider_->clearance(state, stamp.toSec());
  clearance_pub_.publish(m);
}

std::string CollisionMonitor::what(int other) const
{
  // An actor by the name it has in the actors file; a vehicle by its namespace.
  const std::string actor = other >= kScriptedOwners ? fleet_.nameOf(other) : "";
  return actor.empty() ? collisionName(other) : actor;
}

void CollisionMonitor::report(const ContactEvent& e)
{
  const bool begin = e.kind == ContactEvent::Begin;
  ros::Time stamp;
  stamp.fromNSec(static_cast<std::uint64_t>(std::llround(e.t * 1e9)));
  romeo::Collision::Ptr m(new romeo::Collision);
  m->header.stamp = stamp;
  m->header.frame_id = frames_.world;
  m->event = begin ? romeo::Collision::BEGIN : romeo::Collision::END;
  m->what = what(e.other);
  m->robot_id = e.other >= kScriptedOwners ? -1 : e.other;  // an actor is no robot
  m->point.x = e.point.x();
  m->point.y = e.point.y();
  m->point.z = z_mid_;
  m->normal.x = e.normal.x();
  m->normal.y = e.normal.y();
  m->speed = e.speed;
  m->relative_speed = begin ? e.relative_speed : 0.0;
  m->pose.position.x = e.pose.x;
  m->pose.position.y = e.pose.y;
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, e.pose.yaw);
  m->pose.orientation.x = q.x();
  m->pose.orientation.y = q.y();
  m->pose.orientation.z = q.z();
  m->pose.orientation.w = q.w();
  m->count = static_cast<std::uint32_t>(collider_->contacts());
  collision_pub_.publish(m);
  if (!begin)
  {
    ROS_INFO("%s: %s clear of %s at t = %.3f s", log_name_.c_str(), robot_.c_str(), m->what.c_str(), e.t);
    return;
  }
  ROS_ERROR("%s: collision: %s hit %s at t = %.3f s at (%.2f, %.2f) m, speed %.2f m/s (closing %.2f m/s), %s",
            log_name_.c_str(), robot_.c_str(), m->what.c_str(), e.t, e.point.x(), e.point.y(), e.speed,
            e.relative_speed, collider_->config().mode == CollisionMode::Report ? "reported" :
                              collider_->config().mode == CollisionMode::Latch  ? "stopped (latched)" :
                                                                                  "stopped");
  // rviz: a red sphere at the point and the impact speed above it.
  visualization_msgs::Marker sphere;
  sphere.header.frame_id = frames_.world;
  sphere.header.stamp = stamp;
  sphere.ns = "collisions";
  sphere.id = static_cast<int>(2 * (e.count % kMarkedContacts));
  sphere.type = visualization_msgs::Marker::SPHERE;
  sphere.action = visualization_msgs::Marker::ADD;
  sphere.pose.position = m->point;
  sphere.pose.orientation.w = 1.0;
  sphere.scale.x = sphere.scale.y = sphere.scale.z = 0.4;
  sphere.color.r = 1.0;
  sphere.color.a = 0.9;
  visualization_msgs::Marker text = sphere;
  text.id = sphere.id + 1;
  text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  text.pose.position.z += 0.6;
  text.scale.x = text.scale.y = 0.0;
  text.scale.z = 0.35;
  text.color.g = text.color.b = 0.2;
  text.color.a = 1.0;
  char label[64];
  std::snprintf(label, sizeof(label), "%s %.2f m/s", m->what.c_str(), e.relative_speed);
  text.text = label;
  // Replace this slot's pair (the oldest contact once kMarkedContacts are shown).
  auto& v = markers_.markers;
  v.erase(std::remove_if(v.begin(), v.end(), [&](const visualization_msgs::Marker& k) { return k.id / 2 == sphere.id / 2; }),
          v.end());
  v.push_back(sphere);
  v.push_back(text);
  marker_pub_.publish(markers_);
}

void CollisionMonitor::status(DiagnosticStatus& s)
{
  using Level = diagnostic_msgs::DiagnosticStatus;
  const Collider& c = *collider_;
  const ContactEvent& last = c.last();
  if (c.inContact())
    s.summaryf(Level::ERROR, "in contact with %s since t = %.3f s (%llu collisions)%s", what(last.other).c_str(),
               last.t, static_cast<unsigned long long>(c.contacts()), c.latched() ? "; latched: call clear_collision" : "");
  else if (c.contacts() > 0)
    s.summaryf(Level::OK, "clear; %llu collisions so far", static_cast<unsigned long long>(c.contacts()));
  else
    s.summary(Level::OK, "no collision");
  s.add("collision", toString(c.config().mode));
  s.add("world", world_.empty() ? "none (other vehicles only)" : world_);
  s.add("collisions", c.contacts());
  s.add("in contact", c.inContact() ? "yes" : "no");
  s.add("latched", c.latched() ? "yes" : "no");
  if (c.contacts() > 0)
  {
    s.add("last collision: with", what(last.other));
    s.addf("last collision: time (s)", "%.3f", last.t);
    s.addf("last collision: point (m, map)", "%.3f, %.3f", last.point.x(), last.point.y());
    s.addf("last collision: speed (m/s)", "%.3f", last.speed);
    s.addf("last collision: closing speed (m/s)", "%.3f", last.relative_speed);
  }
}

bool CollisionMonitor::clearCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  res.success = collider_->clearLatch();
  res.message = res.success ? "latch released" : "not latched";
  return true;
}

}  // namespace romeo
