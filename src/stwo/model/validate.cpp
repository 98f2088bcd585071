#include "stwo/model/validate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

namespace stwo {
namespace {

[[noreturn]] void fail(const std::string& what) { throw InputError(what); }

std::string num(double v) { return short_number(v); }

// The table README.md shows; the names match the patterns of the fields below.
const std::vector<InputRange> kRanges = {
    {"grid_side", "grid.width, grid.height", 1, 1e6, "nodes", "and at most 50 million nodes in all"},
    {"resolution", "grid.resolution_m", 0.01, 1e4, "m", "node spacing from 1 cm to 10 km"},
    {"altitude", "altitude_m", 0.01, 1e5, "m", "flight level above ground"},
    {"coordinate", "x, y, x0..y1, start, goal, start_region", -1e7, 1e7, "m",
     "10 000 km either way: grid indices and distances stay far inside int and double"},
    {"height", "buildings[].height_m, base_stations[].height_m", 0, 1e5, "m", "above ground, below 100 km"},
    {"capacity", "links[].capacity_gbps", 1e-3, 1e6, "Gbps", "1 Mbps to 1 Pbps: load ratios stay printable"},
    {"background", "links[].background_gbps", 0, 1e6, "Gbps", "at most 1 Pbps"},
    {"rate", "uavs[].rate_mbps, uav_generator.rate_mbps", 1e-3, 1e6, "Mbps", "1 kbps to 1 Tbps per UAV"},
    {"p0", "radio.p0_dbm", -300, 300, "dBm", "RSRP at 1 m; keeps every RSRP finite"},
    {"block_loss", "radio.block_loss_db", 0, 1000, "dB", "a loss, so not negative"},
    {"rsrp_level", "radio.rsrp_target_dbm, radio.rsrp_min_dbm", -500, 500, "dBm", "comparable with RSRP values"},
    {"weight", "cost.alpha, cost.beta, cost.gamma, cost.k, cost.handover_cost", 0, 1e18, "",
     "18 orders of magnitude between terms; path costs stay far below overflow"},
    {"theta", "cost.theta", 0, 1000, "", "a utilisation threshold"},
    {"threshold", "metrics.congestion_threshold, metrics.hotspot_threshold", 0, 1000, "", "utilisation thresholds"},
};

const InputRange& range_of(const std::string& key) {
  for (const auto& r : kRanges)
    if (key == r.key) return r;
  fail("internal: no range for " + key);
}

// `key` picks the row of kRanges; `field` is what the message names.
void check_range(double v, const std::string& field, const std::string& key) {
  const InputRange& r = range_of(key);
  const std::string unit = *r.unit ? std::string(" ") + r.unit : std::string();
  if (!std::isfinite(v)) fail(field + " must be a finite number");
  const std::string positive = r.min > 0 && v <= 0 ? "a positive number " : "";
  if (v < r.min || v > r.max)
    fail(field + " must be " + positive + "in [" + num(r.min) + ", " + num(r.max) + "]" + unit + " (" + r.why +
         "), got " + num(v));
}

void check_point(Point2 p, const std::string& field) {
  check_range(p.x, field + "[0]", "coordinate");
  check_range(p.y, field + "[1]", "coordinate");
}

std::string bs_who(const Scenario& s, std::size_t b) {
  const auto& name = s.base_stations[b].name;
  return "base_stations[" + std::to_string(b) + "]" + (name.empty() ? "" : " (" + name + ")");
}

void check_numbers(const Scenario& s) {
  check_range(s.grid.width, "grid.width", "grid_side");
  check_range(s.grid.height, "grid.height", "grid_side");
  check_range(s.grid.resolution_m, "grid.resolution_m", "resolution");
  check_range(s.altitude_m, "altitude_m", "altitude");
  for (std::size_t i = 0; i < s.buildings.size(); ++i) {
    const auto& b = s.buildings[i];
    const std::string f = "buildings[" + std::to_string(i) + "]" + (b.name.empty() ? "" : " (" + b.name + ")");
    check_range(b.x0, f + ".x0", "coordinate");
    check_range(b.y0, f + ".y0", "coordinate");
    check_range(b.x1, f + ".x1", "coordinate");
    check_range(b.y1, f + ".y1", "coordinate");
    check_range(b.height_m, f + ".height_m", "height");
  }
  for (std::size_t i = 0; i < s.base_stations.size(); ++i) {
    const auto& b = s.base_stations[i];
    check_range(b.x, bs_who(s, i) + ".x", "coordinate");
    check_range(b.y, bs_who(s, i) + ".y", "coordinate");
    check_range(b.height_m, bs_who(s, i) + ".height_m", "height");
  }
  for (std::size_t i = 0; i < s.links.size(); ++i) {
    const std::string f = "links[" + std::to_string(i) + "] (" + s.links[i].name + ")";
    check_range(s.links[i].capacity_gbps, f + ".capacity_gbps", "capacity");
    check_range(s.links[i].background_gbps, f + ".background_gbps", "background");
  }
  for (std::size_t k = 0; k < s.uavs.size(); ++k) {
    const auto& u = s.uavs[k];
    const std::string who = "uavs[" + std::to_string(k) + "] (id " + std::to_string(u.id) + ")";
    check_point(u.start, who + ".start");
    check_point(u.goal, who + ".goal");
    check_range(u.rate_mbps, who + ".rate_mbps", "rate");
  }
  if (s.uav_generator) {
    const auto& g = *s.uav_generator;
    for (int i = 0; i < 4; ++i)
      check_range(g.region[i], "uav_generator.start_region[" + std::to_string(i) + "]", "coordinate");
    check_point(g.goal, "uav_generator.goal");
    check_range(g.rate_mbps, "uav_generator.rate_mbps", "rate");
  }
  check_range(s.radio.p0_dbm, "radio.p0_dbm", "p0");
  check_range(s.radio.block_loss_db, "radio.block_loss_db", "block_loss");
  check_range(s.radio.rsrp_target_dbm, "radio.rsrp_target_dbm", "rsrp_level");
  if (s.radio.rsrp_min_dbm) check_range(*s.radio.rsrp_min_dbm, "radio.rsrp_min_dbm", "rsrp_level");
  check_range(s.cost.alpha, "cost.alpha", "weight");
  check_range(s.cost.beta, "cost.beta", "weight");
  check_range(s.cost.gamma, "cost.gamma", "weight");
  check_range(s.cost.k, "cost.k", "weight");
  check_range(s.cost.handover_cost, "cost.handover_cost", "weight");
  check_range(s.cost.theta, "cost.theta", "theta");
  check_range(s.metrics.congestion_threshold, "metrics.congestion_threshold", "threshold");
  check_range(s.metrics.hotspot_threshold, "metrics.hotspot_threshold", "threshold");
}

// Names that files refer to must say one thing: a repeated BS or building
// name makes `check` messages and exports ambiguous, a repeated link name
// would make backhaul paths ambiguous. Unnamed BSs and buildings are allowed.
template <class Items, class Who>
void check_unique_names(const Items& items, const std::string& list, Who who) {
  std::unordered_map<std::string, std::size_t> first;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string& name = items[i].name;
    if (name.empty()) continue;
    auto [it, fresh] = first.emplace(name, i);
    if (!fresh)
      fail(who(i) + ".name \"" + name + "\" is used twice (also " + list + "[" + std::to_string(it->second) + "])");
  }
}

bool custom_kind(const std::string& kind) { return kind.empty() || kind.rfind("x-", 0) == 0; }

void check_kinds(const Scenario& s) {
  std::vector<std::string> known(std::begin(kLinkKinds), std::end(kLinkKinds));
  for (std::size_t i = 0; i < s.links.size(); ++i) {
    const auto& kind = s.links[i].kind;
    if (custom_kind(kind) || std::find(known.begin(), known.end(), kind) != known.end()) continue;
    const std::string near = nearest_name(kind, known);
    fail("links[" + std::to_string(i) + "] (" + s.links[i].name + ").kind \"" + kind +
         "\" is not a known kind (bs_agg, agg_agg, agg_core, bs_core, or \"x-NAME\" for a custom one" +
         (near.empty() ? "" : "; did you mean " + near + "?") + ")");
  }
}

// The paper's path P_b is BS -> AGG -> Core. With kinds given, a path is
//   bs_core            (a BS wired straight to the core), or
//   bs_agg agg_agg* agg_core,
// and links of custom kinds may stand anywhere in between. A path of custom
// links only cannot be checked beyond "known and not repeated".
void check_path_shape(const Scenario& s, std::size_t b, const std::vector<int>& path) {
  const auto kind = [&](std::size_t k) -> const std::string& { return s.links[path[k]].kind; };
  const auto at = [&](std::size_t k) {
    return bs_who(s, b) + ".backhaul[" + std::to_string(k) + "]: link \"" + s.links[path[k]].name + "\" (" + kind(k) +
           ")";
  };
  bool all_standard = true;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const std::string& kd = kind(k);
    all_standard = all_standard && !custom_kind(kd);
    const bool leaves_bs = kd == "bs_agg" || kd == "bs_core";
    const bool reaches_core = kd == "agg_core" || kd == "bs_core";
    if (k == 0 && (kd == "agg_agg" || kd == "agg_core"))
      fail(at(k) + " starts at an aggregation node, but a path starts at its BS (is the path reversed?)");
    if (leaves_bs && k != 0) fail(at(k) + " leaves a BS, so it can only be the first link of a path");
    if (reaches_core && k + 1 != path.size())
      fail(at(k) + " reaches the core, so it must be the last link of the path");
  }
  const std::string& last = kind(path.size() - 1);
  if (all_standard && last != "agg_core" && last != "bs_core")
    fail(at(path.size() - 1) + " ends the path short of the core: the last link must be agg_core (or bs_core)");
}

