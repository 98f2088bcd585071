#include "stwo/model/world.hpp"

#include "stwo/model/los_grid.hpp"
#include "stwo/model/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <unordered_map>

#include "stwo/model/validate.hpp"
#include "stwo/model/geometry.hpp"

namespace stwo {
namespace {

[[noreturn]] void fail(const std::string& what) { throw InputError(what); }

std::string num(double v) { return short_number(v); }

void require_positive(double v, const std::string& field) {
  if (!(v > 0.0) || !std::isfinite(v)) fail(field + " must be a positive number, got " + num(v));
}

void require_finite(double v, const std::string& field) {
  if (!std::isfinite(v)) fail(field + " must be a finite number");
}

// Polygon buildings: finite vertices, at least 3 distinct points per ring.
void validate_polygon(const Building& b, const std::string& f) {
  if (!b.is_polygon() && b.holes.empty()) return;
  if (!b.is_polygon()) fail(f + " (" + b.name + "): holes need a footprint");
  auto check_ring = [&](const std::vector<Point2>& ring, const std::string& what) {
    for (const Point2& p : ring) require_finite(p.x + p.y, f + "." + what + " coordinates");
    if (clean_ring(ring).size() < 3) fail(f + " (" + b.name + ")." + what + " needs at least 3 distinct points");
  };
  check_ring(b.footprint, "footprint");
  for (std::size_t h = 0; h < b.holes.size(); ++h) check_ring(b.holes[h], "holes[" + std::to_string(h) + "]");
}

void validate_static(const Scenario& s) {
  if (s.grid.width <= 0 || s.grid.height <= 0)
    fail("grid: width and height must be positive, got " + std::to_string(s.grid.width) + " x " +
         std::to_string(s.grid.height));
  if (static_cast<long long>(s.grid.width) * s.grid.height > 50'000'000LL)
    fail("grid: " + std::to_string(s.grid.width) + " x " + std::to_string(s.grid.height) +
         " nodes is more than the 50 million supported");
  require_positive(s.grid.resolution_m, "grid.resolution_m");
  require_positive(s.altitude_m, "altitude_m");
  for (std::size_t i = 0; i < s.buildings.size(); ++i) {
    const auto& b = s.buildings[i];
    const std::string f = "buildings[" + std::to_string(i) + "]";
    for (double v : {b.x0, b.y0, b.x1, b.y1}) require_finite(v, f + " corners");
    if (b.x0 > b.x1 || b.y0 > b.y1) fail(f + " (" + b.name + "): needs x0 <= x1 and y0 <= y1");
    if (!(b.height_m >= 0.0)) fail(f + ".height_m must be >= 0, got " + num(b.height_m));
    if (!(b.min_height_m >= 0.0) || !(b.min_height_m <= b.height_m))
      fail(f + " (" + b.name + ").min_height_m must be in [0, height_m], got " + num(b.min_height_m));
    validate_polygon(b, f);
  }
  if (s.base_stations.empty()) fail("base_stations: at least one base station is needed");
  if (s.base_stations.size() > 65535) fail("base_stations: at most 65535 are supported");
  if (s.links.empty()) fail("links: at least one optical link is needed");
  std::set<std::string> names;
  for (std::size_t i = 0; i < s.links.size(); ++i) {
    const auto& l = s.links[i];
    const std::string f = "links[" + std::to_string(i) + "]";
    if (l.name.empty()) fail(f + ".name must not be empty");
    if (!names.insert(l.name).second) fail(f + ".name \"" + l.name + "\" is used twice");
    require_positive(l.capacity_gbps, f + " (" + l.name + ").capacity_gbps");
    if (!(l.background_gbps >= 0.0) || !std::isfinite(l.background_gbps))
      fail(f + " (" + l.name + ").background_gbps must be >= 0, got " + num(l.background_gbps));
  }
  for (std::size_t i = 0; i < s.base_stations.size(); ++i) {
    const auto& b = s.base_stations[i];
    const std::string f = "base_stations[" + std::to_string(i) + "]";
    require_finite(b.x, f + ".x");
    require_finite(b.y, f + ".y");
    require_finite(b.height_m, f + ".height_m");
    if (b.backhaul.empty()) fail(f + " (" + b.name + ").backhaul must list at least one link");
  }
  require_finite(s.radio.p0_dbm, "radio.p0_dbm");
  if (!(s.radio.block_loss_db >= 0.0)) fail("radio.block_loss_db must be >= 0");
  require_finite(s.radio.rsrp_target_dbm, "radio.rsrp_target_dbm");
  if (s.radio.rsrp_min_dbm) require_finite(*s.radio.rsrp_min_dbm, "radio.rsrp_min_dbm");
  const auto& c = s.cost;
  for (auto [v, f] :
       {std::pair{c.alpha, "cost.alpha"}, std::pair{c.beta, "cost.beta"}, std::pair{c.gamma, "cost.gamma"},
        std::pair{c.theta, "cost.theta"}, std::pair{c.k, "cost.k"}, std::pair{c.handover_cost, "cost.handover_cost"}})
    if (!(v >= 0.0) || !std::isfinite(v)) fail(std::string(f) + " must be >= 0, got " + num(v));
  require_finite(s.metrics.congestion_threshold, "metrics.congestion_threshold");
  require_finite(s.metrics.hotspot_threshold, "metrics.hotspot_threshold");
  if (s.horizon() <= 0) fail("motion.horizon must be positive, got " + std::to_string(s.horizon()));
  if (s.horizon() > kMaxSteps)
    fail("motion.horizon must be at most " + std::to_string(kMaxSteps) + ", got " + std::to_string(s.horizon()));
}

}  // namespace

World::World(const Scenario& scenario, int threads)
    : scenario_(scenario),
      width_(scenario.grid.width),
      height_(scenario.grid.height),
      bs_count_(static_cast<int>(scenario.base_stations.size())),
      res_(scenario.grid.resolution_m) {
  for (auto& b : scenario_.buildings) set_bounding_box(b);  // polygons built in code, too
  validate_static(scenario_);
  validate_scenario_input(scenario_);  // ranges, names, backhaul topology
  const int n_nodes = node_count();

  // Backhaul paths as link indices.
  std::unordered_map<std::string, int> link_by_name;
  for (int l = 0; l < link_count(); ++l) link_by_name[scenario_.links[l].name] = l;
  backhaul_.resize(bs_count_);
  for (int b = 0; b < bs_count_; ++b) {
    const auto& bs = scenario_.base_stations[b];
    for (std::size_t k = 0; k < bs.backhaul.size(); ++k) {
      auto it = link_by_name.find(bs.backhaul[k]);
      if (it == link_by_name.end())
        fail("base_stations[" + std::to_string(b) + "] (" + bs.name + ").backhaul[" + std::to_string(k) +
             "]: unknown link \"" + bs.backhaul[k] + "\"");
      backhaul_[b].push_back(it->second);
    }
  }

  // No-fly nodes: footprints of solids spanning the flight altitude (a part
  // starting above it, min_height_m > altitude, is flown under).
  no_fly_.assign(n_nodes, 0);
  for (const auto& b : scenario_.buildings) {
    if (b.height_m < scenario_.altitude_m || b.min_height_m > scenario_.altitude_m) continue;
    const int i0 = std::max(0, static_cast<int>(std::ceil(b.x0 / res_)));
    const int i1 = std::min(width_ - 1, static_cast<int>(std::floor(b.x1 / res_)));
    const int j0 = std::max(0, static_cast<int>(std::ceil(b.y0 / res_)));
    const int j1 = std::min(height_ - 1, static_cast<int>(std::floor(b.y1 / res_)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double x = i * res_, y = j * res_;
        if (point_in_footprint({x, y}, b)) no_fly_[node(i, j)] = 1;
      }
  }

  compute_radio(resolve_threads(threads));

  // Legal moves per node (no corner cutting).
  for (int m = 0; m <= kMoveCount; ++m) {
    move_offset_[m] = kMoveDi[m] + kMoveDj[m] * width_;
    move_length_[m] = (kMoveDi[m] != 0 && kMoveDj[m] != 0) ? res_ * std::sqrt(2.0) : (m == kWait) ? 0.0 : res_;
  }
  move_mask_.assign(n_nodes, 0);
  auto ok = [&](int i, int j) { return i >= 0 && j >= 0 && i < width_ && j < height_ && passable(node(i, j)); };
  for (int n = 0; n < n_nodes; ++n) {
    const int i = node_i(n), j = node_j(n);
    std::uint8_t mask = 0;
    for (int m = 0; m < kMoveCount; ++m) {
      const int di = kMoveDi[m], dj = kMoveDj[m];
      if (!ok(i + di, j + dj)) continue;
      if (di != 0 && dj != 0 && !(ok(i + di, j) && ok(i, j + dj))) continue;
      mask |= static_cast<std::uint8_t>(1u << m);
    }
    move_mask_[n] = mask;
  }
}

// Radio tables: Eq. (3) for every node and BS in range, then each node's
// eligible BSs in serving order. Nodes are split over the threads in
// contiguous slices whose lists are concatenated in node order.
void World::compute_radio(int threads) {
  const int n_nodes = node_count();
  const auto& radio = scenario_.radio;
  const BuildingGrid buildings(scenario_.buildings);
  // Beyond this distance even an unblocked BS is below the floor: no line of
  // sight test is needed there. The exact Eq. (3) comparison still decides
  // every BS inside a hair more than the range.
  double range2 = std::numeric_limits<double>::infinity();
  if (radio.rsrp_min_dbm) {
    const double range = std::pow(10.0, (radio.p0_dbm - *radio.rsrp_min_dbm) / 20.0);
    range2 = std::max(1.0, range) * std::max(1.0, range) * (1.0 + 1e-9);
  }
  struct Slice {
    std::vector<std::uint32_t> count;
    std::vector<std::uint16_t> bs;
    std::vector<double> rsrp;
  };
  std::vector<Slice> slices(static_cast<std::size_t>(threads));
  parallel_slices(n_nodes, threads, [&](long long begin, long long end, int part) {
    Slice& out = slices[static_cast<std::size_t>(part)];
    BuildingGrid::Query los(buildings);
    std::vector<std::pair<double, std::uint16_t>> row;
    for (long long n = begin; n < end; ++n) {
      const Point3 p = node_point(static_cast<int>(n));
      row.clear();
      for (int b = 0; b < bs_count_; ++b) {
        const auto& bs = scenario_.base_stations[b];
        const Point3 q{bs.x, bs.y, bs.height_m};
        const double d2 = (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z);
        if (d2 > range2) continue;
        const double d = std::sqrt(d2);
        if (radio.rsrp_min_dbm && rsrp_dbm(radio.p0_dbm, d, false, radio.block_loss_db) < *radio.rsrp_min_dbm) continue;
        const double r = rsrp_dbm(radio.p0_dbm, d, los.blocked(p, q), radio.block_loss_db);
        if (radio.rsrp_min_dbm && r < *radio.rsrp_min_dbm) continue;
        row.push_back({r, static_cast<std::uint16_t>(b)});
      }
      // RSRP descending, then BS index ascending (docs/MODEL.md's tie rule).
      std::sort(row.begin(), row.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : a.second < b.second;
      });
      out.count.push_back(static_cast<std::uint32_t>(row.size()));
      for (const auto& [r, b] : row) {
        out.bs.push_back(b);
        out.rsrp.push_back(r);
      }
    }
  });
  elig_start_.assign(static_cast<std::size_t>(n_nodes) + 1, 0);
  std::size_t total = 0;
  for (const auto& sl : slices) total += sl.bs.size();
  elig_bs_.reserve(total);
  elig_rsrp_.reserve(total);
  std::size_t n = 0;
  for (auto& sl : slices) {
    for (std::uint32_t c : sl.count) {
      elig_start_[n + 1] = elig_start_[n] + c;
      if (!no_fly_[n]) max_eligible_ = std::max(max_eligible_, static_cast<int>(c));
      ++n;
    }
    elig_bs_.insert(elig_bs_.end(), sl.bs.begin(), sl.bs.end());
    elig_rsrp_.insert(elig_rsrp_.end(), sl.rsrp.begin(), sl.rsrp.end());
    sl = Slice{};
  }
}

double World::rsrp(int n, int bs) const {
  const auto list = eligible(n);
  for (std::size_t k = 0; k < list.size(); ++k)
    if (list[k] == bs) return eligible_rsrp(n, k);
  const auto& b = scenario_.base_stations.at(static_cast<std::size_t>(bs));
  const Point3 p = node_point(n), q{b.x, b.y, b.height_m};
  const double d = std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
  return rsrp_dbm(scenario_.radio.p0_dbm, d, line_of_sight_blocked(p, q, scenario_.buildings),
                  scenario_.radio.block_loss_db);
}

std::size_t World::bytes() const {
  return elig_start_.size() * sizeof(std::uint64_t) + elig_bs_.size() * sizeof(std::uint16_t) +
         elig_rsrp_.size() * sizeof(double) + no_fly_.size() + move_mask_.size();
}

Point3 World::node_point(int n) const { return {node_i(n) * res_, node_j(n) * res_, scenario_.altitude_m}; }

int World::snap(Point2 p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return -1;
  const double fi = std::round(p.x / res_), fj = std::round(p.y / res_);
  if (fi < 0 || fj < 0 || fi >= width_ || fj >= height_) return -1;
  return node(static_cast<int>(fi), static_cast<int>(fj));
}

int World::move_between(int a, int b) const {
  if (a == b) return kWait;
  const int di = node_i(b) - node_i(a), dj = node_j(b) - node_j(a);
  for (int m = 0; m < kMoveCount; ++m)
    if (kMoveDi[m] == di && kMoveDj[m] == dj) return (move_mask(a) & (1u << m)) ? m : -1;
  return -1;
}

std::vector<UavNodes> validate_uavs(const World& world) {
  const auto& uavs = world.scenario().uavs;
  if (uavs.empty()) fail("uavs: the scenario has no UAVs (give \"uavs\" or \"uav_generator\")");
  std::vector<UavNodes> nodes(uavs.size());
  std::set<int> ids;
  for (std::size_t k = 0; k < uavs.size(); ++k) {
    const auto& u = uavs[k];
    const std::string who = "uavs[" + std::to_string(k) + "] (id " + std::to_string(u.id) + ")";
    if (!ids.insert(u.id).second) fail(who + ": id " + std::to_string(u.id) + " is used twice");
    if (!(u.rate_mbps > 0.0) || !std::isfinite(u.rate_mbps))
      fail(who + ".rate_mbps must be a positive number, got " + num(u.rate_mbps));
    if (u.departure < 0 || u.departure > kMaxSteps)
      fail(who + ".departure must be in 0.." + std::to_string(kMaxSteps) + ", got " + std::to_string(u.departure));
    auto check = [&](Point2 p, const char* what) {
      const std::string where = who + "." + what + " (" + num(p.x) + ", " + num(p.y) + ")";
      const int n = world.snap(p);
      if (n < 0) fail(where + " is outside the grid");
      if (world.no_fly(n)) fail(where + " is inside a building taller than the flight altitude");
      if (world.coverage_hole(n)) fail(where + " is in a coverage hole (no BS reaches radio.rsrp_min_dbm there)");
      return n;
    };
    nodes[k].start = check(u.start, "start");
    nodes[k].goal = check(u.goal, "goal");
  }
  return nodes;
}

}  // namespace stwo
