// `stwo import` (docs/FORMATS.md): a plannable scenario from building footprints,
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

inline constexpr double kImportRsrpMinDbm = -100.0;

struct ImportOptions {
  std::string buildings, sites;
  BackhaulOptions backhaul;
  std::optional<LonLatBox> bbox;  // unset: the buildings' extent
  double resolution_m = 10.0;
  double altitude_m = 100.0;
  HeightRule heights;
  SiteOptions site;
  // The attach floor radio.rsrp_min_dbm (unset: none). By default the
  // floor of the district and city presets, so that no method serves a UAV
  // from a BS whose signal is far too weak there (Optical-only would).
  std::optional<double> rsrp_min_dbm = kImportRsrpMinDbm;
  UavPlacement uavs;
  bool uavs_given = false;  // --uavs given (refused without sites)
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