// An access link (bs_agg, bs_core) is the fibre of one site: the BSs that
// list it must stand at the same place (sectors of one mast), or the path
// uses another BS's link.
void check_access_ownership(const Scenario& s, const std::vector<std::vector<int>>& paths) {
  constexpr double kSiteRadiusM = 1.0;
  std::unordered_map<int, std::size_t> owner;  // link -> first BS using it as its access link
  for (std::size_t b = 0; b < paths.size(); ++b) {
    const int l = paths[b].front();
    const std::string& kd = s.links[l].kind;
    if (kd != "bs_agg" && kd != "bs_core") continue;
    auto [it, fresh] = owner.emplace(l, b);
    if (fresh) continue;
    const auto& a = s.base_stations[it->second];
    const auto& me = s.base_stations[b];
    if (std::hypot(a.x - me.x, a.y - me.y) <= kSiteRadiusM) continue;
    fail(bs_who(s, b) + ".backhaul[0]: link \"" + s.links[l].name + "\" is the access link of " +
         bs_who(s, it->second) + " at (" + num(a.x) + ", " + num(a.y) + "); an access link (" + kd +
         ") serves one site, and this BS stands at (" + num(me.x) + ", " + num(me.y) + ")");
  }
}

void check_topology(const Scenario& s) {
  std::unordered_map<std::string, int> link_by_name;
  std::vector<std::string> names;
  for (std::size_t l = 0; l < s.links.size(); ++l) {
    link_by_name.emplace(s.links[l].name, static_cast<int>(l));
    names.push_back(s.links[l].name);
  }
  std::vector<std::vector<int>> paths(s.base_stations.size());
  for (std::size_t b = 0; b < s.base_stations.size(); ++b) {
    const auto& backhaul = s.base_stations[b].backhaul;
    if (backhaul.empty()) fail(bs_who(s, b) + ".backhaul must list at least one link");
    for (std::size_t k = 0; k < backhaul.size(); ++k) {
      const std::string field = bs_who(s, b) + ".backhaul[" + std::to_string(k) + "]";
      auto it = link_by_name.find(backhaul[k]);
      if (it == link_by_name.end()) {
        const std::string near = nearest_name(backhaul[k], names);
        fail(field + ": unknown link \"" + backhaul[k] + "\"" + (near.empty() ? "" : " (did you mean " + near + "?)"));
      }
      const auto seen = std::find(paths[b].begin(), paths[b].end(), it->second);
      if (seen != paths[b].end())
        fail(field + ": link \"" + backhaul[k] + "\" is already backhaul[" + std::to_string(seen - paths[b].begin()) +
             "]; a path uses a link once (its load would count twice)");
      paths[b].push_back(it->second);
    }
    check_path_shape(s, b, paths[b]);
  }
  check_access_ownership(s, paths);
}

}  // namespace

