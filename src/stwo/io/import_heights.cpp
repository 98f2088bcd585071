#include "stwo/io/import_heights.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

namespace stwo {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// One number with an optional unit; `units` false accepts a bare number only.
std::optional<double> parse_one(std::string_view part, bool units) {
  part = trim(part);
  double v = 0;
  const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
  if (ec != std::errc() || end == part.data() || !std::isfinite(v) || v < 0) return std::nullopt;
  const std::string unit = lower(trim(std::string_view(end, part.data() + part.size() - end)));
  if (unit.empty()) return v;
  if (!units) return std::nullopt;
  if (unit == "m" || unit == "metre" || unit == "metres" || unit == "meter" || unit == "meters") return v;
  if (unit == "ft" || unit == "feet" || unit == "foot" || unit == "'") return v * 0.3048;
  return std::nullopt;
}

std::optional<double> parse_list(std::string_view text, bool units) {
  text = trim(text);
  if (text.empty()) return std::nullopt;
  std::optional<double> best;
  while (true) {
    const std::size_t semi = text.find(';');
    const auto v = parse_one(text.substr(0, semi), units);
    if (!v) return std::nullopt;
    best = std::max(best.value_or(*v), *v);
    if (semi == std::string_view::npos) return best;
    text.remove_prefix(semi + 1);
  }
}

}  // namespace

std::optional<double> parse_length_m(std::string_view text) { return parse_list(text, true); }
std::optional<double> parse_level_count(std::string_view text) { return parse_list(text, false); }

const char* height_source_name(HeightSource s) {
  switch (s) {
    case HeightSource::Height:
      return "height";
    case HeightSource::Levels:
      return "building:levels";
    case HeightSource::NumFloors:
      return "num_floors";
    case HeightSource::Default:
      return "default";
  }
  return "?";
}

BuildingHeight building_height(const std::function<std::string(const char*)>& tag, const HeightRule& rule) {
  BuildingHeight h;
  auto note_bad = [&](const char* key, const std::string& value) {
    if (h.unparsed.empty()) h.unparsed = std::string(key) + "=" + value;
  };
  // A value present and parsed; a value present but unparsed is noted.
  auto read = [&](const char* key, bool length) -> std::optional<double> {
    const std::string v = tag(key);
    if (trim(v).empty()) return std::nullopt;
    auto parsed = length ? parse_length_m(v) : parse_level_count(v);
    if (!parsed) note_bad(key, v);
    return parsed;
  };
  const auto height = read("height", true);
  const auto levels = height ? std::nullopt : read("building:levels", false);
  const auto roof = levels ? read("roof:levels", false) : std::nullopt;
  const auto floors = height || levels ? std::nullopt : read("num_floors", false);
  if (height && *height > 0) {
    h.height_m = *height, h.source = HeightSource::Height;
  } else if (levels && *levels + roof.value_or(0) > 0) {
    h.height_m = (*levels + roof.value_or(0)) * rule.level_height_m, h.source = HeightSource::Levels;
  } else if (floors && *floors > 0) {
    h.height_m = *floors * rule.level_height_m, h.source = HeightSource::NumFloors;
  } else {
    h.height_m = rule.default_height_m, h.source = HeightSource::Default;
  }
  if (const auto base = read("min_height", true)) {
    h.min_height_m = *base;
  } else if (const auto level = read("building:min_level", false)) {
    h.min_height_m = *level * rule.level_height_m;
  }
  return h;
}

}  // namespace stwo
