#include "stwo/search/memory_estimate.hpp"

#include "stwo/search/coarse_cache.hpp"
#include "stwo/search/planners.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

namespace stwo {
namespace {

constexpr double kDouble = 8, kInt = 4, kU16 = 2, kByte = 1;

// Steps of one UAV's plan: its Chebyshev distance in steps, with half again
// for detours, capped by the horizon (load-aware plans detour most).
double plan_steps(Point2 from, Point2 to, double res, double horizon) {
  const double cheb = std::max(std::fabs(to.x - from.x), std::fabs(to.y - from.y)) / res;
  return std::min(horizon, std::ceil(1.5 * cheb)) + 1;
}

}  // namespace

double MemoryEstimate::total_bytes() const {
  double t = 0;
  for (const auto& term : terms) t += term.bytes;
  return t;
}

std::string human_bytes(double bytes) {
  std::ostringstream s;
  const double kb = 1024, mb = kb * 1024, gb = mb * 1024, tb = gb * 1024;
  s << std::fixed << std::setprecision(1);
  if (bytes >= tb)
    s << bytes / tb << " TB";
  else if (bytes >= gb)
    s << bytes / gb << " GB";
  else if (bytes >= mb)
    s << bytes / mb << " MB";
  else
    s << std::setprecision(0) << std::ceil(bytes / kb) << " kB";
  return s.str();
}

std::string MemoryEstimate::describe() const {
  std::vector<MemoryTerm> sorted = terms;
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.bytes > b.bytes; });
  std::string out = human_bytes(total_bytes()) + " (";
  int shown = 0;
  for (const auto& t : sorted) {
    if (t.bytes < 1024 * 1024 && shown > 0) break;  // the small ones say nothing
    out += (shown++ ? ", " : "") + t.name + " " + human_bytes(t.bytes);
  }
  return out + ")";
}

MemoryEstimate estimate_memory(const Scenario& s, const Workload& w) {
  const double nodes = static_cast<double>(s.grid.width) * s.grid.height;
  const double cells = (static_cast<double>(s.grid.width) + 2) * (static_cast<double>(s.grid.height) + 2);
  const double bss = static_cast<double>(s.base_stations.size());
  const double links = static_cast<double>(s.links.size());
  // Not s.horizon(): this runs before the World checks the grid, and
  // 2 * (width + height) can overflow an int there.
  const double horizon =
      s.motion.horizon ? *s.motion.horizon : 2.0 * (static_cast<double>(s.grid.width) + s.grid.height);
  const double res = s.grid.resolution_m > 0 ? s.grid.resolution_m : 1.0;

  // UAVs: the list, or what the generator will draw (resolve_uavs).
  const bool generated = s.uavs.empty() && s.uav_generator;
  const double uavs = generated ? s.uav_generator->count : static_cast<double>(s.uavs.size());
  int latest_departure = 0;
  double total_steps = 0, max_steps = 0;
  std::set<std::pair<double, double>> goals;
  if (generated) {
    const auto& g = *s.uav_generator;
    double far = 0;
    for (const Point2& goal : g.goals.empty() ? std::vector<Point2>{g.goal} : g.goals) {
      for (double x : {g.region[0], g.region[2]})
        for (double y : {g.region[1], g.region[3]}) far = std::max(far, plan_steps({x, y}, goal, res, horizon));
      goals.insert({goal.x, goal.y});
    }
    max_steps = far;
    total_steps = uavs * far;
    latest_departure = g.departure_window;
  } else {
    for (const auto& u : s.uavs) {
      const double steps = plan_steps(u.start, u.goal, res, horizon);
      total_steps += steps;
      max_steps = std::max(max_steps, steps);
      latest_departure = std::max(latest_departure, u.departure);
      if (goals.size() < 1'000'000) goals.insert({u.goal.x, u.goal.y});
    }
  }
  const double distinct_goals = std::max<double>(1, static_cast<double>(goals.size()));
  const double time_steps = static_cast<double>(latest_departure) + horizon + 1;  // time_steps_needed()
  const double jobs = std::max(1, w.parallel_jobs);

  MemoryEstimate e;
  auto add = [&](const std::string& name, double bytes) { e.terms.push_back({name, bytes}); };

  // The scenario, held twice (the loaded copy and World::scenario_).
  double names = 0;
  for (const auto& b : s.base_stations) names += b.name.size() + 32.0 * b.backhaul.size();
  for (const auto& l : s.links) names += l.name.size() + l.kind.size();
  add("scenario", 2 * (uavs * sizeof(UavSpec) + s.buildings.size() * (sizeof(Building) + 16.0) +
                       bss * sizeof(BaseStation) + links * sizeof(Link) + names));
  // World: no_fly_, move_mask_ (1 byte), eligible_count_ (uint16) per node.
  add("grid", jobs * nodes * (kByte + kByte + kU16));
  // World: rsrp_ (double) and order_ (uint16) per node and BS.
  add("radio tables", jobs * nodes * bss * (kDouble + kU16));
  // LoadState: load_ [link][t], umax_ and copt_ [t][BS], min_copt_ [t];
  // planners: the time prefix sums and their per-step input.
  add("load arrays", jobs * time_steps * (links * kDouble + 2 * bss * kDouble + 3 * kDouble));

  if (w.searches) {
    // StaticCostToGo (cost double + steps int) kept per distinct goal; the
    // node cost input (double) and the lazy Dijkstra heap (about 3 pushes of
    // 16 bytes per node) while one is built.
    add("static cost to go", jobs * nodes * (std::min(distinct_goals, 1e6) * (kDouble + kInt) + kDouble + 48));
    // StateTable: a dense pointer per 256-state page over (horizon+1) x nodes,
    // the pages a search touches (16-byte entries; up to 9 new states per
    // expansion, each possibly on its own page), and the open list (24-byte
    // items). Expansions per plan step: about 1 with an exact heuristic (the
    // load-blind methods, or the tables), about 2100 without (README).
    const double states = (horizon + 1) * nodes;
    const double pointer_array = (std::floor(states / 256) + 1) * kDouble;
    const bool exact_h = !w.load_aware || w.use_tables;
    const double expansions = max_steps * (exact_h ? 4 : 2100);
    const double touched = std::min(states * 16, expansions * 9 * 4096);
    add("search arrays", jobs * (pointer_array + touched + expansions * 9 * 24));
    if (w.load_aware && w.use_tables) {
      // CostToGoTable, at most 8 (one per distinct goal): diag_blocked_
      // [cell], flat_ [cell], cell_of_ [node], and its own background
      // Dijkstra; the shared SlotTerms (term double + BS uint16 per slot and
      // cell, at most BS slots) once. The layers [t][cell] grow to at most
      // --table-memory-mb together (planners.cpp cuts them there), plus one
      // 8 MiB chunk per table.
      const double tables = std::min(8.0, distinct_goals);
      const double fixed = tables * (cells * (kDouble + 1) + nodes * (kInt + kDouble + 60) + 8.0 * 1024 * 1024) +
                           bss * cells * (kDouble + 2);
      const double layers = std::min(w.table_memory_mb * 1024 * 1024, tables * time_steps * cells * kDouble);
      add("cost-to-go tables", jobs * (fixed + layers));
      // RegionTable (region_table.hpp), one at a time: compact index, S and
      // a heap per node, and at most 12-byte states for a 24th of a full
      // table's cell-layers, 4e7 (planners.cpp's caps) or the table budget.
      const double region_states = std::min({4e7, cells * time_steps / 24, w.table_memory_mb * 1024 * 1024 / 12}) * 12;
      add("region table", jobs * (nodes * (kInt + kDouble + 16) + region_states));
    }
  }
  // Plans: nodes and serving BS (int each) per step, per result kept; the
  // result file as a JSON tree (about 110 bytes per step: [i, j], BS, RSRP)
  // and its text (about 30), link loads (vector, tree, text) per link and step.
  const double plans = total_steps * 2 * kInt * std::max(1, w.results_kept);
  const double file = w.writes_result ? total_steps * 140 + links * time_steps * 44 : 0;
  add("plans and result file", plans + file);
  return e;
}