std::string short_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

const std::vector<InputRange>& input_ranges() { return kRanges; }

void validate_scenario_input(const Scenario& s) {
  check_numbers(s);
  check_unique_names(s.base_stations, "base_stations", [&](std::size_t i) { return bs_who(s, i); });
  check_unique_names(s.buildings, "buildings", [](std::size_t i) { return "buildings[" + std::to_string(i) + "]"; });
  check_unique_names(s.links, "links", [](std::size_t i) { return "links[" + std::to_string(i) + "]"; });
  check_kinds(s);
  check_topology(s);
}

int name_distance(const std::string& a, const std::string& b) {
  if (a == b) return 0;
  const std::string& shorter = a.size() < b.size() ? a : b;
  const std::string& longer = a.size() < b.size() ? b : a;
  if (shorter.size() >= 3 && longer.compare(0, shorter.size(), shorter) == 0) return 1;
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

namespace {
bool is_subsequence(const std::string& small, const std::string& big) {
  std::size_t i = 0;
  for (char c : big)
    if (i < small.size() && small[i] == c) ++i;
  return i == small.size();
}
}  // namespace

std::string nearest_name(const std::string& name, const std::vector<std::string>& known) {
  std::string best;
  int best_d = 0, best_score = 0;
  for (const auto& k : known) {
    const int d = name_distance(name, k);
    // Ties go to a name that holds the typed one in order ("rsrp_tar_dbm" in
    // "rsrp_target_dbm", not "rsrp_level").
    const int score = 2 * d - (is_subsequence(name, k) || is_subsequence(k, name) ? 1 : 0);
    if (best.empty() || score < best_score) best = k, best_d = d, best_score = score;
  }
  const int allowed = std::max(2, static_cast<int>(name.size()) / 3);
  return !best.empty() && best_d <= allowed ? best : std::string();
}

}  // namespace stwo
