// `stwo import` (SPEC §9): a plannable scenario from building footprints,
// cell sites and a backhaul layout, in a local UTM frame recorded in `geo`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "stwo/io/import_backhaul.hpp"
#include "stwo/io/import_frame.hpp"
#include "stwo/io/import_heights.hpp"
#include "stwo/io/import_sites.hpp"
#include "stwo/io/import_uavs.hpp"

namespace stwo {

struct ImportOptions {
  std::string buildings, sites;
  BackhaulOptions backhaul;
  std::optional<LonLatBox> bbox;  // unset: the buildings' extent
  double resolution_m = 10.0;
  double altitude_m = 100.0;
  HeightRule heights;
  SiteOptions site;
  std::optional<double> rsrp_min_dbm;
  UavPlacement uavs;
  long long max_nodes = 4'000'000;
};

struct ImportResult {
  Scenario scenario;
  std::string summary;  // one screen: counts, skips by reason, heights by source, grid
};

// Throws InputError naming the file and feature/line for bad input; nothing
// is written here (the caller writes the scenario atomically).
ImportResult import_scenario(const ImportOptions& options);

}  // namespace stwo
