// What the C++ client helper (participant.h) does with an exact participant's inputs, without ROS (and so
// tested without a master): it holds each message until the clock's announcement covers it, then hands over
// every message up to the announced header.seq of each input, ordered by stamp, then by input, then by seq
// (never by arrival), and then asks for the answer to that time. A message lost on the way (a gap in an
// input's seq: one TCP link per input, which never reorders) is never handed over: no time whose
// announcement covers it is answered, so the clock holds and names the participant. romeo.lockstep.InputGate
// is the same in Python. Header only, like the helper.
#ifndef ROMEO_ROS_PARTICIPATION_INPUT_GATE_H
#define ROMEO_ROS_PARTICIPATION_INPUT_GATE_H

#include <algorithm>
#include <cstdint>
#include <deque>
#include <functional>
#include <tuple>
#include <utility>
#include <vector>

namespace romeo
{

/// Not thread-safe: the helper calls it from its one thread.
class InputGate
{
public:
  /// step(t): everything announced up to t has been delivered, answer t. lost(input, seq, last): a gap.
  InputGate(std::size_t inputs, std::function<void(double)> step,
            std::function<void(std::size_t, std::uint32_t, std::int64_t)> lost = {})
    : step_(std::move(step)), lost_(std::move(lost)), inputs_(inputs)
  {
  }

  /// Message seq (stamp in ns) of input i arrived; deliver() hands it to the node when its time comes.
  void take(std::size_t i, std::uint32_t seq, std::uint64_t stamp_ns, std::function<void()> deliver)
  {
    Input& in = inputs_.at(i);
    if (static_cast<std::int64_t>(seq) <= in.floor)
      return;  // the old run's, arriving after a reset
    if (in.received >= 0 && seq != in.received + 1)
    {
      gaps_ += seq - in.received - 1;
      if (in.first_lost < 0)
        in.first_lost = in.received + 1;
      if (lost_)
        lost_(i, seq, in.received);
    }
    in.received = seq;
    in.buffer.push_back(Item{ seq, stamp_ns, std::move(deliver) });
    complete();
  }

  /// The clock: everything up to t is out, the last seq of each input is seqs[i] (-1: none yet).
  void announce(double t, std::vector<std::int64_t> seqs)
  {
    pending_.emplace_back(t, std::move(seqs));
    complete();
  }

  /// The run starts over (the clock's reset): every message up to seqs[i] (each input's last of the old run)
  /// is dropped, those held and those still on their way, and nothing announced before is answered.
  void restart(const std::vector<std::int64_t>& seqs)
  {
    pending_.clear();
    for (std::size_t i = 0; i < seqs.size() && i < inputs_.size(); ++i)
    {
      Input& in = inputs_[i];
      in.floor = std::max(in.floor, seqs[i]);
      while (!in.buffer.empty() && static_cast<std::int64_t>(in.buffer.front().seq) <= seqs[i])
        in.buffer.pop_front();
      if (in.first_lost >= 0 && in.first_lost <= seqs[i])
        in.first_lost = -1;
      in.received = std::max(in.received, seqs[i]);
    }
  }

  /// Input messages lost on the way (gaps in header.seq).
  std::uint64_t gaps() const { return gaps_; }

private:
  struct Item
  {
    std::uint32_t seq;
    std::uint64_t stamp_ns;
    std::function<void()> deliver;
  };
  struct Input
  {
    std::deque<Item> buffer;     ///< received, not yet handed out
    std::int64_t received = -1;  ///< the last seq received
    std::int64_t first_lost = -1;  ///< the first seq that never arrived (-1: none)
    std::int64_t floor = -1;       ///< a reset's: messages up to this seq are the old run's
  };

  void complete()
  {
    while (!pending_.empty())
    {
      const double t = pending_.front().first;
      const std::vector<std::int64_t>& seqs = pending_.front().second;
      for (std::size_t i = 0; i < seqs.size() && i < inputs_.size(); ++i)
        if (seqs[i] >= 0 && (inputs_[i].received < seqs[i] || (inputs_[i].first_lost >= 0 && seqs[i] >= inputs_[i].first_lost)))
          return;  // not everything announced is in yet (or never will be)
      std::vector<std::tuple<std::uint64_t, std::size_t, std::uint32_t, std::function<void()>>> items;
      for (std::size_t i = 0; i < seqs.size() && i < inputs_.size(); ++i)
        while (!inputs_[i].buffer.empty() && static_cast<std::int64_t>(inputs_[i].buffer.front().seq) <= seqs[i])
        {
          Item& it = inputs_[i].buffer.front();
          items.emplace_back(it.stamp_ns, i, it.seq, std::move(it.deliver));
          inputs_[i].buffer.pop_front();
        }
      std::sort(items.begin(), items.end(), [](const auto& x, const auto& y) {
        return std::tie(std::get<0>(x), std::get<1>(x), std::get<2>(x)) <
               std::tie(std::get<0>(y), std::get<1>(y), std::get<2>(y));
      });
      pending_.pop_front();
      for (auto& it : items)
        std::get<3>(it)();
      step_(t);
    }
  }

  std::function<void(double)> step_;
  std::function<void(std::size_t, std::uint32_t, std::int64_t)> lost_;
  std::vector<Input> inputs_;
  std::deque<std::pair<double, std::vector<std::int64_t>>> pending_;
  std::uint64_t gaps_ = 0;
};

}  // namespace romeo

#endif  // ROMEO_ROS_PARTICIPATION_INPUT_GATE_H
