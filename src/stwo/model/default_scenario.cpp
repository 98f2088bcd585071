#include "stwo/model/default_scenario.hpp"

#include "stwo/model/generator.hpp"

namespace stwo {

Scenario default_scenario() {
  Scenario s;
  s.name = "paper-default";
  s.grid = {100, 100, 10.0};
  s.altitude_m = 100.0;
  // Layout (the paper gives none): see README "The default scenario".
  s.buildings = {
      {"B1", 300, 200, 420, 330, 150},
      {"B2", 550, 450, 700, 560, 120},
      {"B3", 650, 700, 760, 800, 90},
  };
  // Positions and heights calibrated by tools/calibrate.py (seed 1, 200
  // iterations, then 120 with --rsrp-margin 0.6) so that Vanilla and
  // Signal-Aware match the paper's Table II at N = 200 (mean of seeds 1-3) and
  // the foundation's claims hold with room; see README "The default scenario".
  s.base_stations = {
      {"BS1", 240, 260, 60, {"BS1-AGG1", "AGG1-CORE"}}, {"BS2", 410, 160, 45, {"BS2-AGG1", "AGG1-CORE"}},
      {"BS3", 260, 400, 60, {"BS3-AGG2", "AGG2-CORE"}}, {"BS4", 500, 600, 30, {"BS4-AGG2", "AGG2-CORE"}},
      {"BS5", 830, 890, 60, {"BS5-AGG3", "AGG3-CORE"}},
  };
  s.links = {
      {"BS1-AGG1", "bs_agg", 50, 0},     {"BS2-AGG1", "bs_agg", 50, 0},     {"BS3-AGG2", "bs_agg", 50, 0},
      {"BS4-AGG2", "bs_agg", 50, 0},     {"BS5-AGG3", "bs_agg", 50, 0},     {"AGG1-CORE", "agg_core", 100, 0},
      {"AGG2-CORE", "agg_core", 100, 0}, {"AGG3-CORE", "agg_core", 100, 0},
  };
  UavGenerator g;
  g.count = 120;
  g.seed = 1;
  g.region[0] = 0;
  g.region[1] = 0;
  g.region[2] = 600;
  g.region[3] = 600;
  g.goal = {900, 900};
  g.rate_mbps = 1000;
  s.uav_generator = g;
  s.radio = {-35.0, 25.0, -76.0, -88.0};  // attach floor: see README
  s.cost = {1.0, 2.5, 1800.0, 0.8, 16.0};
  s.metrics = {1.0, 0.8};
  s.motion = {false, 400};
  regenerate_uavs(s);
  return s;
}

}  // namespace stwo
