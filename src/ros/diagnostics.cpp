#include "romeo/ros/diagnostics.h"

#include <algorithm>
#include <cmath>

#include <diagnostic_msgs/DiagnosticArray.h>

#include "romeo/core/config_check.h"
#include "romeo/ros/params.h"
#include "romeo/ros/queue_call.h"

namespace romeo
{
namespace
{
using Level = diagnostic_msgs::DiagnosticStatus;

constexpr double kRateTolerance = 0.1;  // ±10 % of the expected rate
constexpr int kRateWindow = 5;          // periods the measured rate averages over

const char* failureText(SessionEvent e)
{
  switch (e)
  {
    case SessionEvent::OpenFailed:
      return "cannot open";
    case SessionEvent::ConfigureFailed:
      return "device did not come up";
    case SessionEvent::Lost:
      return "lost";
    case SessionEvent::Silent:
      return "silent";
    default:
      return "failed";
  }
}

std::string seconds(double s)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", s);
  return buf;
}
}  // namespace

double readDiagnosticPeriod(const ros::NodeHandle& pnh)
{
  double period = 1.0;
  std::string key;
  if (pnh.searchParam("diagnostic_period", key))
    readParam(pnh, key, period);
  if (period != 0.0)
    requireInRange("diagnostic_period", period, 0.1, 60.0);
  return period;
}

// --- Rate ---

Rate::Task::Task(double hz, const std::string& name)
  : expected(hz), status(diagnostic_updater::FrequencyStatusParam(&expected, &expected, kRateTolerance, kRateWindow),
                         name)
{
}

void Rate::setExpected(double hz)
{
  if (!task_)
    return;
  std::lock_guard<std::mutex> lock(task_->mutex);
  task_->expected = hz;
}

// --- DiagnosticsClock ---

DiagnosticsClock& DiagnosticsClock::instance()
{
  static DiagnosticsClock clock;
  return clock;
}

DiagnosticsClock::~DiagnosticsClock()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable())
    thread_.join();
  // At exit roscpp may already be gone: the publication is not unadvertised then (remove() does it
  // when the last component goes).
  probe_.release();
}


int DiagnosticsClock::add(double period, ros::CallbackQueueInterface* queue, std::uint64_t owner,
                          std::function<void()> fn)
{
  std::lock_guard<std::mutex> lock(mutex_);
  // On the period's grid of the steady clock: every entry of a period fires at the same instants.
  const double now = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  const double next = (std::floor(now / period) + 1.0) * period;
  Entry e{ period,
           Clock::time_point(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(next))),
           queue, owner, std::move(fn) };
  const int id = next_id_++;
  entries_.emplace(id, std::move(e));
  if (!probe_)
    probe_ = std::make_unique<ros::Publisher>(
        ros::NodeHandle().advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 1000));
  if (!thread_.joinable())
    thread_ = std::thread([this] { run(); });
  wake_.notify_all();
  return id;
}

void DiagnosticsClock::remove(int id)
{
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.erase(id);
  if (entries_.empty())
    probe_.reset();
}

void DiagnosticsClock::run()
{
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_)
  {
    Clock::time_point soonest = Clock::now() + std::chrono::seconds(60);
    for (const auto& kv : entries_)
      soonest = std::min(soonest, kv.second.next);
    wake_.wait_until(lock, soonest);
    if (stop_)
      break;
    const Clock::time_point now = Clock::now();
    // Once per wake-up, not per component: a publisher's subscriber count is a linear search of the
    // process's publications, and a fleet has thousands.
    const bool listened = probe_ && probe_->getNumSubscribers() > 0;
    for (auto& kv : entries_)
    {
      Entry& e = kv.second;
      if (e.next > now)
        continue;
      // Under the lock: once remove() has returned, nothing more is queued for the entry.
      if (listened)
        queueCall(e.queue, e.owner, e.fn);
      const auto step = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(e.period));
      e.next += step;
      if (e.next <= now)  // fell behind (a suspended process): on the grid again, no burst
        e.next = now + step - (now - e.next) % step;
    }
  }
}

// --- Diagnostics ---

