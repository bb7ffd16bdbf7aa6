#include "romeo/core/nmea_fix.h"

#include <cmath>

#include "romeo/core/config_check.h"

namespace romeo
{
namespace nmea
{

int navSatStatus(int quality)
{
  switch (quality)
  {
    case 0:
      return -1;
    case 9:
      return 1;
    case 2:
    case 4:
    case 5:
      return 2;
    default:
      return 0;
  }
}

void FixCombinerConfig::validate() const
{
  requirePositive("sigma_gps", sigma_gps);
  requirePositive("sigma_dgps", sigma_dgps);
  requirePositive("sigma_rtk_fixed", sigma_rtk_fixed);
  requirePositive("sigma_rtk_float", sigma_rtk_float);
  requirePositive("sigma_sbas", sigma_sbas);
  requirePositive("sigma_other", sigma_other);
  requirePositive("vertical_factor", vertical_factor);
  requireNonNegative("epoch_tolerance", epoch_tolerance);
}

double FixCombinerConfig::sigmaForQuality(int quality) const
{
  switch (quality)
  {
    case 0:
      return 0.0;
    case 1:
    case 3:
      return sigma_gps;
    case 2:
      return sigma_dgps;
    case 4:
      return sigma_rtk_fixed;
    case 5:
      return sigma_rtk_float;
    case 9:
      return sigma_sbas;
    default:
      return sigma_other;
  }
}

FixCombiner::FixCombiner(const FixCombinerConfig& config) : config_(config)
{
}

bool FixCombiner::sameTime(const std::optional<double>& a, const std::optional<double>& b) const
{
  // A missing time matches anything: VTG has none, and some receivers leave it empty before a fix.
  return !a || !b || std::fabs(*a - *b) <= config_.epoch_tolerance;
}

std::vector<Fix> FixCombiner::add(const Sentence& sentence)
{
  int type = kGst;
  std::optional<double> time;
  if (const auto* g = std::get_if<Gga>(&sentence))
  {
    type = kGga;
    time = g->time;
  }
  else if (const auto* r = std::get_if<Rmc>(&sentence))
  {
    type = kRmc;
    time = r->time;
  }
  else if (std::holds_alternative<Vtg>(sentence))
  {
    type = kVtg;
  }
  else
  {
    time = std::get<Gst>(sentence).time;
  }

  std::vector<Fix> out;
  if (!open_ && closed_early_ && (type & expected_) == 0 && sameTime(time, last_time_) &&
      (time || type == kVtg))
  {
    // Straggler of the epoch we just closed as complete: the receiver sends more than we learnt.
    expected_ |= type;
    return out;
  }
  if (open_ && ((seen_ & type) != 0 || !sameTime(time, epoch_time_)))
  {
    expected_ = seen_;  // a full period has been observed
    if (auto fix = close(false))
      out.push_back(*fix);
  }
  if (!open_)
  {
    open_ = true;
    seen_ = 0;
    epoch_time_.reset();
    gga_.reset();
    rmc_.reset();
    vtg_.reset();
    gst_.reset();
  }
  seen_ |= type;
  if (!epoch_time_)
    epoch_time_ = time;
  if (type == kGga)
    gga_ = std::get<Gga>(sentence);
  else if (type == kRmc)
    rmc_ = std::get<Rmc>(sentence);
  else if (type == kVtg)
    vtg_ = std::get<Vtg>(sentence);
  else
    gst_ = std::get<Gst>(sentence);

  if (expected_ != 0 && (seen_ & expected_) == expected_)
  {
    if (auto fix = close(true))
      out.push_back(*fix);
  }
  return out;
}

std::optional<Fix> FixCombiner::flush()
{
  return close(false);
}

std::optional<Fix> FixCombiner::close(bool early)
{
  if (!open_)
    return std::nullopt;
  open_ = false;
  closed_early_ = early;
  last_time_ = epoch_time_;
  if (!gga_ && !rmc_)
    return std::nullopt;
  return build();
}

Fix FixCombiner::build() const
{
  Fix f;
  f.time = epoch_time_;
  f.has_gga = gga_.has_value();
  f.has_rmc = rmc_.has_value();
  f.has_vtg = vtg_.has_value();
  f.has_gst = gst_.has_value();
  if (gga_)
  {
    f.quality = gga_->quality;
    f.latitude = gga_->latitude;
    f.longitude = gga_->longitude;
    f.altitude_msl = gga_->altitude;
    f.geoid_separation = gga_->geoid_separation;
    if (f.altitude_msl && f.geoid_separation)
      f.altitude_ellipsoid = *f.altitude_msl + *f.geoid_separation;
    f.satellites = gga_->satellites;
    f.hdop = gga_->hdop;
  }
  if (rmc_)
  {
    f.date = rmc_->date;
    if (!gga_)
    {
      // RMC alone says only valid or not; its mode letter D marks differential corrections.
      f.quality = rmc_->valid ? (rmc_->mode == 'D' ? 2 : 1) : 0;
      if (rmc_->valid)
      {
        f.latitude = rmc_->latitude;
        f.longitude = rmc_->longitude;
      }
    }
    f.speed = rmc_->speed;
    f.course = rmc_->course;
  }
  if (vtg_)
  {
    if (vtg_->speed)
      f.speed = vtg_->speed;
    if (vtg_->course_true)
      f.course = vtg_->course_true;
  }
  f.status = navSatStatus(f.quality);

  if (gst_ && gst_->sigma_latitude && gst_->sigma_longitude && gst_->sigma_altitude)
  {
    f.position_covariance[0] = *gst_->sigma_longitude * *gst_->sigma_longitude;
    f.position_covariance[4] = *gst_->sigma_latitude * *gst_->sigma_latitude;
    f.position_covariance[8] = *gst_->sigma_altitude * *gst_->sigma_altitude;
    f.covariance_source = CovarianceSource::FromGst;
  }
  else if (f.quality > 0 && f.hdop)
  {
    const double sh = *f.hdop * config_.sigmaForQuality(f.quality);
    const double sv = config_.vertical_factor * sh;
    f.position_covariance[0] = sh * sh;
    f.position_covariance[4] = sh * sh;
    f.position_covariance[8] = sv * sv;
    f.covariance_source = CovarianceSource::FromHdop;
  }
  return f;
}

}  // namespace nmea
}  // namespace romeo
