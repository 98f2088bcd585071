// The scenario as a user writes it (docs/MODEL.md, §5, §6): plain data, no derived tables.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace stwo {

// Raised for any bad input; the message names the file, field or UAV.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

struct GridSpec {
  int width = 100;
  int height = 100;
  double resolution_m = 10.0;
};

// A building (docs/MODEL.md, §9), closed solid in metres. Box form: [x0,x1] x [y0,y1]
// x [min_height_m, height_m]. Polygon form (footprint non-empty): the footprint
// minus its holes, extruded over [min_height_m, height_m]; x0..y1 then hold the
// footprint's bounding box (set on parse) so code that buckets by box still works.
struct Building {
  std::string name;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double height_m = 0;
  std::vector<Point2> footprint{};           // outer ring; empty: the box form
  std::vector<std::vector<Point2>> holes{};  // inner rings (polygon form only)
  double min_height_m = 0;                   // > 0: the solid starts above the ground
  std::string source_id{};                   // where it came from, e.g. "way/123456"

  bool is_polygon() const { return !footprint.empty(); }
};

// The local frame's place on Earth (docs/FORMATS.md): local (x, y) = projected
// (E - origin_e, N - origin_n) in `crs`.
struct GeoFrame {
  std::string crs;
  double origin_e = 0, origin_n = 0;
};

struct BaseStation {
  std::string name;
  double x = 0, y = 0, height_m = 0;
  std::vector<std::string> backhaul;  // link names, BS -> core
};

struct Link {
  std::string name;
  std::string kind;  // "bs_agg", "agg_core", or any user label
  double capacity_gbps = 0;
  double background_gbps = 0;
};

struct UavSpec {
  int id = 0;
  Point2 start;
  Point2 goal;
  double rate_mbps = 1000.0;
  int departure = 0;
};

struct UavGenerator {
  int count = 0;
  std::uint64_t seed = 1;
  double region[4] = {0, 0, 0, 0};  // x0, y0, x1, y1 in metres
  Point2 goal;
  double rate_mbps = 1000.0;
  // More goal points (optional; goals[0] is `goal`): UAV k flies to goals[k mod K].
  std::vector<Point2> goals;
  int departure_window = 0;  // departures uniform in [0, W] steps
};

struct RadioParams {
  double p0_dbm = -35.0;
  double block_loss_db = 25.0;
  double rsrp_target_dbm = -76.0;
  std::optional<double> rsrp_min_dbm;  // attach floor; unset: every BS eligible
};

struct CostParams {
  double alpha = 1.0;
  double beta = 2.5;
  double gamma = 1800.0;
  double theta = 0.8;
  double k = 16.0;
  // docs/BEYOND.md (beyond the paper): added at every step whose serving BS differs
  // from the previous step's; > 0 makes the serving BS part of the search state.
  double handover_cost = 0.0;
  // docs/BEYOND.md: U includes the planned UAV's own rate, so every airborne step
  // costs its marginal load.
  bool count_own_traffic = false;
};

struct MetricParams {
  double congestion_threshold = 1.0;
  double hotspot_threshold = 0.8;
};

struct MotionParams {
  bool allow_wait = false;
  std::optional<int> horizon;  // unset: 2 * (width + height)
};

// Optional tie of the local frame to the Earth (docs/FORMATS.md): local (x, y) =
// projected (E - origin_E, N - origin_N) in the CRS `crs` (PROJ string or EPSG code).
struct Scenario {
  std::string name = "unnamed";
  GridSpec grid;
  double altitude_m = 100.0;
  std::vector<Building> buildings;
  std::vector<BaseStation> base_stations;
  std::vector<Link> links;
  std::vector<UavSpec> uavs;
  std::optional<UavGenerator> uav_generator;
  RadioParams radio;
  CostParams cost;
  MetricParams metrics;
  MotionParams motion;
  std::optional<GeoFrame> geo;  // unset: a purely local scenario

  int horizon() const { return motion.horizon.value_or(2 * (grid.width + grid.height)); }
};

// Replaces the UAV list by `count` UAVs drawn from the scenario's generator
// (docs/MODEL.md): uniform start nodes in the start region, avoiding no-fly nodes,
// coverage holes and the goal node. Deterministic in the seed.
void regenerate_uavs(Scenario& scenario);

}  // namespace stwo
