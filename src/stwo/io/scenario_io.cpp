#include "stwo/io/scenario_io.hpp"

#include <cmath>

#include "stwo/io/files.hpp"
#include "stwo/io/json_file.hpp"
#include "stwo/io/known_fields.hpp"
#include "stwo/model/geometry.hpp"

namespace stwo {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw InputError(path + ": " + what); }

std::string type_of(const json& v) { return v.is_null() ? "null" : v.type_name(); }

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string at_index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

const json* find(const json& obj, const std::string& key) {
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

const json& require(const json& obj, const std::string& path, const std::string& key) {
  const json* v = find(obj, key);
  if (!v) fail(join(path, key), "missing required field" + misspelled_required(obj, path, key));
  return *v;
}

const json& as_object(const json& v, const std::string& path) {
  if (!v.is_object()) fail(path, "expected an object, got " + type_of(v));
  return v;
}

const json& as_array(const json& v, const std::string& path) {
  if (!v.is_array()) fail(path, "expected an array, got " + type_of(v));
  return v;
}

double as_number(const json& v, const std::string& path) {
  if (!v.is_number()) fail(path, "expected a number, got " + type_of(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(path, "expected a finite number");
  return d;
}

long long as_integer(const json& v, const std::string& path) {
  if (v.is_number_integer()) return v.get<long long>();
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 9e15) return static_cast<long long>(d);
  }
  fail(path, "expected an integer, got " + (v.is_number() ? v.dump() : type_of(v)));
}

int as_int(const json& v, const std::string& path) {
  const long long x = as_integer(v, path);
  if (x < -2000000000LL || x > 2000000000LL) fail(path, "integer out of range: " + v.dump());
  return static_cast<int>(x);
}

std::string as_string(const json& v, const std::string& path) {
  if (!v.is_string()) fail(path, "expected a string, got " + type_of(v));
  return v.get<std::string>();
}

bool as_bool(const json& v, const std::string& path) {
  if (!v.is_boolean()) fail(path, "expected true or false, got " + type_of(v));
  return v.get<bool>();
}

double number_or(const json& obj, const std::string& path, const std::string& key, double dflt) {
  const json* v = find(obj, key);
  return v ? as_number(*v, join(path, key)) : dflt;
}

double number_at(const json& obj, const std::string& path, const std::string& key) {
  return as_number(require(obj, path, key), join(path, key));
}

Point2 as_point(const json& v, const std::string& path) {
  as_array(v, path);
  if (v.size() != 2) fail(path, "expected [x, y], got " + std::to_string(v.size()) + " values");
  return {as_number(v[0], path + "[0]"), as_number(v[1], path + "[1]")};
}

// ---- polygon buildings and the geo block (docs/FORMATS.md) ----
std::vector<Point2> as_ring(const json& v, const std::string& path) {
  as_array(v, path);
  std::vector<Point2> ring;
  for (std::size_t i = 0; i < v.size(); ++i) ring.push_back(as_point(v[i], at_index(path, i)));
  if (clean_ring(ring).size() < 3) fail(path, "a ring needs at least 3 distinct points");
  return ring;
}

void parse_polygon_fields(const json& v, const std::string& path, Building& b) {
  if (const json* m = find(v, "min_height_m")) b.min_height_m = as_number(*m, join(path, "min_height_m"));
  if (const json* id = find(v, "source_id")) b.source_id = as_string(*id, join(path, "source_id"));
  const json* fp = find(v, "footprint");
  if (!fp) return;
  b.footprint = as_ring(*fp, join(path, "footprint"));
  if (const json* holes = find(v, "holes")) {
    const std::string hp = join(path, "holes");
    as_array(*holes, hp);
    for (std::size_t i = 0; i < holes->size(); ++i) b.holes.push_back(as_ring((*holes)[i], at_index(hp, i)));
  }
  set_bounding_box(b);
}

void write_polygon_fields(const Building& b, json& out) {
  if (b.is_polygon()) {
    for (const char* k : {"x0", "y0", "x1", "y1"}) out.erase(k);
    auto ring_json = [](const std::vector<Point2>& ring) {
      json r = json::array();
      for (const Point2& p : ring) r.push_back({p.x, p.y});
      return r;
    };
    out["footprint"] = ring_json(b.footprint);
    if (!b.holes.empty()) {
      out["holes"] = json::array();
      for (const auto& h : b.holes) out["holes"].push_back(ring_json(h));
    }
  }
  if (b.min_height_m != 0.0) out["min_height_m"] = b.min_height_m;
  if (!b.source_id.empty()) out["source_id"] = b.source_id;
}

GeoFrame parse_geo(const json& v, const std::string& path) {
  as_object(v, path);
  GeoFrame g;
  g.crs = as_string(require(v, path, "crs"), join(path, "crs"));
  const Point2 o = as_point(require(v, path, "origin"), join(path, "origin"));
  g.origin_e = o.x;
  g.origin_n = o.y;
  return g;
}
// ---- end polygon buildings and geo ----

Building parse_building(const json& v, const std::string& path) {
  as_object(v, path);
  Building b;
  if (const json* n = find(v, "name")) b.name = as_string(*n, join(path, "name"));
  b.height_m = number_at(v, path, "height_m");
  parse_polygon_fields(v, path, b);
  if (b.is_polygon()) return b;
  b.x0 = number_at(v, path, "x0");
  b.y0 = number_at(v, path, "y0");
  b.x1 = number_at(v, path, "x1");
  b.y1 = number_at(v, path, "y1");
  return b;
}

BaseStation parse_bs(const json& v, const std::string& path) {
  as_object(v, path);
  BaseStation b;
  if (const json* n = find(v, "name")) b.name = as_string(*n, join(path, "name"));
  b.x = number_at(v, path, "x");
  b.y = number_at(v, path, "y");
  b.height_m = number_at(v, path, "height_m");
  const std::string bp = join(path, "backhaul");
  const json& arr = as_array(require(v, path, "backhaul"), bp);
  for (std::size_t i = 0; i < arr.size(); ++i) b.backhaul.push_back(as_string(arr[i], at_index(bp, i)));
  return b;
}

Link parse_link(const json& v, const std::string& path) {
  as_object(v, path);
  Link l;
  l.name = as_string(require(v, path, "name"), join(path, "name"));
  if (const json* k = find(v, "kind")) l.kind = as_string(*k, join(path, "kind"));
  l.capacity_gbps = number_at(v, path, "capacity_gbps");
  l.background_gbps = number_or(v, path, "background_gbps", 0.0);
  return l;
}

UavSpec parse_uav(const json& v, const std::string& path, int fallback_id) {
  as_object(v, path);
  UavSpec u;
  const json* id = find(v, "id");
  u.id = id ? as_int(*id, join(path, "id")) : fallback_id;
  u.start = as_point(require(v, path, "start"), join(path, "start"));
  u.goal = as_point(require(v, path, "goal"), join(path, "goal"));
  u.rate_mbps = number_or(v, path, "rate_mbps", 1000.0);
  if (const json* d = find(v, "departure")) u.departure = as_int(*d, join(path, "departure"));
  return u;
}

UavGenerator parse_generator(const json& v, const std::string& path) {
  as_object(v, path);
  UavGenerator g;
  g.count = as_int(require(v, path, "count"), join(path, "count"));
  if (g.count < 0) fail(join(path, "count"), "must be >= 0");
  if (const json* s = find(v, "seed")) {
    const long long seed = as_integer(*s, join(path, "seed"));
    if (seed < 0) fail(join(path, "seed"), "must be >= 0");
    g.seed = static_cast<std::uint64_t>(seed);
  }
  const std::string rp = join(path, "start_region");
  const json& r = as_array(require(v, path, "start_region"), rp);
  if (r.size() != 4) fail(rp, "expected [x0, y0, x1, y1]");
  for (int i = 0; i < 4; ++i) g.region[i] = as_number(r[i], at_index(rp, i));
  if (g.region[0] > g.region[2] || g.region[1] > g.region[3]) fail(rp, "needs x0 <= x1 and y0 <= y1");
  // "goals" (optional) lists every goal, "goal" first; either may stand alone.
  if (const json* gs = find(v, "goals")) {
    const std::string gp = join(path, "goals");
    as_array(*gs, gp);
    if (gs->empty()) fail(gp, "must list at least one goal");
    for (std::size_t i = 0; i < gs->size(); ++i) g.goals.push_back(as_point((*gs)[i], at_index(gp, i)));
    g.goal = g.goals[0];
    if (const json* one = find(v, "goal")) {
      const Point2 p = as_point(*one, join(path, "goal"));
      if (p.x != g.goal.x || p.y != g.goal.y) fail(at_index(gp, 0), "must be uav_generator.goal");
    }
    if (g.goals.size() == 1) g.goals.clear();
  } else {
    g.goal = as_point(require(v, path, "goal"), join(path, "goal"));
  }
  g.rate_mbps = number_or(v, path, "rate_mbps", 1000.0);
  if (!(g.rate_mbps > 0)) fail(join(path, "rate_mbps"), "must be a positive number");
  if (const json* w = find(v, "departure_window")) {
    g.departure_window = as_int(*w, join(path, "departure_window"));
    if (g.departure_window < 0) fail(join(path, "departure_window"), "must be >= 0");
  }
  return g;
}

}  // namespace

