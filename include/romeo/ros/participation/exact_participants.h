// Exact participation: nodes that join the lockstep through the client helper (participant.h,
// romeo.lockstep) and whose whole closed loop replays bit for bit. A participant declares the topics it
// reads and publishes, its period and its lag (/lockstep/join, romeo/JoinLockstep); for every time t of
// its grid the clock, once every member of the manager has finished all it was handed up to t (the
// manager is idle: StepBarrier::waitIdle), sends it the last header.seq published so far on each of its
// inputs (<participant>/lockstep/inputs); the helper hands the node exactly those messages, in an order
// that does not depend on their arrival, and the node answers t (<participant>/lockstep/answer, with how
// many messages it has published on each output). Its answer counts once that many have reached this
// manager; the clock passes t + lag only then, and its commands take effect lag + step after t, the stamp
// the helper gives them. The node's inputs, its commands and every stream are then the same in every run,
// whatever its compute time. Inputs must be sensor topics published in this manager by members of its
// lockstep (scan, sonar/<i>, gps/fix, gps/vel, gyro, odom, dcx, joint_states, ground_truth).
#ifndef ROMEO_ROS_PARTICIPATION_EXACT_PARTICIPANTS_H
#define ROMEO_ROS_PARTICIPATION_EXACT_PARTICIPANTS_H

#include <atomic>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <topic_tools/shape_shifter.h>

#include "romeo/JoinLockstep.h"
#include "romeo/LockstepAnswer.h"
#include "romeo/core/participation/command_delays.h"
#include "romeo/core/time/step_barrier.h"
#include "romeo/ros/participation/topic_participants.h"

namespace romeo
{

class ExactParticipants
{
public:
  /// nh: the service, answers and output taps go to its callback queue (the participation's own);
  /// step (s): the clock's; stall_report (s): how long the clock waits for the manager to go idle before it
  /// says so.
  ExactParticipants(ros::NodeHandle nh, StepBarrier& barrier, CommandDelays& delays, double step,
                    double stall_report, const std::string& log_name);
  ~ExactParticipants();
  ExactParticipants(const ExactParticipants&) = delete;
  ExactParticipants& operator=(const ExactParticipants&) = delete;

  /// Every member of the simulation is in: joins are accepted from now on.
  void open();
  /// Waits until every one of names has joined (WARN every 5 s); false if stopped, or after join_timeout
  /// (s) with a FATAL naming the missing ones.
  bool waitFor(const std::vector<std::string>& names, double join_timeout, const std::atomic<bool>& stop);
  /// The clock thread, after handing out the times up to t: tells each participant due at t that its
  /// inputs up to t are complete.
  void announce(double t, const std::atomic<bool>& stop);
  /// Run control's reset, before anything is rebuilt: waits until every participant has answered every time
  /// it was told of (and its messages are in), up to timeout (wall s; then a WARN: the new run may not replay).
  void drain(double timeout, const std::atomic<bool>& stop);
  /// The run has started over at t0 (s): each participant is told (LockstepInputs.restart), with the last
  /// header.seq of each input so far, so that its helper drops what it still holds of the old run.
  void restart(double t0);
  std::vector<ParticipantView> views() const;
  /// Whether v's node is on the master (a round trip: for reports only), what its answer waits for.
  std::string detail(const ParticipantView& v) const;

private:
  struct Participant
  {
    std::string name;
    std::vector<std::string> inputs, outputs;
    double period = 0.0, lag = 0.0;
    double joined_at = 0.0;  ///< s: the clock's time when it joined
    int member = -1;         ///< in the barrier, once joined
    ros::Publisher announce;
    ros::Subscriber answers;
    std::vector<ros::Subscriber> output_taps;
    std::vector<std::uint64_t> received;  ///< per output: messages from it that reached this manager
    std::deque<LockstepAnswer::ConstPtr> pending;  ///< answers whose messages are not all in yet
    std::uint64_t answered = 0;
    std::uint64_t announced = 0;  ///< times it was told of
    std::string waiting;  ///< what its join waits for (the last RETRY)
  };
  bool joinCb(JoinLockstep::Request& req, JoinLockstep::Response& res);
  /// "" when this manager's side of p's links is up, else what is missing (mutex_ held).
  std::string missingLinks(const Participant& p) const;
  void setUp(Participant& p);  ///< its publisher, subscribers and taps (mutex_ held)
  void answerCb(Participant& p, const LockstepAnswer::ConstPtr& a);
  void outputCb(Participant& p, std::size_t output, const ros::MessageEvent<topic_tools::ShapeShifter const>& ev);
  void settle(Participant& p);  ///< reports the answers whose messages are all in (mutex_ held)
  /// "" if topic can be an input (published here, of a sensor type the lockstep taps), else why not.
  static std::string inputProblem(const std::string& topic);
  ros::Subscriber tap(const std::string& topic, const std::string& type);  ///< records its last seq

  ros::NodeHandle nh_;
  ros::CallbackQueue tap_queue_;  ///< the inputs' taps: drained by the clock thread once the manager is idle
  ros::NodeHandle tap_nh_;
  StepBarrier& barrier_;
  CommandDelays& delays_;
  double step_, stall_report_;
  std::string log_name_;
  std::atomic<bool> open_{ false };
  std::atomic<bool> tapped_{ false };  ///< some input is tapped
  mutable std::mutex mutex_;
  std::map<std::string, std::unique_ptr<Participant>> participants_;
  std::map<std::string, ros::Subscriber> taps_;       ///< per input topic
  std::map<std::string, std::int64_t> last_seq_;      ///< per input topic, from its tap
  bool started_ = false;                              ///< a join from now on is late
  ros::ServiceServer join_srv_;
};

}  // namespace romeo

#endif  // ROMEO_ROS_PARTICIPATION_EXACT_PARTICIPANTS_H
