// Unknown fields: every key of a scenario or result file that no reader
// uses, with its JSON path and the nearest known name, so that a typo such as
// "backgroud_gbps" is reported instead of silently ignored. Keys starting
// with "_" are comments and never reported.
//
// A new field must be added to the tables in known_fields.cpp, or it is
// reported as unknown (tests/test_validation.cpp keeps every field that
// scenario_to_json writes known).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace stwo {

struct UnknownField {
  std::string path;        // "radio.rsrp_tar_dbm", "uavs[3].rate"
  std::string suggestion;  // "rsrp_target_dbm", "motion.allow_wait", or ""
  // "radio.rsrp_tar_dbm is not a known field (did you mean rsrp_target_dbm?)"
  std::string message() const;
};

// Unknown keys of a scenario object; `prefix` is put before every path.
std::vector<UnknownField> unknown_scenario_fields(const nlohmann::json& scenario, const std::string& prefix = "");
// Unknown keys of a result object, its embedded scenario included.
std::vector<UnknownField> unknown_result_fields(const nlohmann::json& result);

// For a required `key` missing from `object` (at `path`, "" for the top
// level): "; links[0] has \"capcity_gbps\": did you mean capacity_gbps?" when
// a key of `object` that is no known field name is near `key`, else "".
std::string misspelled_required(const nlohmann::json& object, const std::string& path, const std::string& key);

}  // namespace stwo
