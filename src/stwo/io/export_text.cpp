// Line-oriented exports: the ns-2 mobility trace and the two CSV tables.
#include <cmath>
#include <optional>
#include <sstream>

#include "stwo/io/export_common.hpp"

namespace stwo::exporting {

std::string export_ns2(const LoadedResult& r, const ExportOptions& o) {
  const Scenario& s = r.scenario;
  std::ostringstream out;
  // No names here: they are untrusted text and this is a script language.
  out << "# stwo " << method_name(r.method) << " plan: node k = uavs[k], step_s " << number(o.step_s)
      << ", local metres\n";
  for (std::size_t k = 0; k < r.uavs.size(); ++k) {
    const UavPlan& u = r.uavs[k];
    const Point2 start = node_point(s, u.nodes.front());
    out << "$node_(" << k << ") set X_ " << number(start.x) << "\n";
    out << "$node_(" << k << ") set Y_ " << number(start.y) << "\n";
    out << "$node_(" << k << ") set Z_ " << number(s.altitude_m) << "\n";
  }
  for (std::size_t k = 0; k < r.uavs.size(); ++k) {
    const UavPlan& u = r.uavs[k];
    for (std::size_t step = 1; step < u.nodes.size(); ++step) {
      const Point2 from = node_point(s, u.nodes[step - 1]), to = node_point(s, u.nodes[step]);
      const int t = u.departure + static_cast<int>(step);
      // Leave at (t - 1) * step_s so as to stand on the step's node at t * step_s.
      const double speed = std::hypot(to.x - from.x, to.y - from.y) / o.step_s;
      out << "$ns_ at " << number((t - 1) * o.step_s) << " \"$node_(" << k << ") setdest " << number(to.x) << " "
          << number(to.y) << " " << number(speed) << "\"\n";
    }
  }
  return out.str();
}

std::string export_csv(const LoadedResult& r, const ExportOptions& o) {
  const Scenario& s = r.scenario;
  std::optional<GeoTransform> geo;
  if (s.geo) geo.emplace(*s.geo);
  std::ostringstream out;
  out << "uav_id,t,time_s,i,j,x_m,y_m,z_m,lon,lat,serving_bs,serving_bs_name,rsrp_dbm\n";
  for (std::size_t k = 0; k < r.uavs.size(); ++k) {
    const UavPlan& u = r.uavs[k];
    for (std::size_t step = 0; step < u.nodes.size(); ++step) {
      const int t = u.departure + static_cast<int>(step), node = u.nodes[step];
      const Point2 p = node_point(s, node);
      std::string lon, lat;
      if (geo) {
        const auto [x, y] = geo->lon_lat(p);
        lon = number(x);
        lat = number(y);
      }
      const int bs = u.serving[step];
      out << u.id << ',' << t << ',' << number(t * o.step_s) << ',' << node % s.grid.width << ',' << node / s.grid.width
          << ',' << number(p.x) << ',' << number(p.y) << ',' << number(s.altitude_m) << ',' << lon << ',' << lat << ','
          << bs << ',' << csv_field(s.base_stations[bs].name) << ',' << number(r.reported_rsrp[k][step]) << '\n';
    }
  }
  return out.str();
}

std::string export_links_csv(const LoadedResult& r, const ExportOptions& o) {
  std::ostringstream out;
  out << "link,kind,t,time_s,load_gbps,capacity_gbps,ratio\n";
  for (std::size_t l = 0; l < r.scenario.links.size(); ++l) {
    const Link& link = r.scenario.links[l];
    const std::string name = csv_field(link.name), kind = csv_field(link.kind);
    const auto& load = r.reported_link_loads[l];
    for (std::size_t t = 0; t < load.size(); ++t)
      out << name << ',' << kind << ',' << t << ',' << number(static_cast<double>(t) * o.step_s) << ','
          << number(load[t]) << ',' << number(link.capacity_gbps) << ',' << number(load[t] / link.capacity_gbps)
          << '\n';
  }
  return out.str();
}

}  // namespace stwo::exporting
