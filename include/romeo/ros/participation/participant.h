// The client helper of romeo's lockstep for a roscpp node: exact participation (docs/fleets.md, "Guidance
// in the loop"). Header only: a node outside this package includes it and links roscpp and its messages
// (romeo's JoinLockstep, LockstepInputs, LockstepAnswer). The Python helper, romeo.lockstep, does the same.
//
//   romeo::LockstepParticipant p(0.05, 0.05);                         // period, lag (s)
//   p.subscribe<sensor_msgs::LaserScan>("/romeo1/scan", scanCb);      // instead of nh.subscribe
//   auto cmd = p.advertise<romeo::DriveCommand>("/romeo1/cmd", 100);  // instead of nh.advertise
//   p.onStep([&](double t) { ... cmd.publish(c); });                  // answer time t
//   if (!p.join(60.0)) return 1;                                      // a FATAL said why
//   ros::waitForShutdown();
//
// For every time t = k * period the clock says, once everything it was handed up to t is done, the last
// header.seq it has published on each input; the helper hands the node exactly those messages (ordered by
// stamp, then by the order of subscribe(), whatever order they arrived in), calls the step callback, and
// tells the clock that t is answered with how many messages it has published on each output. What the
// step callback publishes is stamped t, and drives the vehicle from t + lag on. Callbacks run one at a time
// on the helper's own thread. Read the time from t, not ros::Time::now() (that depends on when /clock
// arrived). A gap in an input's header.seq (a message lost on the way) is an ERROR, and the node then waits.
// After a reset of the simulation (sim_clock/reset) the helper drops what it holds of the old run and calls
// the node's reset callback (onReset) first.
#ifndef ROMEO_ROS_PARTICIPATION_PARTICIPANT_H
#define ROMEO_ROS_PARTICIPATION_PARTICIPANT_H

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <ros/callback_queue.h>
#include <ros/message_traits.h>
#include <ros/publication.h>
#include <ros/ros.h>
#include <ros/topic_manager.h>

#include "romeo/JoinLockstep.h"
#include "romeo/LockstepAnswer.h"
#include "romeo/LockstepInputs.h"
#include "romeo/ros/participation/input_gate.h"

namespace romeo
{

class LockstepParticipant
{
  struct Counted;

public:
  /// A publisher of the participant: stamps what the step callback publishes with its time, and counts.
  template <class M>
  class Output
  {
  public:
    void publish(const boost::shared_ptr<M>& msg) const
    {
      if constexpr (ros::message_traits::HasHeader<M>::value)
        if (owner_->answering_)
          msg->header.stamp = stampOf(owner_->time_);
      counted_->pub.publish(msg);
      ++counted_->count;
    }
    std::string getTopic() const { return counted_->pub.getTopic(); }

  private:
    friend class LockstepParticipant;
    const LockstepParticipant* owner_ = nullptr;
    std::shared_ptr<Counted> counted_;
  };

  /// period (s): this node answers every k * period; lag (s): the clock may run that far ahead of its last
  /// answer. Both multiples of the clock's step, lag at least one step. nh: where topics are resolved.
  LockstepParticipant(double period, double lag, ros::NodeHandle nh = ros::NodeHandle())
    : period_(period), lag_(lag), name_(ros::this_node::getName()), nh_(nh)
  {
    nh_.setCallbackQueue(&queue_);
  }
  ~LockstepParticipant()
  {
    if (spinner_)
      spinner_->stop();
  }
  LockstepParticipant(const LockstepParticipant&) = delete;
  LockstepParticipant& operator=(const LockstepParticipant&) = delete;

