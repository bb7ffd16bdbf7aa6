#include "romeo/ros/participation/exact_participants.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include <ros/master.h>
#include <ros/publication.h>
#include <ros/topic_manager.h>

#include "romeo/LockstepInputs.h"
#include "romeo/core/participation/participation_config.h"
#include "romeo/ros/common/node_ping.h"

namespace romeo
{
namespace
{
using JoinClock = std::chrono::steady_clock;
constexpr double kParticipantJoinReport = 5.0;  // s between "waiting for ... to join" lines
constexpr double kParticipantPing = 0.5;        // s a participant's node has to answer getPid in a report

// The destination nodes of this process's publication of topic (roscpp's bus info): a subscriber is
// listed once its connection is up, so a message published now reaches it.
bool subscribedBy(const std::string& topic, const std::string& node)
{
  const ros::PublicationPtr p = ros::TopicManager::instance()->lookupPublication(topic);
  if (!p)
    return false;
  XmlRpc::XmlRpcValue info;
  info.setSize(0);
  p->getInfo(info);
  for (int i = 0; i < info.size(); ++i)
    if (static_cast<std::string>(info[i][1]) == node)
      return true;
  return false;
}

std::string nodeList(const std::vector<std::string>& names)
{
  std::string s;
  for (const std::string& n : names)
    s += (s.empty() ? "'" : ", '") + n + "'";
  return s;
}

// A node killed with SIGKILL stays registered with the master: ask the node itself.
std::string nodeState(const std::string& node)
{
  const std::string uri = lookupNode(node);
  if (uri.empty())
    return "its node is not on the master (it left or died)";
  if (!nodeAnswers(uri, kParticipantPing))
    return "its node does not answer at " + uri + " (died?)";
  return "its node is running";
}
}  // namespace

ExactParticipants::ExactParticipants(ros::NodeHandle nh, StepBarrier& barrier, CommandDelays& delays, double step,
                                     double stall_report, const std::string& log_name)
  : nh_(nh), tap_nh_(nh), barrier_(barrier), delays_(delays), step_(step), stall_report_(stall_report), log_name_(log_name)
{
  tap_nh_.setCallbackQueue(&tap_queue_);
  join_srv_ = nh_.advertiseService("/lockstep/join", &ExactParticipants::joinCb, this);
}

ExactParticipants::~ExactParticipants()
{
  join_srv_.shutdown();
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& kv : participants_)
  {
    Participant& p = *kv.second;
    p.answers.shutdown();
    for (ros::Subscriber& s : p.output_taps)
      s.shutdown();
    for (const std::string& o : p.outputs)
      delays_.erase(o);
    if (p.member >= 0)
      barrier_.leave(p.member);
  }
  for (auto& kv : taps_)
    kv.second.shutdown();
}

void ExactParticipants::open()
{
  open_ = true;
}

void ExactParticipants::setUp(Participant& p)
{
  p.announce = nh_.advertise<LockstepInputs>(p.name + "/lockstep/inputs", 1000);
  const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
  p.answers = nh_.subscribe<LockstepAnswer>(
      p.name + "/lockstep/answer", 1000, [this, &p](const LockstepAnswer::ConstPtr& a) { answerCb(p, a); },
      ros::VoidConstPtr(), fast);
  p.received.assign(p.outputs.size(), 0);
  // A MessageEvent callback, spelled out: given a lambda, roscpp would take the shared_ptr overload and make
  // an event without the connection header (no publisher name).
  using Event = const ros::MessageEvent<topic_tools::ShapeShifter const>&;
  for (std::size_t i = 0; i < p.outputs.size(); ++i)
    p.output_taps.push_back(nh_.subscribe<topic_tools::ShapeShifter, Event>(
        p.outputs[i], 1000, boost::function<void(Event)>([this, &p, i](Event ev) { outputCb(p, i, ev); }),
        ros::VoidConstPtr(), fast));
  for (const std::string& in : p.inputs)
    if (!taps_.count(in))
    {
      tapped_ = true;
      last_seq_[in] = -1;
      taps_[in] = tap(in, ros::TopicManager::instance()->lookupPublication(in)->getDataType());
    }
}

std::string ExactParticipants::missingLinks(const Participant& p) const
{
  if (!subscribedBy(p.announce.getTopic(), p.name))
    return "its subscription to " + p.announce.getTopic();
  for (const std::string& in : p.inputs)
    if (!subscribedBy(in, p.name))
      return "its subscription to " + in;
  if (p.answers.getNumPublishers() == 0)
    return "its publisher of " + p.answers.getTopic();
  for (std::size_t i = 0; i < p.outputs.size(); ++i)
    if (p.output_taps[i].getNumPublishers() == 0)
      return "a publisher of its output " + p.outputs[i];
  return "";
}

