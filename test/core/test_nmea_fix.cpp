// The fix combiner's epoch rule against the sentence orders real receivers use (GST after GGA:
// u-blox, SkyTraq, Quectel, ST; GST first: Septentrio; no GST: Garmin), a lost or rejected GST, the
// same type from two talkers (SiRF), whole-second times at more than 1 Hz, a type the receiver stops
// or starts sending, a stream that starts inside an epoch, and no covariance without a position.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "romeo/core/nmea.h"
#include "romeo/core/nmea_fix.h"

namespace romeo
{
namespace nmea
{
namespace
{
/// One epoch's sentences at time t (s), as a receiver with a DGPS fix prints them.
struct Epoch
{
  Gga gga;
  Rmc rmc;
  Vtg vtg;
  Gst gst;

  Epoch(double t, const std::string& talker = "GN")
  {
    gga.talker = rmc.talker = vtg.talker = gst.talker = talker;
    gga.time = rmc.time = gst.time = t;
    gga.latitude = rmc.latitude = 44.0 + t * 1e-6;  // a different position each epoch
    gga.longitude = rmc.longitude = -121.0;
    gga.quality = 2;
    gga.hdop = 1.2;
    gga.altitude = 1102.5;
    gga.geoid_separation = -20.3;
    rmc.valid = true;
    rmc.mode = 'D';
    vtg.speed = t;  // tells which epoch a VTG came from
    vtg.course_true = 10.0;
    gst.sigma_latitude = 0.4;
    gst.sigma_longitude = 0.6;
    gst.sigma_altitude = 1.3;
  }
};

/// Sentence order of one epoch: a string of G (GGA), R (RMC), V (VTG), S (GST).
std::vector<Sentence> inOrder(const Epoch& e, const std::string& order)
{
  std::vector<Sentence> out;
  for (char c : order)
  {
    if (c == 'G')
      out.emplace_back(e.gga);
    else if (c == 'R')
      out.emplace_back(e.rmc);
    else if (c == 'V')
      out.emplace_back(e.vtg);
    else if (c == 'S')
      out.emplace_back(e.gst);
  }
  return out;
}

struct Fed
{
  std::vector<Fix> fixes;
  std::vector<std::size_t> emitted_after;  ///< fixes out after each epoch's last sentence
};

/// Feeds epochs t = 100, 101, ... in `order` (orders[k] overrides epoch k's if not empty).
Fed feed(FixCombiner& c, int epochs, const std::string& order, const std::vector<std::string>& orders = {})
{
  Fed run;
  for (int k = 0; k < epochs; ++k)
  {
    const std::string& o = (k < static_cast<int>(orders.size()) && !orders[k].empty()) ? orders[k] : order;
    for (const Sentence& s : inOrder(Epoch(100.0 + k), o))
      for (const Fix& f : c.add(s))
        run.fixes.push_back(f);
    run.emitted_after.push_back(run.fixes.size());
  }
  return run;
}

void expectGstCovariance(const Fix& f)
{
  EXPECT_EQ(f.covariance_source, CovarianceSource::FromGst) << "epoch at " << *f.time;
  EXPECT_DOUBLE_EQ(f.position_covariance[0], 0.36);  // east: σ_lon²
  EXPECT_DOUBLE_EQ(f.position_covariance[4], 0.16);  // north: σ_lat²
  EXPECT_DOUBLE_EQ(f.position_covariance[8], 1.69);
}
}  // namespace

TEST(NmeaFixEpochs, GstBeforeOrAfterGgaGivesEveryEpochItsGst)
{
  // u-blox RMC VTG GGA GST; SkyTraq GGA RMC VTG GST; Quectel RMC GGA GST; Septentrio GST GGA RMC VTG.
  for (const std::string order : { "RVGS", "GRVS", "RGS", "SGRV" })
  {
    FixCombiner c;
    const Fed run = feed(c, 6, order);
    ASSERT_EQ(run.fixes.size(), 6u) << order;
    for (std::size_t k = 0; k < run.fixes.size(); ++k)
    {
      SCOPED_TRACE(order);
      EXPECT_DOUBLE_EQ(*run.fixes[k].time, 100.0 + k);
      expectGstCovariance(run.fixes[k]);
    }
    // Epoch 0 closes when epoch 1 starts; from epoch 1 on each closes at its own last sentence.
    EXPECT_EQ(run.emitted_after[0], 0u) << order;
    EXPECT_EQ(run.emitted_after[1], 2u) << order;
    EXPECT_EQ(run.emitted_after[2], 3u) << order;
    EXPECT_EQ(c.stats().late, 0u) << order;
    EXPECT_EQ(c.stats().early, 5u) << order;
    const auto last = c.flush();
    EXPECT_FALSE(last.has_value()) << order << ": closed already";
  }
}

TEST(NmeaFixEpochs, ALostGstCostsOnlyItsOwnEpoch)
{
  // The issue: a GST rejected (or lost to line noise) in epoch 2 made epochs 2 and 3 fall back to
  // HDOP, because epoch 2 taught the combiner a set without GST and epoch 3's GST came "late".
  for (const std::string order : { "RVGS", "SGRV" })
  {
    FixCombiner c;
    const std::string without_gst = order == "RVGS" ? "RVG" : "GRV";
    const Fed run = feed(c, 7, order, { "", "", without_gst });
    ASSERT_EQ(run.fixes.size(), 7u) << order;
    for (std::size_t k = 0; k < run.fixes.size(); ++k)
    {
      SCOPED_TRACE(order + " epoch " + std::to_string(k));
      if (k == 2)
      {
        EXPECT_EQ(run.fixes[k].covariance_source, CovarianceSource::FromHdop);
        EXPECT_DOUBLE_EQ(run.fixes[k].position_covariance[0], std::pow(1.2 * 0.5, 2));  // HDOP · σ_DGPS
      }
      else
      {
        expectGstCovariance(run.fixes[k]);
      }
    }
    EXPECT_EQ(run.emitted_after[2], 2u) << "epoch 2 waits for epoch 3 to start";
    EXPECT_EQ(run.emitted_after[3], 4u);
    EXPECT_EQ(c.stats().late, 0u);
  }
}

TEST(NmeaFixEpochs, ScatteredLossesNeverMakeItForgetTheType)
{
  // Line noise takes a GST every other epoch: more than kForgetEpochs losses, never in a row. Each
  // costs only its own epoch (misses counting across epochs that had their GST would forget it).
  FixCombiner c;
  std::vector<std::string> orders(12, "");
  for (int k = 2; k < 12; k += 2)
    orders[k] = "RVG";
  const Fed run = feed(c, 13, "RVGS", orders);
  ASSERT_EQ(run.fixes.size(), 13u);
  for (std::size_t k = 0; k < run.fixes.size(); ++k)
    EXPECT_EQ(run.fixes[k].covariance_source,
              (k >= 2 && k < 12 && k % 2 == 0) ? CovarianceSource::FromHdop : CovarianceSource::FromGst)
        << "epoch " << k;
  EXPECT_EQ(c.stats().late, 0u);
}

TEST(NmeaFixEpochs, TheSameTypeFromAnotherTalkerIsADuplicate)
{
  // SiRFstarV prints $GPGGA and $GLGGA (same position, own satellite count) then $GNRMC.
  for (const std::string where : { "before", "after" })
  {
    FixCombiner c;
    std::vector<Fix> fixes;
    for (int k = 0; k < 5; ++k)
    {
      Epoch e(200.0 + k);
      e.gga.talker = "GP";
      e.gga.satellites = 8;
      Gga gl = e.gga;
      gl.talker = "GL";
      gl.satellites = 2;
      std::vector<Sentence> s = { e.gga, gl, e.rmc };
      if (where == "after")
        s = { e.gga, e.rmc, gl };  // after the epoch is already complete
      for (const Sentence& x : s)
        for (const Fix& f : c.add(x))
          fixes.push_back(f);
    }
    if (auto f = c.flush())
      fixes.push_back(*f);
    ASSERT_EQ(fixes.size(), 5u) << where << ": one fix per epoch";
    for (std::size_t k = 0; k < fixes.size(); ++k)
    {
      EXPECT_DOUBLE_EQ(*fixes[k].time, 200.0 + k) << where;
      EXPECT_EQ(*fixes[k].satellites, 8) << where << ": the first talker's GGA is kept";
    }
    EXPECT_EQ(c.stats().duplicates, 5u) << where;
  }
}

TEST(NmeaFixEpochs, WholeSecondTimesAtFiveHertz)
{
  // A receiver printing hhmmss without decimals at 5 Hz: five epochs share each printed time.
  FixCombiner c;
  std::vector<Fix> fixes;
  for (int k = 0; k < 15; ++k)
  {
    Epoch e(300.0 + k / 5);
    e.gga.latitude = 40.0 + k;
    for (const Sentence& s : inOrder(e, "GR"))
      for (const Fix& f : c.add(s))
        fixes.push_back(f);
  }
  if (auto f = c.flush())
    fixes.push_back(*f);
  ASSERT_EQ(fixes.size(), 15u);
  for (int k = 0; k < 15; ++k)
    EXPECT_DOUBLE_EQ(*fixes[k].latitude, 40.0 + k);
}

TEST(NmeaFixEpochs, ATypeTheReceiverStopsSendingIsForgotten)
{
  FixCombiner c;
  // GST for 4 epochs, then none: the epochs without it wait for the next one to start, until the
  // combiner has seen kForgetEpochs of them; then each closes at its own last sentence again.
  const Fed run = feed(c, 12, "RVG", { "RVGS", "RVGS", "RVGS", "RVGS" });
  ASSERT_EQ(run.fixes.size(), 12u);
  EXPECT_EQ(run.emitted_after[4], 4u);  // epoch 4 (no GST) waits
  EXPECT_EQ(run.emitted_after[5], 5u);
  EXPECT_EQ(run.emitted_after[6], 6u);
  EXPECT_EQ(run.emitted_after[7], 8u);  // epoch 6 closed by epoch 7, which is complete at once
  EXPECT_EQ(run.emitted_after[8], 9u);
  for (std::size_t k = 0; k < run.fixes.size(); ++k)
    EXPECT_EQ(run.fixes[k].covariance_source, k < 4 ? CovarianceSource::FromGst : CovarianceSource::FromHdop) << k;
  EXPECT_EQ(c.stats().late, 0u);
}

TEST(NmeaFixEpochs, ATypeThatAppearsAfterTheSetWasLearntMissesOneEpoch)
{
  // GST starts with epoch 4 after the GGA: epoch 4 is already out when its GST arrives (dropped,
  // counted, learnt); from epoch 5 on every epoch has its GST. The only case that loses a GST.
  FixCombiner c;
  const Fed run = feed(c, 8, "RVGS", { "RVG", "RVG", "RVG", "RVG" });
  ASSERT_EQ(run.fixes.size(), 8u);
  EXPECT_EQ(run.fixes[4].covariance_source, CovarianceSource::FromHdop);
  for (std::size_t k = 5; k < run.fixes.size(); ++k)
    expectGstCovariance(run.fixes[k]);
  EXPECT_EQ(c.stats().late, 1u);
}

TEST(NmeaFixEpochs, AStreamStartingInsideAnEpoch)
{
  // Garmin order RMC GGA VTG, joined at epoch 0's VTG: that VTG cannot be placed; every later VTG
  // stays with its own epoch (a VTG opening the stream used to shift all of them by one).
  FixCombiner c;
  std::vector<Fix> fixes;
  for (const Fix& f : c.add(Epoch(99.0).vtg))
    fixes.push_back(f);
  const Fed run = feed(c, 6, "RGV");
  EXPECT_EQ(c.stats().unplaced, 1u);
  ASSERT_EQ(run.fixes.size(), 6u);
  for (std::size_t k = 0; k < run.fixes.size(); ++k)
  {
    EXPECT_DOUBLE_EQ(*run.fixes[k].time, 100.0 + k);
    EXPECT_DOUBLE_EQ(*run.fixes[k].speed, 100.0 + k) << "VTG of epoch " << k;
  }
  // Joined mid-epoch after the GGA (u-blox order, GST last): the partial first epoch still gives
  // a fix, and the full set is learnt from the next.
  FixCombiner u;
  const Fed partial = feed(u, 5, "RVGS", { "S" });
  ASSERT_EQ(partial.fixes.size(), 4u);  // epoch 0 (GST only) has no position
  for (const Fix& f : partial.fixes)
    expectGstCovariance(f);
}

TEST(NmeaFixEpochs, NoCovarianceWithoutAPosition)
{
  // u-blox 5 before its first fix: GGA quality 0 with empty position, GST sigmas of 300 km.
  FixCombiner c;
  Epoch e(400.0);
  e.gga.quality = 0;
  e.gga.latitude.reset();
  e.gga.longitude.reset();
  e.gst.sigma_latitude = 304885.0;
  c.add(e.gga);
  c.add(e.gst);
  const auto f = c.flush();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->status, -1);
  EXPECT_EQ(f->covariance_source, CovarianceSource::Unknown);
  EXPECT_EQ(f->position_covariance[4], 0.0);
}

}  // namespace nmea
}  // namespace romeo