double default_memory_limit_mb() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 4096;  // unknown: a modest machine
  return 0.75 * static_cast<double>(pages) * static_cast<double>(page) / (1024.0 * 1024.0);
}

void require_memory(const MemoryEstimate& estimate, double limit_mb) {
  if (estimate.total_bytes() <= limit_mb * 1024 * 1024) return;
  std::ostringstream limit;
  limit << (limit_mb >= 100 ? std::round(limit_mb) : limit_mb);
  throw InputError("needs about " + estimate.describe() + ", more than --memory-mb " + limit.str() +
                   " allows; raise --memory-mb, or shrink the grid, horizon, BS or UAV count");
}

EngineMemory engine_memory_bytes(const World& world, Method method, const PlanOptions& options) {
  EngineMemory m;
  m.world = static_cast<double>(world.bytes());
  const int steps = time_steps_needed(world);
  // Load per link and step, U_max and C_opt per BS and step, min C_opt per step.
  m.load = 8.0 * steps * (static_cast<double>(world.link_count()) + 2.0 * world.bs_count() + 1.0);
  std::set<int> goals;
  for (const auto& u : world.scenario().uavs) {
    const int g = world.snap(u.goal);
    if (g >= 0) goals.insert(g);
  }
  if (method_info(method).reads_load && options.use_tables) {
    m.table_goals = static_cast<int>(std::min<std::size_t>(goals.size(), 8));
    const int slots = world.max_eligible();  // SlotTerms, shared by the tables
    const double tables = m.table_goals * (CostToGoTable::bytes_for(world, steps - 1, options.suboptimality > 0) +
                                           CostToGoTable::fixed_bytes_for(world)) +
                          CostToGoTable::bytes_for(world, slots) * 10.0 / 8.0;
    // Or the coarse option's tables (coarse_cache.hpp), where it serves
    // (NC re-plans on exact tables after its first round).
    if (coarse_serves(world, options) && method != Method::Nc)
      m.tables = CoarseCache::bytes_for(world, options.coarse_block, static_cast<int>(goals.size()), steps);
    else
      m.tables = tables;
  }
  if (world.scenario().cost.handover_cost > 0) {
    // Stay bounds (stay_bound.hpp): per goal, a double per node for each BS.
    m.tables += 8.0 * static_cast<double>(goals.size()) * world.bs_count() * world.node_count();
  }
  return m;
}

void require_engine_memory(const World& world, Method method, const PlanOptions& options) {
  if (!(options.memory_budget_mb > 0)) return;
  const EngineMemory need = engine_memory_bytes(world, method, options);
  const double mb = 1024.0 * 1024.0;
  if (need.total() > options.memory_budget_mb * mb) {
    std::ostringstream msg;
    msg.setf(std::ios::fixed);
    msg.precision(1);
    msg << method_name(method) << " needs about " << need.total() / (1024.0 * mb) << " GB (world "
        << need.world / (1024.0 * mb) << " GB, tables of " << need.table_goals << " goals "
        << need.tables / (1024.0 * mb) << " GB), more than --memory-mb " << options.memory_budget_mb
        << "; raise --memory-mb, or use --no-tables (exact, slower)";
    throw InputError(msg.str());
  }
}

}  // namespace stwo
