// Map exports: GeoJSON (RFC 7946, MF-JSON-style per-vertex times) and KML
// gx:Track. Lon/lat through PROJ when the scenario has a geo block.
#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "stwo/io/export_common.hpp"
#include "stwo/model/geometry.hpp"

namespace stwo::exporting {
namespace {

using nlohmann::json;

// Twice the signed area: > 0 for a counter-clockwise ring.
double signed_area2(const std::vector<Point2>& ring) {
  double a = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2 &p = ring[i], &q = ring[(i + 1) % ring.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return a;
}

// Local point -> GeoJSON position, lon/lat when there is a transform.
struct Positions {
  const std::optional<GeoTransform>& geo;
  json operator()(Point2 p) const {
    if (!geo) return {p.x, p.y};
    const auto [lon, lat] = geo->lon_lat(p);
    return {lon, lat};
  }
  json operator()(Point2 p, double z) const {
    json pos = (*this)(p);
    pos.push_back(z);
    return pos;
  }
};

}  // namespace

std::string export_geojson(const LoadedResult& r, const ExportOptions& o) {
  const Scenario& s = r.scenario;
  std::optional<GeoTransform> geo;
  if (s.geo) geo.emplace(*s.geo);
  const Positions position{geo};
  json features = json::array();
  for (const UavPlan& u : r.uavs) {
    json coords = json::array(), times = json::array();
    for (std::size_t step = 0; step < u.nodes.size(); ++step) {
      coords.push_back(position(node_point(s, u.nodes[step]), s.altitude_m));
      times.push_back(format_iso8601(o.start_epoch_s + (u.departure + static_cast<double>(step)) * o.step_s));
    }
    if (coords.size() == 1) {  // a LineString needs two positions: stand still for one step
      coords.push_back(coords[0]);
      times.push_back(times[0]);
    }
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "LineString"}, {"coordinates", std::move(coords)}}},
                        {"properties",
                         {{"kind", "uav"},
                          {"id", u.id},
                          {"departure", u.departure},
                          {"arrival", u.arrival},
                          {"length_m", u.length_m},
                          {"datetimes", std::move(times)}}}});
  }
  for (const BaseStation& b : s.base_stations)
    features.push_back(
        {{"type", "Feature"},
         {"geometry", {{"type", "Point"}, {"coordinates", position({b.x, b.y}, b.height_m)}}},
         {"properties", {{"kind", "bs"}, {"name", b.name}, {"height_m", b.height_m}, {"backhaul", b.backhaul}}}});
  for (const Building& b : s.buildings) {
    json rings = json::array();
    auto outlines = building_rings(b);
    for (std::size_t i = 0; i < outlines.size(); ++i) {
      auto& ring = outlines[i];
      // RFC 7946: outer ring counter-clockwise, holes clockwise, closed.
      if ((signed_area2(ring) > 0) != (i == 0)) std::reverse(ring.begin(), ring.end());
      json coords = json::array();
      for (const Point2& p : ring) coords.push_back(position(p));
      coords.push_back(coords[0]);
      rings.push_back(std::move(coords));
    }
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "Polygon"}, {"coordinates", std::move(rings)}}},
                        {"properties", {{"kind", "building"}, {"name", b.name}, {"height_m", b.height_m}}}});
  }
  json fc = {{"type", "FeatureCollection"}, {"name", s.name}};
  if (!geo) fc["stwo_crs"] = "local";
  fc["features"] = std::move(features);
  return fc.dump(1) + "\n";
}

std::string export_kml(const LoadedResult& r, const ExportOptions& o) {
  const Scenario& s = r.scenario;
  if (!s.geo)
    throw InputError(
        "scenario.geo: missing; kml needs lon/lat, so the scenario needs a geo block "
        "({\"crs\": ..., \"origin\": [E, N]}, docs/FORMATS.md)");
  const GeoTransform geo(*s.geo);
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<kml xmlns=\"http://www.opengis.net/kml/2.2\" xmlns:gx=\"http://www.google.com/kml/ext/2.2\">\n"
         "<Document>\n<name>"
      << xml_text(s.name + " (" + method_name(r.method) + ")") << "</name>\n";
  for (const UavPlan& u : r.uavs) {
    out << "<Placemark>\n<name>UAV " << u.id << "</name>\n<gx:Track>\n<altitudeMode>absolute</altitudeMode>\n";
    for (std::size_t step = 0; step < u.nodes.size(); ++step)
      out << "<when>" << format_iso8601(o.start_epoch_s + (u.departure + static_cast<double>(step)) * o.step_s)
          << "</when>\n";
    for (int node : u.nodes) {
      const auto [lon, lat] = geo.lon_lat(node_point(s, node));
      out << "<gx:coord>" << number(lon) << " " << number(lat) << " " << number(s.altitude_m) << "</gx:coord>\n";
    }
    out << "</gx:Track>\n</Placemark>\n";
  }
  for (const BaseStation& b : s.base_stations) {
    const auto [lon, lat] = geo.lon_lat({b.x, b.y});
    out << "<Placemark>\n<name>" << xml_text(b.name) << "</name>\n<Point><coordinates>" << number(lon) << ","
        << number(lat) << "," << number(b.height_m) << "</coordinates></Point>\n</Placemark>\n";
  }
  for (const Building& b : s.buildings) {
    out << "<Placemark>\n<name>" << xml_text(b.name) << "</name>\n<Polygon><extrude>1</extrude>"
        << "<altitudeMode>relativeToGround</altitudeMode>\n";
    const auto rings = building_rings(b);
    for (std::size_t i = 0; i < rings.size(); ++i) {
      const char* boundary = i == 0 ? "outerBoundaryIs" : "innerBoundaryIs";
      out << "<" << boundary << "><LinearRing><coordinates>";
      for (std::size_t v = 0; v <= rings[i].size(); ++v) {  // closed: the first point again at the end
        const auto [lon, lat] = geo.lon_lat(rings[i][v % rings[i].size()]);
        out << (v ? " " : "") << number(lon) << "," << number(lat) << "," << number(b.height_m);
      }
      out << "</coordinates></LinearRing></" << boundary << ">\n";
    }
    out << "</Polygon>\n</Placemark>\n";
  }
  out << "</Document>\n</kml>\n";
  return out.str();
}

}  // namespace stwo::exporting