bool ExactParticipants::joinCb(JoinLockstep::Request& req, JoinLockstep::Response& res)
{
  res.manager = ros::this_node::getName();
  res.time = barrier_.time();
  auto answer = [&res](std::uint8_t status, const std::string& message) {
    res.status = status;
    res.message = message;
    return true;
  };
  if (!open_)
    return answer(JoinLockstep::Response::RETRY, "the simulation is still loading");
  if (req.participant.empty() || req.participant[0] != '/')
    return answer(JoinLockstep::Response::REFUSED, "participant must be a node's global name (got '" + req.participant + "')");
  const std::string problem = exactJoinProblem(req.period, req.lag, step_);
  if (!problem.empty())
    return answer(JoinLockstep::Response::REFUSED, problem);
  for (const std::string& in : req.inputs)
  {
    const std::string why = inputProblem(in);
    if (!why.empty())
      return answer(JoinLockstep::Response::REFUSED, why);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  std::unique_ptr<Participant>& slot = participants_[req.participant];
  if (!slot)
  {
    slot = std::make_unique<Participant>();
    slot->name = req.participant;
    slot->inputs = req.inputs;
    slot->outputs = req.outputs;
    slot->period = req.period;
    slot->lag = req.lag;
    setUp(*slot);
  }
  Participant& p = *slot;
  if (p.inputs != req.inputs || p.outputs != req.outputs || p.period != req.period || p.lag != req.lag)
    return answer(JoinLockstep::Response::REFUSED, "'" + p.name + "' already asked to join with other topics, period or lag");
  if (p.member >= 0)
    return answer(JoinLockstep::Response::JOINED, "joined at " + std::to_string(p.joined_at) + " s");
  p.waiting = req.ready ? missingLinks(p) : "its own side to connect";
  if (!p.waiting.empty())
    return answer(JoinLockstep::Response::RETRY, "waiting for " + p.waiting);
  for (const std::string& o : p.outputs)
    delays_.set(o, p.lag + step_);
  p.joined_at = barrier_.time();
  p.member = barrier_.joinExternal(p.name, p.period, p.lag);
  if (started_)
    ROS_WARN("[%s] exact participant '%s' joined the lockstep at %.3f s, after simulated time started: what it "
             "computes starts at a time that depends on when it joined, so the run does not replay; list it in "
             "participants",
             log_name_.c_str(), p.name.c_str(), p.joined_at);
  else
    ROS_INFO("[%s] exact participant '%s' joined the lockstep (period %g s, lag %g s, %zu inputs, %zu outputs)",
             log_name_.c_str(), p.name.c_str(), p.period, p.lag, p.inputs.size(), p.outputs.size());
  res.time = p.joined_at;
  return answer(JoinLockstep::Response::JOINED, "joined");
}

bool ExactParticipants::waitFor(const std::vector<std::string>& names, double join_timeout, const std::atomic<bool>& stop)
{
  const auto since = JoinClock::now();
  auto next_report = since + std::chrono::duration_cast<JoinClock::duration>(std::chrono::duration<double>(kParticipantJoinReport));
  while (!stop)
  {
    std::vector<std::string> missing;
    std::string why;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const std::string& n : names)
      {
        const auto it = participants_.find(n);
        if (it == participants_.end() || it->second->member < 0)
        {
          missing.push_back(n);
          if (it != participants_.end() && !it->second->waiting.empty())
            why += "; '" + n + "' waits for " + it->second->waiting;
        }
      }
      if (missing.empty())
      {
        started_ = true;
        return true;
      }
    }
    const auto now = JoinClock::now();
    const double waited = std::chrono::duration<double>(now - since).count();
    if (waited >= join_timeout)
    {
      ROS_FATAL("[%s] exact participant(s) %s did not join the lockstep within %.0f s (join_timeout)%s: simulated "
                "time does not start",
                log_name_.c_str(), nodeList(missing).c_str(), join_timeout, why.c_str());
      return false;
    }
    if (now >= next_report)
    {
      ROS_WARN("[%s] waiting for exact participant(s) %s to join the lockstep (%.0f s of join_timeout %.0f s)%s",
               log_name_.c_str(), nodeList(missing).c_str(), waited, join_timeout, why.c_str());
      next_report = now + std::chrono::duration_cast<JoinClock::duration>(std::chrono::duration<double>(kParticipantJoinReport));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

void ExactParticipants::announce(double t, const std::atomic<bool>& stop)
{
  if (!tapped_)
    return;
  std::vector<Participant*> due;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& kv : participants_)
    {
      Participant& p = *kv.second;
      if (p.member >= 0 && t >= p.joined_at - 1e-9 && onGrid(t, p.period))
        due.push_back(&p);
    }
  }
  if (due.empty())
  {
    tap_queue_.callAvailable(ros::WallDuration());  // keeps the taps' queue short between announcements
    return;
  }
  // What the members were handed up to t has all been done, and published, once their queues are empty
  // (a callback that publishes to another member queues its work there before it counts itself off).
  const auto since = JoinClock::now();
  double reported = 0.0;
  while (!barrier_.waitIdle(0.1))
  {
    if (stop)
      return;
    const double waited = std::chrono::duration<double>(JoinClock::now() - since).count();
    if (waited >= reported + stall_report_)
    {
      reported = waited;
      ROS_WARN("[%s] the inputs at %.3f s of %zu exact participant(s) wait for the manager's members to finish "
               "what they were handed (%.1f s so far)",
               log_name_.c_str(), t, due.size(), waited);
    }
  }
  // The taps' callbacks were queued inside those publishes (typedTap): they are all here now.
  tap_queue_.callAvailable(ros::WallDuration());
  std::lock_guard<std::mutex> lock(mutex_);
  for (Participant* p : due)
  {
    auto msg = boost::make_shared<LockstepInputs>();
    msg->t = t;
    for (const std::string& in : p->inputs)
      msg->seqs.push_back(last_seq_[in]);
    p->announce.publish(msg);
    ++p->announced;
  }
}

