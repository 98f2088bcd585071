// What the export formats share: positions of path nodes, step times, number
// formatting, the local -> lon/lat transform (PROJ) and text escaping (GDAL).
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "stwo/io/export.hpp"

namespace stwo::exporting {

// Shortest text that reads back as the same double ("120", "14.142135623730951").
std::string number(double v);

// A grid node's point in local metres (docs/MODEL.md: node (i, j) at (i·res, j·res)).
Point2 node_point(const Scenario& s, int node);

// Local metres -> (lon, lat) in degrees through PROJ, from the scenario's geo
// block. Throws InputError naming scenario.geo.crs when PROJ cannot use it.
class GeoTransform {
 public:
  explicit GeoTransform(const GeoFrame& frame);
  ~GeoTransform();
  GeoTransform(const GeoTransform&) = delete;
  GeoTransform& operator=(const GeoTransform&) = delete;
  std::pair<double, double> lon_lat(Point2 local) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// RFC 4180 field (quoted when it holds a comma, quote or line break) and XML
// text, both by GDAL's CPLEscapeString.
std::string csv_field(const std::string& text);
std::string xml_text(const std::string& text);

std::string export_ns2(const LoadedResult& r, const ExportOptions& o);
std::string export_csv(const LoadedResult& r, const ExportOptions& o);
std::string export_links_csv(const LoadedResult& r, const ExportOptions& o);
std::string export_geojson(const LoadedResult& r, const ExportOptions& o);
std::string export_kml(const LoadedResult& r, const ExportOptions& o);

}  // namespace stwo::exporting