Scenario scenario_from_json(const json& j) {
  as_object(j, "(top level)");
  Scenario s;
  if (const json* schema = find(j, "schema")) {
    const std::string v = as_string(*schema, "schema");
    if (v != kScenarioSchema) fail("schema", "expected \"" + std::string(kScenarioSchema) + "\", got \"" + v + "\"");
  }
  if (const json* n = find(j, "name")) s.name = as_string(*n, "name");

  const json& grid = as_object(require(j, "", "grid"), "grid");
  s.grid.width = as_int(require(grid, "grid", "width"), "grid.width");
  s.grid.height = as_int(require(grid, "grid", "height"), "grid.height");
  s.grid.resolution_m = number_at(grid, "grid", "resolution_m");
  if (s.grid.width <= 0) fail("grid.width", "must be positive, got " + std::to_string(s.grid.width));
  if (s.grid.height <= 0) fail("grid.height", "must be positive, got " + std::to_string(s.grid.height));
  s.altitude_m = number_or(j, "", "altitude_m", 100.0);

  if (const json* b = find(j, "buildings")) {
    as_array(*b, "buildings");
    for (std::size_t i = 0; i < b->size(); ++i)
      s.buildings.push_back(parse_building((*b)[i], at_index("buildings", i)));
  }
  const json& bss = as_array(require(j, "", "base_stations"), "base_stations");
  for (std::size_t i = 0; i < bss.size(); ++i)
    s.base_stations.push_back(parse_bs(bss[i], at_index("base_stations", i)));
  const json& links = as_array(require(j, "", "links"), "links");
  for (std::size_t i = 0; i < links.size(); ++i) s.links.push_back(parse_link(links[i], at_index("links", i)));

  if (const json* g = find(j, "uav_generator"); g && !g->is_null())
    s.uav_generator = parse_generator(*g, "uav_generator");
  if (const json* u = find(j, "uavs")) {
    as_array(*u, "uavs");
    // An empty list does not fall back to the generator: that would plan
    // UAVs the file does not list (README, "which wins").
    if (u->empty()) fail("uavs", "the list is empty; remove \"uavs\" to draw the UAVs from uav_generator");
    for (std::size_t i = 0; i < u->size(); ++i)
      s.uavs.push_back(parse_uav((*u)[i], at_index("uavs", i), static_cast<int>(i)));
  } else if (!s.uav_generator) {
    fail("uavs", "missing: give \"uavs\" or \"uav_generator\"");
  }

  if (const json* r = find(j, "radio")) {
    as_object(*r, "radio");
    s.radio.p0_dbm = number_or(*r, "radio", "p0_dbm", s.radio.p0_dbm);
    s.radio.block_loss_db = number_or(*r, "radio", "block_loss_db", s.radio.block_loss_db);
    s.radio.rsrp_target_dbm = number_or(*r, "radio", "rsrp_target_dbm", s.radio.rsrp_target_dbm);
    if (const json* f = find(*r, "rsrp_min_dbm"); f && !f->is_null())
      s.radio.rsrp_min_dbm = as_number(*f, "radio.rsrp_min_dbm");
  }
  if (const json* c = find(j, "cost")) {
    as_object(*c, "cost");
    s.cost.alpha = number_or(*c, "cost", "alpha", s.cost.alpha);
    s.cost.beta = number_or(*c, "cost", "beta", s.cost.beta);
    s.cost.gamma = number_or(*c, "cost", "gamma", s.cost.gamma);
    s.cost.theta = number_or(*c, "cost", "theta", s.cost.theta);
    s.cost.k = number_or(*c, "cost", "k", s.cost.k);
    s.cost.handover_cost = number_or(*c, "cost", "handover_cost", s.cost.handover_cost);
    if (const json* o = find(*c, "count_own_traffic")) s.cost.count_own_traffic = as_bool(*o, "cost.count_own_traffic");
  }
  if (const json* m = find(j, "metrics")) {
    as_object(*m, "metrics");
    s.metrics.congestion_threshold = number_or(*m, "metrics", "congestion_threshold", s.metrics.congestion_threshold);
    s.metrics.hotspot_threshold = number_or(*m, "metrics", "hotspot_threshold", s.metrics.hotspot_threshold);
  }
  if (const json* m = find(j, "motion")) {
    as_object(*m, "motion");
    if (const json* w = find(*m, "allow_wait")) s.motion.allow_wait = as_bool(*w, "motion.allow_wait");
    if (const json* h = find(*m, "horizon"); h && !h->is_null()) {
      s.motion.horizon = as_int(*h, "motion.horizon");
      if (*s.motion.horizon <= 0) fail("motion.horizon", "must be positive, got " + std::to_string(*s.motion.horizon));
    }
  }
  if (const json* g = find(j, "geo"); g && !g->is_null()) s.geo = parse_geo(*g, "geo");
  return s;
}

