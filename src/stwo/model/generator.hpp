// Scenario generation: UAVs from a scenario's uav_generator (docs/MODEL.md) and, for
// benchmarks and large studies, whole synthetic cities.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "stwo/model/scenario.hpp"

namespace stwo {

// Fills scenario.uavs from scenario.uav_generator when the list is empty.
void resolve_uavs(Scenario& scenario);

class World;
// regenerate_uavs (scenario.hpp) on `world`, compiled from `scenario` (its
// UAVs aside), for a caller that has one. Every start reaches its goal within
// the horizon; UAV k flies to goals[k mod K]; departures uniform in [0, W].
void regenerate_uavs(Scenario& scenario, const World& world);

struct CityOptions {
  int width = 100;
  int height = 100;
  double resolution_m = 10.0;
  int buildings = 10;
  double building_min_height_m = 30.0;
  double building_max_height_m = 200.0;
  int base_stations = 5;
  int aggregation_nodes = 3;
  int uavs = 100;
  double rate_mbps = 1000.0;
  double bs_agg_gbps = 50.0;
  double agg_core_gbps = 100.0;
  std::uint64_t seed = 1;
  // Goals drawn from this many hub nodes (1: the classic single goal).
  int goals = 1;
  // Departures uniform in [0, departure_window] steps (0: all leave at once).
  int departure_window = 0;
  std::optional<double> rsrp_min_dbm;  // attach floor written to radio.rsrp_min_dbm
};

// Applies `--preset district|city` (docs/CLI.md) to `options`; false for an unknown
// name. Explicit options are applied after it by the caller, so they override.
bool apply_city_preset(const std::string& name, CityOptions& options);

// A random city: buildings, BSs on a jittered lattice each homed on an AGG,
// UAVs starting in the lower-left 60 % and flying to a common goal near the
// upper-right corner (the layout of the paper's experiment, scaled). With
// goals > 1 or a departure window the UAVs are written out explicitly (the
// scenario then has no uav_generator: one goal and one departure cannot
// describe them). Building footprints shrink as 1/sqrt(buildings/10) past 10
// buildings so that they cover about the same share of the city at any count.
Scenario generate_city(const CityOptions& options);

}  // namespace stwo
