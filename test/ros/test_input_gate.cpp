// The client helper's input gate (input_gate.h): what a node is handed, and when, depends on the clock's
// announcements and the messages' numbers and stamps, never on the order in which they arrived.
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "romeo/ros/participation/input_gate.h"

namespace romeo
{
namespace
{

struct Message
{
  std::size_t input;
  std::uint32_t seq;
  std::uint64_t stamp_ns;
};

// The inputs of three steps (t = 1.0, 1.1, 1.2): a 10 Hz scan (input 0), a 50 Hz gyro (1), a 5 Hz fix (2).
std::vector<Message> messages()
{
  std::vector<Message> m;
  for (std::uint32_t k = 0; k < 3; ++k)
    m.push_back({ 0, k, 1000000000ull + 100000000ull * k });
  for (std::uint32_t k = 0; k < 11; ++k)
    m.push_back({ 1, k, 1000000000ull + 20000000ull * k });
  m.push_back({ 2, 0, 1000000000ull });
  m.push_back({ 2, 1, 1200000000ull });
  return m;
}

// What the node sees, as text: "step t" lines and "input/seq" lines, in the order it sees them.
std::vector<std::string> feed(const std::vector<Message>& arrival, bool announce_first)
{
  std::vector<std::string> seen;
  InputGate gate(3, [&](double t) { seen.push_back("step " + std::to_string(t)); });
  auto announce = [&] {
    gate.announce(1.0, { 0, 0, 0 });
    gate.announce(1.1, { 1, 5, 0 });
    gate.announce(1.2, { 2, 10, 1 });
  };
  if (announce_first)
    announce();
  for (const Message& m : arrival)
    gate.take(m.input, m.seq, m.stamp_ns, [&seen, m] { seen.push_back(std::to_string(m.input) + "/" + std::to_string(m.seq)); });
  if (!announce_first)
    announce();
  EXPECT_EQ(gate.gaps(), 0u);
  return seen;
}

TEST(InputGate, HandsOverByStampAndInputWhateverTheArrival)
{
  const std::vector<Message> in_order = messages();
  const std::vector<std::string> expected = feed(in_order, true);
  // Step 1.0 gets the three messages at 1.0 (by input), then the step; 1.1 the gyro up to 1.1 and the scan at
  // 1.1 (same stamp: the scan first, input 0), ...
  ASSERT_GE(expected.size(), 6u);
  EXPECT_EQ(std::vector<std::string>(expected.begin(), expected.begin() + 4),
            (std::vector<std::string>{ "0/0", "1/0", "2/0", "step 1.000000" }));
  EXPECT_EQ(std::vector<std::string>(expected.begin() + 4, expected.begin() + 11),
            (std::vector<std::string>{ "1/1", "1/2", "1/3", "1/4", "0/1", "1/5", "step 1.100000" }))
      << "by stamp; at the same stamp (1.1 s), by input";
  EXPECT_EQ(std::count_if(expected.begin(), expected.end(), [](const std::string& s) { return s.rfind("step", 0) == 0; }), 3);
  // The same, message by message, for arrival orders shuffled across and within inputs (a single input's
  // messages still arrive in order: one TCP link each), announcements first or last.
  std::mt19937 rng(21);
  for (int round = 0; round < 200; ++round)
  {
    std::vector<Message> shuffled = in_order;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    // Each input's own messages back in seq order, in the places its messages took.
    for (std::size_t i = 0; i < 3; ++i)
    {
      std::vector<Message*> mine;
      for (Message& m : shuffled)
        if (m.input == i)
          mine.push_back(&m);
      std::vector<Message> sorted;
      for (const Message* m : mine)
        sorted.push_back(*m);
      std::sort(sorted.begin(), sorted.end(), [](const Message& a, const Message& b) { return a.seq < b.seq; });
      for (std::size_t k = 0; k < mine.size(); ++k)
        *mine[k] = sorted[k];
    }
    EXPECT_EQ(feed(shuffled, round % 2 == 0), expected) << "round " << round;
  }
}

TEST(InputGate, WaitsForEverythingAnnouncedAndNamesGaps)
{
  std::vector<std::string> seen;
  std::vector<std::string> lost;
  InputGate gate(2, [&](double t) { seen.push_back("step " + std::to_string(t)); },
                 [&](std::size_t i, std::uint32_t seq, std::int64_t last) {
                   lost.push_back(std::to_string(i) + ":" + std::to_string(last) + "->" + std::to_string(seq));
                 });
  gate.announce(1.0, { 1, -1 });  // input 1 has published nothing yet
  gate.take(0, 0, 1000000000ull, [&] { seen.push_back("0/0"); });
  EXPECT_TRUE(seen.empty()) << "seq 1 of input 0 is announced and not in";
  gate.take(1, 0, 1020000000ull, [&] { seen.push_back("1/0"); });  // after 1.0: kept for later
  gate.take(0, 1, 1000000000ull, [&] { seen.push_back("0/1"); });
  EXPECT_EQ(seen, (std::vector<std::string>{ "0/0", "0/1", "step 1.000000" }));
  gate.take(0, 4, 1100000000ull, [&] { seen.push_back("0/4"); });  // 2 and 3 lost on the way
  EXPECT_EQ(gate.gaps(), 2u);
  EXPECT_EQ(lost, (std::vector<std::string>{ "0:1->4" }));
  gate.announce(1.1, { 3, 0 });  // seqs 2 and 3 never come: no step, for ever (the clock names the node)
  gate.take(1, 1, 1040000000ull, [&] { seen.push_back("1/1"); });
  EXPECT_EQ(seen.back(), "step 1.000000");
  EXPECT_EQ(seen.size(), 3u);
}

TEST(InputGate, ARestartDropsTheOldRunHeldOrLate)
{
  // The clock's reset (LockstepInputs.restart): the old run ended with seq 3 of input 0 and 1 of input 1; 2 and
  // 3 of input 0 were never handed over, and 1 of input 1 is still on its way.
  std::vector<std::string> seen;
  InputGate gate(2, [&](double t) { seen.push_back("step " + std::to_string(t)); });
  auto take = [&](std::size_t i, std::uint32_t seq, std::uint64_t ns, const std::string& name) {
    gate.take(i, seq, ns, [&seen, name] { seen.push_back(name); });
  };
  for (std::uint32_t k = 0; k < 4; ++k)
    take(0, k, 1000000000ull + 50000000ull * k, "0/" + std::to_string(k));
  take(1, 0, 1000000000ull, "1/0");
  gate.announce(1.05, { 1, 0 });
  gate.announce(1.10, { 2, 1 });  // waits for input 1's seq 1, which the restart overtakes
  EXPECT_EQ(seen, (std::vector<std::string>{ "0/0", "1/0", "0/1", "step 1.050000" }));
  gate.restart({ 3, 1 });
  take(1, 1, 1100000000ull, "1/1 old");  // late: the old run's
  take(0, 4, 1000000000ull, "0/4");      // the new run's, from 1.0 s again
  take(1, 2, 1000000000ull, "1/2");
  gate.announce(1.0, { 4, 2 });
  EXPECT_EQ(seen, (std::vector<std::string>{ "0/0", "1/0", "0/1", "step 1.050000", "0/4", "1/2", "step 1.000000" }));
  EXPECT_EQ(gate.gaps(), 0u);
}

}  // namespace
}  // namespace romeo