  /// An input: a topic of the simulation (numbered header.seq); callback(msg) on the helper's thread.
  template <class M>
  void subscribe(const std::string& topic, std::function<void(const boost::shared_ptr<const M>&)> callback)
  {
    static_assert(ros::message_traits::HasHeader<M>::value, "lockstep inputs carry a numbered header");
    const std::size_t i = inputs_.size();
    inputs_.emplace_back();
    inputs_[i].sub = nh_.subscribe<M>(
        topic, 100000,
        [this, i, callback](const boost::shared_ptr<const M>& m) {
          gate_->take(i, m->header.seq, m->header.stamp.toNSec(), [callback, m] { callback(m); });
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    inputs_[i].topic = inputs_[i].sub.getTopic();
  }

  template <class M>
  Output<M> advertise(const std::string& topic, std::uint32_t queue_size)
  {
    auto c = std::make_shared<Counted>();
    c->pub = nh_.advertise<M>(topic, queue_size);
    outputs_.push_back(c);
    Output<M> o;
    o.owner_ = this;
    o.counted_ = c;
    return o;
  }

  /// step(t): every input message up to t has been handed to its callback; publish the answer to t.
  void onStep(std::function<void(double)> step) { step_ = std::move(step); }
  /// reset(t0): the simulation was reset (sim_clock/reset) and starts over at t0 (s): forget the old run.
  /// Called on the helper's thread, before any message of the new run is handed over.
  void onReset(std::function<void(double)> reset) { reset_ = std::move(reset); }

  /// Joins the lockstep (before simulated time starts, for runs that replay: list the node in the clock's
  /// `participants`); false (after a FATAL saying why) if refused or not joined within timeout_s.
  bool join(double timeout_s)
  {
    gate_ = std::make_unique<InputGate>(
        inputs_.size(), [this](double t) { answer(t); },
        [this](std::size_t i, std::uint32_t seq, std::int64_t last) {
          ROS_ERROR("[%s] lockstep input %s: header.seq %u after %ld, %ld message(s) lost on the way (a publisher "
                    "queue too short for the lag?)",
                    name_.c_str(), inputs_[i].topic.c_str(), seq, static_cast<long>(last),
                    static_cast<long>(seq - last - 1));
        });
    answer_pub_ = nh_.advertise<LockstepAnswer>(name_ + "/lockstep/answer", 1000);
    announce_sub_ = nh_.subscribe<LockstepInputs>(
        name_ + "/lockstep/inputs", 100000, [this](const LockstepInputs::ConstPtr& a) {
          if (!a->restart)
            return gate_->announce(a->t, a->seqs);
          gate_->restart(a->seqs);
          if (reset_)
            reset_(a->t);
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
    spinner_->start();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                                 std::chrono::duration<double>(timeout_s));
    ros::NodeHandle root;
    ros::ServiceClient client = root.serviceClient<JoinLockstep>("/lockstep/join");
    JoinLockstep srv;
    srv.request.participant = name_;
    for (const Input& in : inputs_)
      srv.request.inputs.push_back(in.topic);
    for (const auto& o : outputs_)
      srv.request.outputs.push_back(o->pub.getTopic());
    srv.request.period = period_;
    srv.request.lag = lag_;
    std::string why = "/lockstep/join does not answer", manager;
    while (ros::ok() && std::chrono::steady_clock::now() < deadline)
    {
      srv.request.ready = ready(manager);
      if (client.call(srv))
      {
        why = srv.response.message;
        manager = srv.response.manager;
        if (srv.response.status == JoinLockstep::Response::JOINED)
          return true;
        if (srv.response.status == JoinLockstep::Response::REFUSED)
        {
          ROS_FATAL("the lockstep refused %s: %s", name_.c_str(), why.c_str());
          return false;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ROS_FATAL("%s did not join the lockstep within %.0f s: %s", name_.c_str(), timeout_s, why.c_str());
    return false;
  }

  /// Input messages lost on the way (gaps in header.seq).
  std::uint64_t gaps() const { return gate_ ? gate_->gaps() : 0; }

  /// ros::Time of t (s), to the nanosecond.
  static ros::Time stampOf(double t)
  {
    ros::Time s;
    s.fromNSec(static_cast<std::uint64_t>(std::llround(t * 1e9)));
    return s;
  }

private:
  struct Counted
  {
    ros::Publisher pub;
    std::uint64_t count = 0;
  };
  struct Input
  {
    std::string topic;
    ros::Subscriber sub;
  };

  /// node subscribes to this process's publication of topic, and its connection is up (roscpp's bus info).
  static bool subscribedBy(const std::string& topic, const std::string& node)
  {
    const ros::PublicationPtr p = ros::TopicManager::instance()->lookupPublication(topic);
    if (!p || node.empty())
      return false;
    XmlRpc::XmlRpcValue info;
    info.setSize(0);
    p->getInfo(info);
    for (int i = 0; i < info.size(); ++i)
      if (static_cast<std::string>(info[i][1]) == node)
        return true;
    return false;
  }

  /// This side's links are up: the manager subscribes to the answers and outputs, the inputs and the
  /// announcements have a publisher (the clock checks its side of those).
  bool ready(const std::string& manager) const
  {
    if (!subscribedBy(answer_pub_.getTopic(), manager) || announce_sub_.getNumPublishers() == 0)
      return false;
    for (const Input& in : inputs_)
      if (in.sub.getNumPublishers() == 0)
        return false;
    for (const auto& o : outputs_)
      if (!subscribedBy(o->pub.getTopic(), manager))
        return false;
    return true;
  }

  void answer(double t)
  {
    time_ = t;
    answering_ = true;
    if (step_)
      step_(t);
    answering_ = false;
    auto answer = boost::make_shared<LockstepAnswer>();
    answer->t = t;
    for (const auto& o : outputs_)
      answer->counts.push_back(o->count);
    answer_pub_.publish(answer);
  }

  double period_, lag_;
  std::string name_;
  ros::CallbackQueue queue_;
  ros::NodeHandle nh_;
  std::vector<Input> inputs_;
  std::vector<std::shared_ptr<Counted>> outputs_;
  std::function<void(double)> step_, reset_;
  ros::Publisher answer_pub_;
  ros::Subscriber announce_sub_;
  std::unique_ptr<InputGate> gate_;  ///< made by join(), once the inputs are known
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  double time_ = 0.0;
  bool answering_ = false;
};

}  // namespace romeo

#endif  // ROMEO_ROS_PARTICIPATION_PARTICIPANT_H