json scenario_to_json(const Scenario& s) {
  json j;
  j["schema"] = kScenarioSchema;
  j["name"] = s.name;
  j["grid"] = {{"width", s.grid.width}, {"height", s.grid.height}, {"resolution_m", s.grid.resolution_m}};
  j["altitude_m"] = s.altitude_m;
  j["buildings"] = json::array();
  for (const auto& b : s.buildings) {
    json jb = {{"name", b.name}, {"x0", b.x0}, {"y0", b.y0}, {"x1", b.x1}, {"y1", b.y1}, {"height_m", b.height_m}};
    write_polygon_fields(b, jb);
    j["buildings"].push_back(std::move(jb));
  }
  j["base_stations"] = json::array();
  for (const auto& b : s.base_stations)
    j["base_stations"].push_back(
        {{"name", b.name}, {"x", b.x}, {"y", b.y}, {"height_m", b.height_m}, {"backhaul", b.backhaul}});
  j["links"] = json::array();
  for (const auto& l : s.links)
    j["links"].push_back({{"name", l.name},
                          {"kind", l.kind},
                          {"capacity_gbps", l.capacity_gbps},
                          {"background_gbps", l.background_gbps}});
  j["uavs"] = json::array();
  for (const auto& u : s.uavs)
    j["uavs"].push_back({{"id", u.id},
                         {"start", {u.start.x, u.start.y}},
                         {"goal", {u.goal.x, u.goal.y}},
                         {"rate_mbps", u.rate_mbps},
                         {"departure", u.departure}});
  if (s.uav_generator) {
    const auto& g = *s.uav_generator;
    j["uav_generator"] = {{"count", g.count},
                          {"seed", g.seed},
                          {"start_region", {g.region[0], g.region[1], g.region[2], g.region[3]}},
                          {"goal", {g.goal.x, g.goal.y}},
                          {"rate_mbps", g.rate_mbps}};
    // Written only when set, so that single-goal generators keep their shape.
    if (g.goals.size() > 1) {
      json& goals = j["uav_generator"]["goals"] = json::array();
      for (const auto& p : g.goals) goals.push_back({p.x, p.y});
    }
    if (g.departure_window > 0) j["uav_generator"]["departure_window"] = g.departure_window;
  }
  j["radio"] = {{"p0_dbm", s.radio.p0_dbm},
                {"block_loss_db", s.radio.block_loss_db},
                {"rsrp_target_dbm", s.radio.rsrp_target_dbm},
                {"rsrp_min_dbm", s.radio.rsrp_min_dbm ? json(*s.radio.rsrp_min_dbm) : json(nullptr)}};
  j["cost"] = {{"alpha", s.cost.alpha},
               {"beta", s.cost.beta},
               {"gamma", s.cost.gamma},
               {"theta", s.cost.theta},
               {"k", s.cost.k}};
  // Written only when set, so that files of the paper's model keep their shape.
  if (s.cost.handover_cost != 0) j["cost"]["handover_cost"] = s.cost.handover_cost;
  if (s.cost.count_own_traffic) j["cost"]["count_own_traffic"] = true;
  j["metrics"] = {{"congestion_threshold", s.metrics.congestion_threshold},
                  {"hotspot_threshold", s.metrics.hotspot_threshold}};
  j["motion"] = {{"allow_wait", s.motion.allow_wait}, {"horizon", s.horizon()}};
  if (s.geo) j["geo"] = {{"crs", s.geo->crs}, {"origin", {s.geo->origin_e, s.geo->origin_n}}};
  return j;
}

Scenario load_scenario_file(const std::string& path) {
  const json j = read_json_file(path);
  try {
    return scenario_from_json(j);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace stwo
