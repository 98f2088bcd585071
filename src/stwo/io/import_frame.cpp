#include "stwo/io/import_frame.hpp"

#include <cpl_error.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace stwo {

OGRSpatialReference wgs84_lon_lat() {
  OGRSpatialReference srs;
  srs.SetWellKnownGeogCS("WGS84");
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

Transform transform_to_lon_lat(const OGRSpatialReference& source, const std::string& what) {
  OGRSpatialReference src(source);
  src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  const OGRSpatialReference dst = wgs84_lon_lat();
  CPLErrorReset();
  Transform ct(OGRCreateCoordinateTransformation(&src, &dst));
  if (!ct) {
    const std::string why = CPLGetLastErrorMsg();
    throw InputError(what + ": its CRS cannot be transformed to lon/lat" + (why.empty() ? "" : " (" + why + ")"));
  }
  return ct;
}

LocalFrame::LocalFrame(const LonLatBox& area) {
  const double lon_c = (area.lon0 + area.lon1) / 2, lat_c = (area.lat0 + area.lat1) / 2;
  const int zone = std::clamp(static_cast<int>(std::floor((lon_c + 180.0) / 6.0)) + 1, 1, 60);
  const int epsg = (lat_c >= 0 ? 32600 : 32700) + zone;
  OGRSpatialReference utm;
  if (utm.importFromEPSG(epsg) != OGRERR_NONE) throw InputError("cannot load EPSG:" + std::to_string(epsg));
  utm.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  const OGRSpatialReference ll = wgs84_lon_lat();
  to_utm_.reset(OGRCreateCoordinateTransformation(&ll, &utm));
  if (!to_utm_) throw InputError("cannot build the lon/lat -> EPSG:" + std::to_string(epsg) + " transformation");
  geo_.crs = "EPSG:" + std::to_string(epsg);
  // The envelope of the area's boundary, densified: its edges curve in UTM.
  double e0 = std::numeric_limits<double>::infinity(), n0 = e0, e1 = -e0, n1 = -e0;
  constexpr int kSteps = 32;
  for (int k = 0; k <= kSteps; ++k) {
    const double f = static_cast<double>(k) / kSteps;
    const double lons[4] = {area.lon0 + f * (area.lon1 - area.lon0), area.lon0 + f * (area.lon1 - area.lon0), area.lon0,
                            area.lon1};
    const double lats[4] = {area.lat0, area.lat1, area.lat0 + f * (area.lat1 - area.lat0),
                            area.lat0 + f * (area.lat1 - area.lat0)};
    for (int s = 0; s < 4; ++s) {
      double x = lons[s], y = lats[s];
      if (!to_utm_->Transform(1, &x, &y)) throw InputError("the area cannot be projected to " + geo_.crs);
      e0 = std::min(e0, x), e1 = std::max(e1, x), n0 = std::min(n0, y), n1 = std::max(n1, y);
    }
  }
  geo_.origin_e = e0;
  geo_.origin_n = n0;
  width_m_ = e1 - e0;
  height_m_ = n1 - n0;
}

Point2 LocalFrame::to_local(double lon, double lat) const {
  double x = lon, y = lat;
  if (!to_utm_->Transform(1, &x, &y) || !std::isfinite(x) || !std::isfinite(y))
    throw InputError("cannot project lon/lat (" + std::to_string(lon) + ", " + std::to_string(lat) + ") to " +
                     geo_.crs);
  return {x - geo_.origin_e, y - geo_.origin_n};
}

}  // namespace stwo
