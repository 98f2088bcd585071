// Scenario files (docs/FORMATS.md): JSON <-> Scenario, with messages that name the field.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "stwo/model/scenario.hpp"

namespace stwo {

inline constexpr const char* kScenarioSchema = "stwo.scenario/1";

// Parses a scenario object; throws InputError "FIELD: problem". Optional
// sections (radio, cost, metrics, motion, altitude_m, buildings) default to
// the paper's values. "uavs" may be absent when "uav_generator" is given.
Scenario scenario_from_json(const nlohmann::json& j);

// The resolved scenario, UAVs listed, horizon written out.
nlohmann::json scenario_to_json(const Scenario& s);

// Reads and parses a file; errors are prefixed with the path. UAVs are not
// generated here (see resolve_uavs), so that overrides can apply first.
Scenario load_scenario_file(const std::string& path);

}  // namespace stwo
