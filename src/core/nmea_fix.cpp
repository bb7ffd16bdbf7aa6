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
  Type type = kGst;
  std::optional<double> time;
  std::string talker;
  if (const auto* g = std::get_if<Gga>(&sentence))
  {
    type = kGga;
    time = g->time;
    talker = g->talker;
  }
  else if (const auto* r = std::get_if<Rmc>(&sentence))
  {
    type = kRmc;
    time = r->time;
    talker = r->talker;
  }
  else if (const auto* v = std::get_if<Vtg>(&sentence))
  {
    type = kVtg;
    talker = v->talker;
  }
  else
  {
    const Gst& s = std::get<Gst>(sentence);
    type = kGst;
    time = s.time;
    talker = s.talker;
  }
  const int bit = 1 << type;

  std::vector<Fix> out;
  if (type == kVtg && !open_ && !any_time_)
  {
    // The stream starts inside an epoch: this VTG's epoch cannot be known.
    ++stats_.unplaced;
    return out;
  }
  if (!open_ && last_early_ && sameTime(time, epoch_.time) && (time || type == kVtg))
  {
    // epoch_ is the epoch just returned as complete. A sentence with its time belongs to it: a type it
    // lacked arrives late (learnt for the next epochs), another talker's copy is a duplicate; the same
    // talker again starts the next epoch (whole-second times at more than 1 Hz). A VTG belongs to it
    // only if the receiver has not been sending VTG, else it opens the next epoch.
    if ((epoch_.seen & bit) == 0)
    {
      expected_ |= bit;
      misses_[type] = 0;
      epoch_.seen |= bit;
      epoch_.talker[type] = talker;
      ++stats_.late;
      return out;
    }
    if (type != kVtg && epoch_.talker[type] != talker)
    {
      ++stats_.duplicates;
      return out;
    }
  }
  if (open_)
  {
    if ((epoch_.seen & bit) != 0 && epoch_.talker[type] != talker && sameTime(time, epoch_.time))
    {
      ++stats_.duplicates;
      return out;
    }
    if ((epoch_.seen & bit) != 0 || !sameTime(time, epoch_.time))
    {
      if (auto fix = close(false, true))
        out.push_back(*fix);
    }
  }
  if (!open_)
  {
    open_ = true;
    last_early_ = false;
    epoch_ = Epoch();
  }
  hold(type, time, talker, sentence);

  if (expected_ != 0 && (epoch_.seen & expected_) == expected_)
  {
    if (auto fix = close(true, false))
      out.push_back(*fix);
  }
  return out;
}

void FixCombiner::hold(Type type, const std::optional<double>& time, const std::string& talker,
                       const Sentence& sentence)
{
  epoch_.seen |= 1 << type;
  epoch_.talker[type] = talker;
  if (time)
    any_time_ = true;
  if (!epoch_.time)
    epoch_.time = time;
  switch (type)
  {
    case kGga:
      epoch_.gga = std::get<Gga>(sentence);
      break;
    case kRmc:
      epoch_.rmc = std::get<Rmc>(sentence);
      break;
    case kVtg:
      epoch_.vtg = std::get<Vtg>(sentence);
      break;
    default:
      epoch_.gst = std::get<Gst>(sentence);
      break;
  }
}

std::optional<Fix> FixCombiner::flush()
{
  return close(false, false);
}

std::optional<Fix> FixCombiner::close(bool early, bool observed)
{
  if (!open_)
    return std::nullopt;
  open_ = false;
  last_early_ = early;
  ++stats_.epochs;
  if (early)
    ++stats_.early;
  for (int t = 0; t < kTypes; ++t)
  {
    const int bit = 1 << t;
    if (epoch_.seen & bit)
    {
      // Misses count consecutive epochs without the type: any epoch holding it ends the run.
      misses_[t] = 0;
      if (observed)
        expected_ |= bit;
    }
    else if (observed && (expected_ & bit) && ++misses_[t] >= kForgetEpochs)
    {
      // The next epoch has begun, so this one held everything the receiver sent for it.
      expected_ &= ~bit;
    }
  }
  if (!epoch_.gga && !epoch_.rmc)
    return std::nullopt;
  ++stats_.fixes;
  return build();
}

Fix FixCombiner::build() const
{
  Fix f;
  f.time = epoch_.time;
  f.has_gga = epoch_.gga.has_value();
  f.has_rmc = epoch_.rmc.has_value();
  f.has_vtg = epoch_.vtg.has_value();
  f.has_gst = epoch_.gst.has_value();
  if (epoch_.gga)
  {
    f.quality = epoch_.gga->quality;
    f.latitude = epoch_.gga->latitude;
    f.longitude = epoch_.gga->longitude;
    f.altitude_msl = epoch_.gga->altitude;
    f.geoid_separation = epoch_.gga->geoid_separation;
    if (f.altitude_msl && f.geoid_separation)
      f.altitude_ellipsoid = *f.altitude_msl + *f.geoid_separation;
    f.satellites = epoch_.gga->satellites;
    f.hdop = epoch_.gga->hdop;
  }
  if (epoch_.rmc)
  {
    f.date = epoch_.rmc->date;
    if (!epoch_.gga)
    {
      // RMC alone says only valid or not; its mode letter D marks differential corrections.
      f.quality = epoch_.rmc->valid ? (epoch_.rmc->mode == 'D' ? 2 : 1) : 0;
      if (epoch_.rmc->valid)
      {
        f.latitude = epoch_.rmc->latitude;
        f.longitude = epoch_.rmc->longitude;
      }
    }
    f.speed = epoch_.rmc->speed;
    f.course = epoch_.rmc->course;
  }
  if (epoch_.vtg)
  {
    if (epoch_.vtg->speed)
      f.speed = epoch_.vtg->speed;
    if (epoch_.vtg->course_true)
      f.course = epoch_.vtg->course_true;
  }
  f.status = navSatStatus(f.quality);

  if (f.status < 0 || !f.latitude || !f.longitude)
  {
    // No position: nothing for a covariance to describe (u-blox prints GST sigmas of 300 km then).
  }
  else if (epoch_.gst && epoch_.gst->sigma_latitude && epoch_.gst->sigma_longitude && epoch_.gst->sigma_altitude)
  {
    f.position_covariance[0] = *epoch_.gst->sigma_longitude * *epoch_.gst->sigma_longitude;
    f.position_covariance[4] = *epoch_.gst->sigma_latitude * *epoch_.gst->sigma_latitude;
    f.position_covariance[8] = *epoch_.gst->sigma_altitude * *epoch_.gst->sigma_altitude;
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