void ExactParticipants::drain(double timeout, const std::atomic<bool>& stop)
{
  const auto since = JoinClock::now();
  while (!stop)
  {
    std::string open;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto& kv : participants_)
        if (kv.second->member >= 0 && kv.second->answered < kv.second->announced)
          open += (open.empty() ? "'" : ", '") + kv.first + "'";
    }
    if (open.empty())
      return;
    if (std::chrono::duration<double>(JoinClock::now() - since).count() >= timeout)
    {
      ROS_WARN("[%s] reset: exact participant(s) %s did not answer all they were told of the old run within %.0f s: "
               "a late command of theirs may reach the new run, which then may not replay",
               log_name_.c_str(), open.c_str(), timeout);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void ExactParticipants::restart(double t0)
{
  tap_queue_.callAvailable(ros::WallDuration());  // the taps' last numbers of the old run
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& kv : participants_)
  {
    Participant& p = *kv.second;
    if (p.member < 0)
      continue;
    p.pending.clear();
    p.answered = p.announced = 0;
    p.joined_at = t0;
    auto msg = boost::make_shared<LockstepInputs>();
    msg->t = t0;
    msg->restart = true;
    for (const std::string& in : p.inputs)
      msg->seqs.push_back(last_seq_[in]);
    p.announce.publish(msg);
  }
}

void ExactParticipants::answerCb(Participant& p, const LockstepAnswer::ConstPtr& a)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (a->counts.size() != p.outputs.size())
  {
    ROS_ERROR_THROTTLE(1.0, "[%s] exact participant '%s' answered %.3f s with %zu output counts for %zu outputs: ignored",
                       log_name_.c_str(), p.name.c_str(), a->t, a->counts.size(), p.outputs.size());
    return;
  }
  p.pending.push_back(a);
  settle(p);
}

void ExactParticipants::outputCb(Participant& p, std::size_t output,
                                 const ros::MessageEvent<topic_tools::ShapeShifter const>& ev)
{
  if (ev.getPublisherName() != p.name)
    return;
  std::lock_guard<std::mutex> lock(mutex_);
  ++p.received[output];
  settle(p);
}

void ExactParticipants::settle(Participant& p)
{
  // This tap subscribed after the vehicles' command inputs: roscpp queued the command for them first, so it
  // is ahead of the step the clock ticks next.
  while (!p.pending.empty())
  {
    const LockstepAnswer& a = *p.pending.front();
    for (std::size_t i = 0; i < a.counts.size(); ++i)
      if (p.received[i] < a.counts[i])
        return;
    ++p.answered;
    if (p.member >= 0)
      barrier_.report(p.member, a.t);
    p.pending.pop_front();
  }
}

std::vector<ParticipantView> ExactParticipants::views() const
{
  std::vector<ParticipantView> out;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& kv : participants_)
  {
    const Participant& p = *kv.second;
    if (p.member < 0)
      continue;
    ParticipantView v;
    v.name = p.name;
    v.kind = "exact participant";
    v.member = p.member;
    v.answered = p.answered > 0;
    out.push_back(std::move(v));
  }
  return out;
}

std::string ExactParticipants::detail(const ParticipantView& v) const
{
  std::string s = nodeState(v.name);
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = participants_.find(v.name);
  if (it == participants_.end() || it->second->pending.empty())
    return s;
  const Participant& p = *it->second;
  const LockstepAnswer& a = *p.pending.front();
  for (std::size_t i = 0; i < a.counts.size(); ++i)
    if (p.received[i] < a.counts[i])
      s += "; its answer to " + std::to_string(a.t) + " s waits for " + std::to_string(a.counts[i] - p.received[i]) +
           " message(s) on " + p.outputs[i];
  return s;
}

}  // namespace romeo
