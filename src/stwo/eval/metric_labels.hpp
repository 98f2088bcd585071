// How a result's metrics (the keys of metrics_to_json) are labelled and shown
// to people: the compare table's column headings and units, in its order, then
// the metrics that table leaves out. One table, so that the HTML report and
// the CLI print the same names.
#pragma once

#include <string>
#include <string_view>

namespace stwo {

struct MetricLabel {
  std::string_view key;    // the metrics JSON key
  std::string_view label;  // heading with its unit, e.g. "PeakLoad(%)"
  double scale;            // shown value = scale * stored value (100: a ratio shown in %)
  int decimals;            // digits after the point (0: an integer count)
};

inline constexpr MetricLabel kMetricLabels[] = {
    {"peak_load", "PeakLoad(%)", 100, 2},
    {"congestion_ratio", "Cong(%)", 100, 2},
    {"hotspot_ratio", "Hotspot(%)", 100, 2},
    {"avg_rsrp_dbm", "AvgRSRP(dBm)", 1, 2},
    {"avg_length_m", "AvgLen(m)", 1, 1},
    {"makespan", "Makespan", 1, 0},
    {"handovers", "Handovers", 1, 0},
    {"min_rsrp_dbm", "MinRSRP(dBm)", 1, 2},
    {"below_target_ratio", "BelowTarget(%)", 100, 2},
    {"mean_flight_steps", "MeanFlight(steps)", 1, 1},
};

// peak_load_by_kind holds one ratio per link kind ("bs_agg", "agg_core" or a
// user's label): shown like PeakLoad, named after the kind (BS-AGG, AGG-CORE
// for the two the model knows, a user's label as it is).
inline constexpr std::string_view kPeakLoadByKindKey = "peak_load_by_kind";
inline std::string peak_load_by_kind_label(std::string_view kind) {
  const std::string_view name = kind == "bs_agg" ? "BS-AGG" : kind == "agg_core" ? "AGG-CORE" : kind;
  return "PeakLoad " + std::string(name) + "(%)";
}

}  // namespace stwo
