// Building heights from map tags (docs/FORMATS.md): "12 m", "12.5", "40 ft", level
// counts, lists "2;4;11" (their largest number).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace stwo {

// A length in metres: a number with an optional unit (m, metre(s), meter(s),
// ft, feet, foot, '); a ';'-separated list gives its largest member. nullopt
// when any part does not parse or a value is negative or not finite.
std::optional<double> parse_length_m(std::string_view text);

// A count of levels ("4", "4.5", "2;4" -> 4); nullopt when it does not parse.
std::optional<double> parse_level_count(std::string_view text);

enum class HeightSource { Height, Levels, NumFloors, Default };
const char* height_source_name(HeightSource s);

struct HeightRule {
  double level_height_m = 3.5;
  double default_height_m = 10.0;
};

struct BuildingHeight {
  double height_m = 0;
  double min_height_m = 0;
  HeightSource source = HeightSource::Default;
  std::string unparsed;  // the first tag present that did not parse ("height=tall"), else empty
};

// Applies the rule to a feature's tags (`tag(key)` gives the value, or an
// empty string when absent): height, else (building:levels + roof:levels) x
// level height, else num_floors x level height, else the default; the base is
// min_height, else building:min_level x level height, else 0. A tag that does
// not parse is reported in `unparsed` and the next rule applies.
BuildingHeight building_height(const std::function<std::string(const char*)>& tag, const HeightRule& rule);

}  // namespace stwo
