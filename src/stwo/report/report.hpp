// `stwo report` (docs/FORMATS.md): one self-contained interactive HTML page for one
// or more results of the same scenario.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stwo/io/result_io.hpp"

namespace stwo {

struct ReportInput {
  std::string path;  // for messages
  LoadedResult result;
};

// The data the page draws: the scenario (rings of buildings, BSs grouped by
// AGG, coverage holes) and per result its paths, serving BSs, RSRP, link loads
// and metrics. Throws InputError when the results' scenarios differ.
nlohmann::json report_data(const std::vector<ReportInput>& inputs);

// JSON text that cannot end or comment out the <script> element it sits in:
// <, >, & and U+2028/U+2029 become \u escapes (all non-ASCII is escaped).
std::string script_safe_json(const nlohmann::json& j);

// The whole page: inline style, script and data, and a Content-Security-Policy
// that allows no network request.
std::string report_html(const std::vector<ReportInput>& inputs);

}  // namespace stwo