Diagnostics::Diagnostics(ros::NodeHandle nh, const std::string& name, const std::string& hardware_id, double period)
  : nh_(nh), name_(name), hardware_id_(hardware_id), period_(period)
{
  if (!enabled())
    return;
  clock_id_ = DiagnosticsClock::instance().add(period_, nh_.getCallbackQueue(), reinterpret_cast<std::uint64_t>(this),
                                               [this] { update(); });
}

Diagnostics::~Diagnostics()
{
  if (clock_id_ < 0)
    return;
  DiagnosticsClock::instance().remove(clock_id_);
  nh_.getCallbackQueue()->removeByID(reinterpret_cast<std::uint64_t>(this));
}

void Diagnostics::add(const std::string& task, Fill fill)
{
  if (!enabled())
    return;
  tasks_.emplace_back(task, fill);
  if (updater_)
    updater_->add(task, fill);
}

Rate Diagnostics::addRate(const std::string& task, double hz, Idle idle)
{
  Rate r;
  if (!enabled())
    return r;
  r.task_ = std::make_shared<Rate::Task>(hz, task);
  std::shared_ptr<Rate::Task> t = r.task_;
  add(task, [t, idle](DiagnosticStatus& s) {
    std::lock_guard<std::mutex> lock(t->mutex);
    t->status.run(s);
    if (s.level == Level::OK || !idle)
      return;
    const std::string why = idle();
    if (!why.empty())
      s.summary(Level::OK, why);
  });
  return r;
}

void Diagnostics::update()
{
  // Queued only while someone listens (DiagnosticsClock).
  if (!updater_)
  {
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh_, nh_, name_);
    updater_->setHardwareID(hardware_id_);
    for (const auto& t : tasks_)
      updater_->add(t.first, t.second);
  }
  updater_->force_update();
}

// --- driver lines ---

void fillConnectionStatus(DiagnosticStatus& s, SerialSession& session, const SerialSessionConfig& config)
{
  const SessionStatus st = session.status();
  const std::optional<CaptureStatus> capture = session.capture();
  const std::optional<ReplayStats> replay = session.replay();
  switch (st.state)
  {
    case LineState::Starting:
      s.summary(Level::WARN, "starting");
      break;
    case LineState::Waiting:
      s.summary(Level::WARN, "waiting for the port: " + st.message);
      break;
    case LineState::Configuring:
      s.summary(Level::WARN, "open; configuring the device");
      break;
    case LineState::Connected:
      s.summary(Level::OK, "connected at " + std::to_string(st.baud) + " baud");
      break;
    case LineState::Retrying:
      s.summary(Level::ERROR, st.message);
      break;
    case LineState::Finished:
      s.summary(Level::OK, "replay finished");
      break;
  }
  if (s.level == Level::OK && capture && !capture->error.empty())
    s.summary(Level::WARN, capture->error);
  if (s.level == Level::OK && replay && (replay->write_mismatches > 0 || replay->baud_mismatches > 0))
    s.summary(Level::WARN, "the driver's start-up differs from the recorded one (other parameters?)");

  static const char* const kStates[] = { "starting", "waiting", "configuring", "connected", "retrying", "finished" };
  s.add("line", session.describe());
  s.add("state", std::string(kStates[static_cast<int>(st.state)]) +
                     (st.state == LineState::Retrying ? std::string(" (") + failureText(st.last_failure) + ")" : ""));
  s.add("last event", st.message.empty() ? std::string("none") : st.message);
  s.add("baud", st.baud > 0 ? std::to_string(st.baud) : std::string("n/a (closed)"));
  s.add("configured baud", config.baud);
  s.add("connections", st.connections);
  s.add("reconnects", st.connections > 0 ? st.connections - 1 : 0);
  s.add("losses", st.losses);
  s.add("failed attempts in a row", st.failures);
  s.add("retry in (s)", st.state == LineState::Retrying ? seconds(st.retry_in) : std::string("n/a"));
  s.add("bytes read", st.bytes_read);
  s.add("bytes written", st.bytes_written);
  s.add("last byte (s ago)", st.since_data >= 0.0 ? seconds(st.since_data) : std::string("n/a"));
  s.add("data timeout (s)", seconds(config.data_timeout));
  s.add("modem lines", describeModemLines(session.modemLines()));
  if (capture)
  {
    s.add("capture", capture->path);
    s.add("capture records", capture->records);
    s.add("capture bytes", capture->bytes);
    s.add("capture error", capture->error.empty() ? std::string("none") : capture->error);
  }
  else
  {
    s.add("capture", "off");
  }
  if (replay)
  {
    s.add("replay", config.replay);
    s.add("replay rate", config.replay_rate > 0.0 ? seconds(config.replay_rate) : std::string("as fast as possible"));
    s.add("replay records", std::to_string(replay->records_played) + " of " + std::to_string(replay->records_total));
    s.add("replay bytes delivered", replay->bytes_delivered);
    s.add("replay writes discarded", replay->writes_discarded);
    s.add("replay write mismatches", replay->write_mismatches + replay->baud_mismatches);
  }
}

