#include "romeo/core/world/geodesy.h"

#include "romeo/core/common/config_check.h"

#include <GeographicLib/Math.hpp>

#include <cmath>
#include <vector>

namespace romeo
{

void GeodeticDatum::validate(const std::string& prefix) const
{
  requireInRange(prefix + "lat", lat_deg, -90.0, 90.0);
  requireInRange(prefix + "lon", lon_deg, -180.0, 180.0);
  // Anything from the Dead Sea shore to a high-altitude balloon; beyond that it is a typo.
  requireInRange(prefix + "alt", alt_m, -1.0e4, 1.0e5);
}

namespace
{
// Validating before LocalCartesian is built: GeographicLib silently accepts a latitude of 200°.
const GeodeticDatum& validated(const GeodeticDatum& datum)
{
  datum.validate();
  return datum;
}
}  // namespace

EnuGeodesy::EnuGeodesy(const GeodeticDatum& datum)
  : datum_(validated(datum)), local_(datum.lat_deg, datum.lon_deg, datum.alt_m)
{
}

GeodeticPoint EnuGeodesy::toGeodetic(const Eigen::Vector3d& enu) const
{
  GeodeticPoint p;
  local_.Reverse(enu.x(), enu.y(), enu.z(), p.lat_deg, p.lon_deg, p.alt_m);
  return p;
}

Eigen::Vector3d EnuGeodesy::toEnu(const GeodeticPoint& point) const
{
  Eigen::Vector3d enu;
  local_.Forward(point.lat_deg, point.lon_deg, point.alt_m, enu.x(), enu.y(), enu.z());
  return enu;
}

Eigen::Vector3d EnuGeodesy::toLocalEnu(const Eigen::Vector3d& enu, const Eigen::Vector3d& vector_map) const
{
  // GeographicLib returns M (row-major) with v_local = Mᵀ·v_map for a vector at the point.
  std::vector<double> m(9);
  double lat = 0.0, lon = 0.0, alt = 0.0;
  local_.Reverse(enu.x(), enu.y(), enu.z(), lat, lon, alt, m);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(m.data());
  return rot.transpose() * vector_map;
}

double groundSpeed(const Eigen::Vector3d& vel_enu)
{
  return std::hypot(vel_enu.x(), vel_enu.y());
}

double courseOverGroundDeg(const Eigen::Vector3d& vel_enu, double min_speed)
{
  if (groundSpeed(vel_enu) < min_speed)
    return 0.0;
  // Course is measured clockwise from north, hence atan2(east, north) rather than atan2(y, x).
  double deg = std::atan2(vel_enu.x(), vel_enu.y()) * 180.0 / GeographicLib::Math::pi();
  if (deg < 0.0)
    deg += 360.0;
  // −tiny + 360 rounds to 360.0 exactly, which is outside [0, 360).
  return deg >= 360.0 ? 0.0 : deg;
}

}  // namespace romeo
