#include "stwo/io/import_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "stwo/io/import_buildings.hpp"
#include "stwo/model/world.hpp"

namespace stwo {
namespace {

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

std::string by_reason(const std::map<std::string, long>& m) {
  std::string out;
  for (const auto& [k, n] : m) out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + k;
  return out.empty() ? "none" : out;
}

// The attach floor and what it leaves: coverage holes with one, the weakest
// signal a BS may then serve without one.
std::string radio_summary(const World& w) {
  long free = 0, holes = 0;
  double weakest = 0;
  for (int n = 0; n < w.node_count(); ++n) {
    if (w.no_fly(n)) continue;
    ++free;
    if (w.coverage_hole(n)) {
      ++holes;
      continue;
    }
    weakest = std::min(weakest, w.eligible_rsrp(n, w.eligible(n).size() - 1));
  }
  std::ostringstream out;
  if (const auto& floor = w.scenario().radio.rsrp_min_dbm) {
    out << "  radio: attach floor radio.rsrp_min_dbm " << fixed(*floor, 1)
        << " dBm (--rsrp-min-dbm X or none): " << holes << " of " << free << " free nodes ("
        << fixed(free ? 100.0 * holes / free : 0.0, 1) << " %) are coverage holes, which no UAV enters\n";
  } else {
    out << "  radio: no attach floor (--rsrp-min-dbm none): every BS may serve every node, Optical-only down to "
        << fixed(weakest, 1) << " dBm; give --rsrp-min-dbm X to refuse weaker signals\n";
  }
  return out.str();
}

}  // namespace

ImportResult import_scenario(const ImportOptions& o) {
  ImportCounts counts;
  const auto raw = read_buildings(o.buildings, o.heights, counts);
  if (raw.empty())
    throw InputError(o.buildings + ": no building footprint among its " + std::to_string(counts.read) +
                     " features (skipped: " + by_reason(counts.skipped) + ")");
  const LonLatBox area = o.bbox ? *o.bbox : buildings_extent(raw);
  if (!(area.lon1 > area.lon0) || !(area.lat1 > area.lat0))
    throw InputError(o.buildings + ": the area has no extent (give --bbox)");
  const LocalFrame frame(area);
  // Rounded up: node (w - 1, h - 1) lies at or past the area's east and north edges.
  const double w = std::ceil(frame.width_m() / o.resolution_m) + 1,
               h = std::ceil(frame.height_m() / o.resolution_m) + 1;
  if (w * h > static_cast<double>(o.max_nodes))
    throw InputError(o.buildings + ": the area (" + fixed(frame.width_m() / 1000, 2) + " km x " +
                     fixed(frame.height_m() / 1000, 2) + " km) at " + fixed(o.resolution_m, 1) + " m needs " +
                     fixed(w, 0) + " x " + fixed(h, 0) + " nodes, more than --max-nodes " +
                     std::to_string(o.max_nodes) + " (use a coarser --resolution-m or a smaller --bbox)");

  ImportResult result;
  Scenario& s = result.scenario;
  s.name = std::filesystem::path(o.buildings).stem().string();
  s.grid = {static_cast<int>(w), static_cast<int>(h), o.resolution_m};
  s.altitude_m = o.altitude_m;
  s.geo = frame.geo();
  s.radio.rsrp_min_dbm = o.rsrp_min_dbm;
  s.buildings = place_buildings(raw, frame, area, counts);
  if (s.buildings.empty())
    throw InputError(o.buildings + ": no building in the area (skipped: " + by_reason(counts.skipped) + ")");

  std::ostringstream out;
  out << "stwo import: " << o.buildings << ": " << counts.read << " features read, " << counts.imported
      << " buildings imported\n";
  out << "  skipped: " << by_reason(counts.skipped) << "\n";
  out << "  heights: " << by_reason(counts.heights) << "; " << counts.unparsed_heights << " did not parse\n";
  if (!o.sites.empty()) {
    SiteCounts sc;
    s.base_stations = sites_to_base_stations(read_cells(o.sites), frame, area, o.site, sc, o.sites);
    attach_backhaul(s.base_stations, s.links, o.backhaul);
    out << "  sites: " << o.sites << ": " << sc.read << " read, " << sc.other_radio << " other radio, " << sc.outside
        << " outside the area, " << sc.kept << " kept -> " << s.base_stations.size()
        << " base stations after merging within " << fixed(o.site.merge_m, 0) << " m\n";
    out << "  backhaul: " << s.links.size() - s.base_stations.size() << " AGGs ("
        << (o.backhaul.file.empty() ? "k-means" : o.backhaul.file) << "), " << o.backhaul.bs_agg_gbps
        << " Gbps BS-AGG, " << o.backhaul.agg_core_gbps << " Gbps AGG-Core\n";
  } else {
    out << "  sites: none (no --sites): add base_stations and links before planning\n";
  }
  out << "  grid: " << s.grid.width << " x " << s.grid.height << " nodes at " << o.resolution_m << " m ("
      << fixed(frame.width_m() / 1000, 2) << " km x " << fixed(frame.height_m() / 1000, 2) << " km), frame "
      << s.geo->crs << " origin (" << fixed(s.geo->origin_e, 2) << ", " << fixed(s.geo->origin_n, 2) << ")\n";
  if (!s.base_stations.empty()) {
    const World world(s);
    out << radio_summary(world);
    place_uavs(s, world, o.uavs);
    out << "  uavs: " << s.uavs.size() << " from uav_generator (seed " << o.uavs.seed << ") to " << o.uavs.goals
        << (o.uavs.goals == 1 ? " goal" : " goals") << ", departures in [0, " << o.uavs.departure_window
        << "]; --uavs N and --seed S on plan, compare and sweep redraw them\n";
  } else if (o.uavs_given) {
    throw InputError("--uavs needs --sites (UAVs are placed on covered nodes)");
  } else {
    out << "  uavs: none (UAVs are placed on covered nodes: give --sites)\n";
  }
  for (const auto& n : counts.notes) out << "  note: " << n << "\n";
  const long noted = counts.unparsed_heights + [&] {
    long k = 0;
    for (const auto& [r, n] : counts.skipped) k += n;
    return k;
  }();
  if (noted > static_cast<long>(counts.notes.size()))
    out << "  note: ... and " << noted - static_cast<long>(counts.notes.size()) << " more\n";
  result.summary = out.str();
  return result;
}

}  // namespace stwo
