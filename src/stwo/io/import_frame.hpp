// The local metric frame of an import (docs/FORMATS.md): the UTM zone of the area's
// centre (WGS 84, EPSG:326zz north / 327zz south), origin at the south-west
// corner of the area's projected envelope. Reprojection through GDAL/PROJ.
#pragma once

#include <memory>
#include <string>

#include <ogr_spatialref.h>

#include "stwo/model/scenario.hpp"

namespace stwo {

struct LonLatBox {
  double lon0 = 0, lat0 = 0, lon1 = 0, lat1 = 0;
  bool contains(double lon, double lat) const { return lon >= lon0 && lon <= lon1 && lat >= lat0 && lat <= lat1; }
  bool intersects(const LonLatBox& o) const {
    return o.lon0 <= lon1 && o.lon1 >= lon0 && o.lat0 <= lat1 && o.lat1 >= lat0;
  }
};

struct TransformDeleter {
  void operator()(OGRCoordinateTransformation* ct) const { OGRCoordinateTransformation::DestroyCT(ct); }
};
using Transform = std::unique_ptr<OGRCoordinateTransformation, TransformDeleter>;

// WGS 84 with lon/lat axis order (x = lon, y = lat), whatever the authority says.
OGRSpatialReference wgs84_lon_lat();

// A transformation from `source` to WGS 84 lon/lat; throws InputError
// "WHAT: ..." when PROJ cannot build it.
Transform transform_to_lon_lat(const OGRSpatialReference& source, const std::string& what);

class LocalFrame {
 public:
  explicit LocalFrame(const LonLatBox& area);
  // Local metres of a lon/lat point; throws InputError when it cannot be projected.
  Point2 to_local(double lon, double lat) const;
  GeoFrame geo() const { return geo_; }
  double width_m() const { return width_m_; }  // the area's projected envelope
  double height_m() const { return height_m_; }

 private:
  Transform to_utm_;
  GeoFrame geo_;
  double width_m_ = 0, height_m_ = 0;
};

}  // namespace stwo
