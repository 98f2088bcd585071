// Input checks a World needs before it compiles a scenario: every number
// finite and inside a physical range (so that no cast to int and no sum can
// overflow), unique names, and a backhaul topology that the paper's model can
// mean. Each refusal is an InputError naming the field, e.g.
//   base_stations[2] (BS3).backhaul[1]: link "BS1-AGG1" (bs_agg) leaves a BS ...
// The rules are documented in README.md ("Input ranges", "Backhaul topology").
#pragma once

#include <string>
#include <vector>

#include "stwo/model/scenario.hpp"

namespace stwo {

// The link kinds with a meaning; "" (no kind) and "x-..." labels are custom.
inline constexpr const char* kLinkKinds[] = {"bs_agg", "agg_agg", "agg_core", "bs_core"};

// One row of the ranges table: field pattern, bounds, unit and why.
struct InputRange {
  const char* key;  // what the checks name it by
  const char* field;
  double min;
  double max;
  const char* unit;
  const char* why;
};
const std::vector<InputRange>& input_ranges();

// A number as a message shows it (shortest `<<` form: 1e+308, not 300 digits).
std::string short_number(double v);

// Ranges of every number, unique BS/link/building names, link kinds and the
// backhaul topology. Throws InputError naming the first bad field.
void validate_scenario_input(const Scenario& s);

// Levenshtein distance, with a prefix counting as distance 1 ("rate" ~
// "rate_mbps"): how near a mistyped name is to a known one.
int name_distance(const std::string& a, const std::string& b);
// The nearest of `known` to `name` when it is near enough to be a typo, else "".
std::string nearest_name(const std::string& name, const std::vector<std::string>& known);

}  // namespace stwo
