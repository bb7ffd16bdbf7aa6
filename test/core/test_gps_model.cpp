// GPS model: timing from stamps (rate, latency, outages), noise-off exactness, the published σ,
// seeding, and validate().
#include "romeo/core/noise/allan.h"
#include "romeo/core/common/config_check.h"
#include "romeo/core/noise/gps_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace romeo
{
namespace
{

GpsConfig noiseOff()
{
  GpsConfig c;
  c.white_sigma_h = c.white_sigma_v = 0.0;
  c.gm_sigma_h = c.gm_sigma_v = 0.0;
  c.vel_sigma_h = c.vel_sigma_v = 0.0;
  return c;
}

// Straight line through the datum at (3, −4, 0.5) m/s: linear, so interpolation is exact.
Eigen::Vector3d truthPos(double t)
{
  return Eigen::Vector3d(100.0 + 3.0 * t, -50.0 - 4.0 * t, 2.0 + 0.5 * t);
}
const Eigen::Vector3d kVel(3.0, -4.0, 0.5);

// Runs the model from t = 0 to t_end with simulator step dt; returns every released fix and, in
// `release_stamps`, the sim stamp at which each was handed out.
std::vector<GpsFix> drive(GpsModel& m, double dt, double t_end, std::vector<double>* release_stamps = nullptr)
{
  std::vector<GpsFix> out;
  for (long i = 0;; ++i)
  {
    const double t = static_cast<double>(i) * dt;
    if (t > t_end + 1e-12)
      break;
    for (const GpsFix& f : m.update(t, truthPos(t), kVel))
    {
      out.push_back(f);
      if (release_stamps)
        release_stamps->push_back(t);
    }
  }
  return out;
}

TEST(GpsModel, RateAndLatencyFromStamps)
{
  GpsModel m(noiseOff());
  std::vector<double> released_at;
  const std::vector<GpsFix> fixes = drive(m, 0.05, 10.0, &released_at);
  // Epochs 0, 0.2, …, 9.8 are released at epoch + 0.1 s ≤ 10; 10.0 is still in the delay line.
  ASSERT_EQ(fixes.size(), 50u);
  EXPECT_EQ(m.pending(), 1u);
  for (std::size_t k = 0; k < fixes.size(); ++k)
  {
    EXPECT_NEAR(fixes[k].stamp, 0.2 * static_cast<double>(k), 1e-12);
    EXPECT_NEAR(fixes[k].release_time, fixes[k].stamp + 0.1, 1e-12);
    EXPECT_NEAR(released_at[k], fixes[k].release_time, 1e-9);
    EXPECT_TRUE(fixes[k].valid());
    EXPECT_EQ(fixes[k].fix_type, GpsFixType::kDgps);
  }
}

TEST(GpsModel, ArbitraryStepKeepsEpochsAlignedAndReleaseOnFirstStampAfterLatency)
{
  GpsConfig c = noiseOff();
  c.rate_hz = 10.0;
  c.latency_s = 0.25;
  GpsModel m(c);
  std::vector<double> released_at;
  const std::vector<GpsFix> fixes = drive(m, 0.037, 20.0, &released_at);
  ASSERT_GT(fixes.size(), 190u);
  for (std::size_t k = 0; k < fixes.size(); ++k)
  {
    EXPECT_NEAR(fixes[k].stamp, 0.1 * static_cast<double>(k), 1e-12);
    EXPECT_GE(released_at[k], fixes[k].release_time - 1e-9);
    EXPECT_LT(released_at[k], fixes[k].release_time + 0.037);
    // Interpolated truth at the epoch, not the truth at the step that made it due.
    const Eigen::Vector3d enu = m.geodesy().toEnu({ fixes[k].lat_deg, fixes[k].lon_deg, fixes[k].alt_m });
    EXPECT_NEAR((enu - truthPos(fixes[k].stamp)).norm(), 0.0, 1e-6);
  }
}

TEST(GpsModel, ZeroLatencyReleasesInTheSameCallAndLateStartAligns)
{
  GpsConfig c = noiseOff();
  c.latency_s = 0.0;
  GpsModel m(c);
  EXPECT_TRUE(m.update(100.03, truthPos(0), kVel).empty());  // first epoch at or after 100.03 is 100.2
  EXPECT_TRUE(m.update(100.15, truthPos(0), kVel).empty());
  const std::vector<GpsFix> f = m.update(100.2, truthPos(0), kVel);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_DOUBLE_EQ(f[0].stamp, 100.2);
  EXPECT_THROW(m.update(100.1, truthPos(0), kVel), std::invalid_argument);
  EXPECT_THROW(m.update(100.3, Eigen::Vector3d(std::nan(""), 0, 0), kVel), std::invalid_argument);
}

TEST(GpsModel, NoiseOffEqualsTruthInWgs84)
{
  GpsModel m(noiseOff());
  const std::vector<GpsFix> fixes = drive(m, 0.05, 30.0);
  ASSERT_EQ(fixes.size(), 150u);
  const EnuGeodesy geo;  // independent converter on the same (default) datum
  for (const GpsFix& f : fixes)
  {
    const GeodeticPoint truth = geo.toGeodetic(truthPos(f.stamp));
    EXPECT_NEAR(f.lat_deg, truth.lat_deg, 1e-9);
    EXPECT_NEAR(f.lon_deg, truth.lon_deg, 1e-9);
    EXPECT_NEAR(f.alt_m, truth.alt_m, 1e-6);
    EXPECT_NEAR((f.velocity_enu - kVel).norm(), 0.0, 1e-12);
    EXPECT_EQ(f.position_sigma, Eigen::Vector3d::Zero());
  }
}

TEST(GpsModel, ScriptedOutageGivesNoFixWithNoPosition)
{
  GpsConfig c = noiseOff();
  c.outages = { { 2.0, 3.0 }, { 7.1, 7.3 } };
  GpsModel m(c);
  for (const GpsFix& f : drive(m, 0.05, 10.0))
  {
    const bool out = (f.stamp >= 2.0 - 1e-12 && f.stamp < 3.0 - 1e-12) || std::fabs(f.stamp - 7.2) < 1e-9;
    EXPECT_EQ(f.valid(), !out) << "stamp " << f.stamp;
    if (!out)
      continue;
    EXPECT_EQ(f.fix_type, GpsFixType::kNoFix);
    EXPECT_EQ(f.lat_deg, 0.0);
    EXPECT_EQ(f.lon_deg, 0.0);
    EXPECT_EQ(f.position_sigma, Eigen::Vector3d::Zero());
    EXPECT_NEAR(f.release_time, f.stamp + 0.1, 1e-12);  // no-fix epochs are still reported
  }
}

TEST(GpsModel, RandomOutagesHitTheirLongRunFraction)
{
  // Mean 40 s with a fix, 10 s without: outage fraction p = 0.2, chain correlation time
  // 1/(a + b) = 8 s. Over L = 20 000 s the fraction's standard error is √(2p(1 − p)·8 s / L) ≈ 0.011.
  // Outage starts seen at 1 Hz: L·(1 − p)·p·(1 − e^{−(a+b)·1 s}) ≈ 376 (shorter dips are not sampled).
  GpsConfig c = noiseOff();
  c.rate_hz = 1.0;
  c.latency_s = 0.0;
  c.random_outage_interval_s = 40.0;
  c.random_outage_duration_s = 10.0;
  c.seed = 3;
  GpsModel m(c);
  int total = 0, lost = 0, starts = 0;
  bool prev = true;
  for (int i = 0; i <= 20000; ++i)
    for (const GpsFix& f : m.update(i, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()))
    {
      ++total;
      lost += f.valid() ? 0 : 1;
      starts += (prev && !f.valid()) ? 1 : 0;
      prev = f.valid();
    }
  const double fraction = static_cast<double>(lost) / total;
  std::cout << "[gps] random outages: fraction " << fraction << " (expected 0.2), " << starts
            << " outages (expected ~376)\n";
  EXPECT_NEAR(fraction, 0.2, 0.05);
  EXPECT_NEAR(starts, 376, 80);
}

TEST(GpsModel, ErrorStatisticsMatchThePublishedSigma)
{
  // Short τ so that 10 000 s hold 5 000 τ: σ per axis has a relative standard error below 1.5 %.
  GpsConfig c;
  c.gm_tau_h = 2.0;
  c.gm_tau_v = 2.0;
  GpsModel m(c);
  const EnuGeodesy& geo = m.geodesy();
  std::vector<double> e, n, u, ve;
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();
  for (int i = 0; i <= 200000; ++i)
  {
    const double t = 0.05 * i;
    for (const GpsFix& f : m.update(t, truthPos(t), kVel))
    {
      const Eigen::Vector3d err = geo.toEnu({ f.lat_deg, f.lon_deg, f.alt_m }) - truthPos(f.stamp);
      e.push_back(err.x());
      n.push_back(err.y());
      u.push_back(err.z());
      ve.push_back(f.velocity_enu.x() - kVel.x());
      sigma = f.position_sigma;
    }
  }
  const GpsErrorParams p = m.errorParams();
  EXPECT_DOUBLE_EQ(sigma.x(), std::sqrt(0.3 * 0.3 + 0.5 * 0.5));
  EXPECT_DOUBLE_EQ(sigma.z(), p.totalSigmaV());
  std::cout << "[gps] dgps (tau 2 s), " << e.size() << " fixes: sigma e/n/u " << sampleStdDev(e) << " / "
            << sampleStdDev(n) << " / " << sampleStdDev(u) << " (published " << sigma.transpose() << "), vel "
            << sampleStdDev(ve) << " (0.05)\n";
  EXPECT_NEAR(sampleStdDev(e) / sigma.x(), 1.0, 0.05);
  EXPECT_NEAR(sampleStdDev(n) / sigma.y(), 1.0, 0.05);
  EXPECT_NEAR(sampleStdDev(u) / sigma.z(), 1.0, 0.05);
  EXPECT_NEAR(sampleStdDev(ve) / 0.05, 1.0, 0.05);
  // Lag-τ (10 epochs at 5 Hz) autocorrelation of the error = GM share of the variance · e⁻¹.
  const double expected = 0.25 / (0.09 + 0.25) * std::exp(-1.0);
  EXPECT_NEAR(sampleAutocorrelation(e, 10), expected, 0.05);
}

TEST(GpsModel, ProfilesAndOverrides)
{
  for (const char* name : { "standalone", "sbas", "dgps", "rtk" })
  {
    GpsConfig c;
    c.profile = gpsProfileFromName(name);
    const GpsErrorParams p = c.errorParams();
    EXPECT_EQ(gpsProfileName(c.profile), name);
    EXPECT_NEAR(p.totalSigmaV() / p.totalSigmaH(), 2.0, 1e-9);
  }
  EXPECT_NEAR(gpsProfileParams(GpsProfile::kStandalone).totalSigmaH(), 1.2, 0.02);
  EXPECT_NEAR(gpsProfileParams(GpsProfile::kSbas).totalSigmaH(), 0.6, 0.01);
  EXPECT_NEAR(gpsProfileParams(GpsProfile::kRtk).totalSigmaH(), 0.02, 0.001);
  EXPECT_EQ(gpsProfileFromName("RTK"), GpsProfile::kRtk);
  EXPECT_EQ(GpsConfig().profile, GpsProfile::kDgps);
  GpsConfig c;
  c.profile = GpsProfile::kRtk;
  c.gm_tau_h = 5.0;
  EXPECT_DOUBLE_EQ(c.errorParams().gm_tau_h, 5.0);
  EXPECT_DOUBLE_EQ(c.errorParams().gm_sigma_h, 0.017);
  EXPECT_EQ(c.errorParams().fix_type, GpsFixType::kRtk);
}

TEST(GpsModel, SameSeedSameFixesDifferentSeedDifferent)
{
  auto run = [](std::uint64_t seed) {
    GpsConfig c;
    c.seed = seed;
    c.random_outage_interval_s = 5.0;
    c.random_outage_duration_s = 1.0;
    GpsModel m(c);
    std::vector<double> v;
    for (const GpsFix& f : drive(m, 0.05, 60.0))
    {
      v.push_back(f.lat_deg);
      v.push_back(f.alt_m);
      v.push_back(f.velocity_enu.x());
    }
    return v;
  };
  EXPECT_EQ(run(1), run(1));
  EXPECT_NE(run(1), run(2));
}

ConfigError expectConfigError(const GpsConfig& c)
{
  try
  {
    c.validate();
  }
  catch (const ConfigError& e)
  {
    return e;
  }
  ADD_FAILURE() << "config accepted";
  return ConfigError("", "");
}

TEST(GpsModel, ValidateNamesTheParameter)
{
  GpsConfig c;
  c.rate_hz = 0.0;
  EXPECT_EQ(expectConfigError(c).param(), "rate_hz");
  c = GpsConfig();
  c.latency_s = -0.1;
  EXPECT_EQ(expectConfigError(c).param(), "latency_s");
  c = GpsConfig();
  c.gm_tau_v = 0.0;
  EXPECT_EQ(expectConfigError(c).param(), "gm_tau_v");
  c = GpsConfig();
  c.white_sigma_h = -1.0;
  EXPECT_EQ(expectConfigError(c).param(), "white_sigma_h");
  c = GpsConfig();
  c.vel_sigma_v = std::nan("");
  EXPECT_EQ(expectConfigError(c).param(), "vel_sigma_v");
  c = GpsConfig();
  c.outages = { { 1.0, 2.0 }, { 5.0, 4.0 } };
  EXPECT_EQ(expectConfigError(c).param(), "outages[1].end_s");
  c = GpsConfig();
  c.random_outage_interval_s = 30.0;
  c.random_outage_duration_s = 0.0;
  EXPECT_EQ(expectConfigError(c).param(), "random_outage_duration_s");
  c = GpsConfig();
  c.datum.lon_deg = 181.0;
  EXPECT_EQ(expectConfigError(c).param(), "datum_lon");
  EXPECT_THROW(GpsModel{ c }, ConfigError);
  try
  {
    gpsProfileFromName("ppp");
    FAIL() << "unknown profile accepted";
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.param(), "profile");
    EXPECT_NE(std::string(e.what()).find("standalone, sbas, dgps, rtk"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace romeo
