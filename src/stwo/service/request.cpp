#include "stwo/service/request.hpp"

#include <cmath>

#include "stwo/model/validate.hpp"

namespace stwo::service {

using nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& field, const std::string& what) { throw InputError(field + ": " + what); }

Point2 point_of(const json& v, const std::string& field) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    fail(field, "expected [x, y] in metres, got " + v.dump());
  const Point2 p{v[0].get<double>(), v[1].get<double>()};
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail(field, "expected finite numbers, got " + v.dump());
  return p;
}

// "(x, y)" as the message shows it.
// Appends: GCC 12 warns -Wrestrict falsely on a literal + temporary string.
std::string point_text(Point2 p) {
  std::string s = "(";
  s += short_number(p.x);
  s += ", ";
  s += short_number(p.y);
  s += ")";
  return s;
}

int node_of(const World& world, Point2 p, const std::string& field) {
  const int n = world.snap(p);
  if (n < 0) fail(field, point_text(p) + " is outside the grid");
  if (world.no_fly(n)) fail(field, point_text(p) + " is inside a building taller than the flight altitude");
  if (world.coverage_hole(n))
    fail(field, point_text(p) + " is in a coverage hole (no BS reaches radio.rsrp_min_dbm there)");
  return n;
}

}  // namespace

bool valid_flight_id(const std::string& id) {
  if (id.empty() || id.size() > 64) return false;
  for (const char c : id)
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
          c == '-'))
      return false;
  return true;
}

bool valid_idempotency_key(const std::string& key) {
  if (key.empty() || key.size() > 128) return false;
  for (const char c : key)
    if (c < 0x20 || c > 0x7e) return false;
  return true;
}

FlightRequest parse_flight_request(const json& body, const World& world) {
  if (!body.is_object()) fail("(body)", "expected a JSON object");
  static const std::vector<std::string> known = {"id", "start", "goal", "departure", "rate_mbps"};
  for (const auto& [key, value] : body.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    const std::string near = nearest_name(key, known);
    fail(key, near.empty() ? "unknown field" : "unknown field (did you mean \"" + near + "\"?)");
  }
  FlightRequest r;
  if (const auto it = body.find("id"); it != body.end()) {
    if (!it->is_string() || !valid_flight_id(it->get<std::string>()))
      fail("id", "expected 1-64 characters of A-Z a-z 0-9 . _ -, got " + it->dump());
    r.id = it->get<std::string>();
  }
  for (const char* field : {"start", "goal"})
    if (!body.contains(field)) fail(field, "missing required field");
  r.spec.start = point_of(body.at("start"), "start");
  r.spec.goal = point_of(body.at("goal"), "goal");
  node_of(world, r.spec.start, "start");
  node_of(world, r.spec.goal, "goal");
  r.spec.departure = 0;
  if (const auto it = body.find("departure"); it != body.end()) {
    const bool integral = it->is_number_integer() || it->is_number_unsigned() ||
                          (it->is_number_float() && std::floor(it->get<double>()) == it->get<double>());
    const double d = it->is_number() ? it->get<double>() : -1.0;
    if (!integral || !(d >= 0 && d <= kMaxDeparture))
      fail("departure", "expected an integer step in 0.." + std::to_string(kMaxDeparture) + ", got " + it->dump());
    r.spec.departure = static_cast<int>(d);
  }
  const auto& gen = world.scenario().uav_generator;
  if (const auto it = body.find("rate_mbps"); it != body.end()) {
    if (!it->is_number() || !(it->get<double>() > 0) || !std::isfinite(it->get<double>()))
      fail("rate_mbps", "expected a positive number, got " + it->dump());
    r.spec.rate_mbps = it->get<double>();
  } else if (gen) {
    r.spec.rate_mbps = gen->rate_mbps;
  } else {
    fail("rate_mbps", "missing required field (the scenario has no uav_generator.rate_mbps to default to)");
  }
  return r;
}

FlightRequest parse_flight_request(const std::string& text, const World& world) {
  json body;
  try {
    body = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, out_of_range (1e400)
    fail("(body)", std::string("malformed JSON (") + e.what() + ")");
  }
  return parse_flight_request(body, world);
}

}  // namespace stwo::service