void addConnectionStatus(Diagnostics& d, SerialSession& session, const SerialSessionConfig& config)
{
  d.add("connection", [&session, config](DiagnosticStatus& s) { fillConnectionStatus(s, session, config); });
}

void addDecodeStatus(Diagnostics& d, std::function<DecodeCounts()> counts)
{
  auto last = std::make_shared<DecodeCounts>();
  d.add("data", [counts, last](DiagnosticStatus& s) {
    const DecodeCounts c = counts();
    const std::uint64_t checksum = c.checksum - last->checksum, malformed = c.malformed - last->malformed;
    if (checksum + malformed > 0)
      s.summaryf(Level::WARN, "%llu checksum errors, %llu malformed since the last report",
                 static_cast<unsigned long long>(checksum), static_cast<unsigned long long>(malformed));
    else
      s.summary(Level::OK, "no errors since the last report");
    s.add("decoded", c.decoded);
    s.add("checksum errors", c.checksum);
    s.add("malformed", c.malformed);
    s.add("garbage bytes", c.garbage_bytes);
    for (const auto& e : c.extra)
      s.add(e.first, e.second);
    *last = c;
  });
}

DriverDiagnosticsConfig readDriverDiagnosticsConfig(const ros::NodeHandle& pnh, double default_rate)
{
  DriverDiagnosticsConfig c;
  c.period = readDiagnosticPeriod(pnh);
  c.expected_rate = default_rate;
  readParam(pnh, "expected_rate", c.expected_rate);
  requirePositive("expected_rate", c.expected_rate);
  return c;
}

DriverDiagnostics::DriverDiagnostics(ros::NodeHandle nh, const std::string& name, SerialSession& session,
                                     const SerialSessionConfig& config, const DriverDiagnosticsConfig& diagnostics,
                                     const std::string& topic)
  : diagnostics_(nh, name, session.linePath(), diagnostics.period)
{
  // Where the line goes, whether or not diagnostics run: ~capture_file is the file actually written.
  if (const std::optional<CaptureStatus> c = session.capture())
  {
    ros::NodeHandle().setParam(name + "/capture_file", c->path);
    ROS_INFO("[%s] recording the line into %s", name.c_str(), c->path.c_str());
  }
  if (session.replay())
  {
    const std::string pace = config.replay_rate > 0.0 ? "rate " + seconds(config.replay_rate) : "as fast as possible";
    ROS_INFO("[%s] replaying %s (%s); the driver's writes go nowhere", name.c_str(), config.replay.c_str(),
             pace.c_str());
  }
  addConnectionStatus(diagnostics_, session, config);
  rate_ = diagnostics_.addRate(topic + " rate", diagnostics.expected_rate, [&session] {
    // A line that is down is the connection status's ERROR; the rate says why it has no events.
    const LineState s = session.status().state;
    return s == LineState::Finished ? std::string("replay finished") : std::string();
  });
  addDecodeStatus(diagnostics_, [this] {
    std::lock_guard<std::mutex> lock(mutex_);
    return counts_;
  });
}

}  // namespace romeo
