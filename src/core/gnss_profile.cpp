#include "romeo/core/gnss_profile.h"

#include "romeo/core/config_check.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

namespace romeo
{
namespace
{
struct ProfileRow
{
  GnssProfile profile;
  const char* name;
  GnssErrorParams params;
};

// Why these numbers (docs/reference.md, "GPS / GNSS receiver", gives the totals; the splits and τ are our assumptions):
// - The slowly varying part (ionosphere, orbit/clock residuals, multipath) dominates every mode, so
//   GM carries most of the variance and white noise is the epoch-to-epoch scatter.
// - τ shrinks with better corrections: standalone errors wander over minutes (300 s), SBAS
//   corrections refresh over ~2 min (120 s), the suggested DGPS default is τ 60 s, RTK residuals are
//   mostly multipath (30 s).
// - DGPS is the suggested default verbatim (white 0.3 m, GM 0.5 m, τ 60 s): total 0.58 m horizontal,
//   1.17 m vertical, inside the 0.3–0.6 m / 0.8–1.4 m seen in real DGPS GST logs.
// - Vertical is twice horizontal throughout (the geometry of a sky-only constellation).
const std::array<ProfileRow, 4> kProfiles = { {
    { GnssProfile::kStandalone, "standalone", { 0.50, 1.00, 1.10, 2.20, 300.0, 300.0, GnssFixType::kStandalone } },
    { GnssProfile::kSbas, "sbas", { 0.30, 0.60, 0.52, 1.04, 120.0, 120.0, GnssFixType::kSbas } },
    { GnssProfile::kDgps, "dgps", { 0.30, 0.60, 0.50, 1.00, 60.0, 60.0, GnssFixType::kDgps } },
    { GnssProfile::kRtk, "rtk", { 0.010, 0.020, 0.017, 0.034, 30.0, 30.0, GnssFixType::kRtk } },
} };

const ProfileRow& row(GnssProfile profile)
{
  for (const ProfileRow& r : kProfiles)
    if (r.profile == profile)
      return r;
  return kProfiles[2];  // unreachable for a valid enum; DGPS is the documented default
}
}  // namespace

double GnssErrorParams::totalSigmaH() const
{
  return std::hypot(white_sigma_h, gm_sigma_h);
}

double GnssErrorParams::totalSigmaV() const
{
  return std::hypot(white_sigma_v, gm_sigma_v);
}

GnssErrorParams gnssProfileParams(GnssProfile profile)
{
  return row(profile).params;
}

std::string gnssProfileName(GnssProfile profile)
{
  return row(profile).name;
}

std::string gnssProfileNames()
{
  std::string names;
  for (const ProfileRow& r : kProfiles)
    names += (names.empty() ? "" : ", ") + std::string(r.name);
  return names;
}

GnssProfile gnssProfileFromName(const std::string& name, const std::string& param)
{
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const ProfileRow& r : kProfiles)
    if (lower == r.name)
      return r.profile;
  throw ConfigError(param, "unknown GNSS profile '" + name + "' (valid: " + gnssProfileNames() + ")");
}

}  // namespace romeo
