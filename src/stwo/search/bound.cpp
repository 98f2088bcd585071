// Why the bound is valid. Take any plan P of the scenario's UAVs and any step
// t. A UAV u with departure d_u and fewest steps D_u from start to goal arrives
// at t_arr >= d_u + D_u and carries traffic at every step of [d_u, t_arr], so
// it is airborne at every t in [d_u, d_u + D_u] ("certainly flying"), and then
// t <= T_end lies in the metrics' window. At tau = t - d_u it stands on a node
// p with s_u(p) <= tau (s_u: fewest steps from its start) and g(p) <= horizon
// - tau (g: fewest steps to its goal), and its serving BS is eligible at p.
// So its BS lies in E_u(t), the union of eligible(p) over those nodes (a
// superset of what any plan can use: a relaxation). Let Z_P(t) = max_l U_l(t)
// in P. The fractional assignment "x_{u,b} = 1 for P's BS of u" then keeps
//   background_l + sum_{u, b : l in P_b} rate_u * x_{u,b} <= Z_P(t) * cap_l
// (the other UAVs only add load). Hence Z*(t), the least Z for which some
// fractional assignment of the certainly flying UAVs to their E_u(t) keeps
// every link within Z * cap_l, satisfies Z*(t) <= Z_P(t) <= PeakLoad(P), and
// max_t Z*(t) is a lower bound for every plan. Background alone gives
// max_l background_l / cap_l (t = 0 is always in the window).
//
// Computing Z*(t): when the backhaul paths form a forest (every link has one
// successor, or ends every path it is on; the paper's BS -> AGG -> core is
// one), an assignment is a flow source -> UAV class -> BS -> first link ->
// successor links -> sink with link capacity Z*cap - background, and a flow
// leaving BS b can only follow P_b, so every assignment is a flow of value
// sum(rate): Z*(t) >= the least Z whose max flow carries every rate. For other
// backhaul graphs we keep only each BS's first link, or only its last
// (dropping constraints only lowers the minimum) and take the larger. The
// least Z is found by bisection; the reported Z is the largest Z found
// infeasible (flow short by more than 1e-9 relative), so rounding cannot push
// it above Z*(t). UAVs with equal E_u(t) are merged into one class (their
// rates summed): the same flow problem.
#include "stwo/search/bound.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <sstream>

#include "stwo/search/heuristic.hpp"
#include "stwo/search/planners.hpp"

namespace stwo {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Dinic's max flow on a small graph with double capacities.
class MaxFlow {
 public:
  explicit MaxFlow(int n) : adj_(n), level_(n), next_(n) {}
  int add_edge(int a, int b, double cap) {
    adj_[a].push_back(static_cast<int>(edges_.size()));
    edges_.push_back({b, cap});
    adj_[b].push_back(static_cast<int>(edges_.size()));
    edges_.push_back({a, 0.0});
    return static_cast<int>(edges_.size()) - 2;
  }
  void set_capacity(int e, double cap) { edges_[e].cap = cap; }
  void reset_flow(const std::vector<double>& caps) {
    for (std::size_t e = 0; e < edges_.size(); ++e) edges_[e].cap = caps[e];
  }
  std::vector<double> capacities() const {
    std::vector<double> c(edges_.size());
    for (std::size_t e = 0; e < edges_.size(); ++e) c[e] = edges_[e].cap;
    return c;
  }
  double run(int s, int t) {
    double total = 0;
    while (bfs(s, t)) {
      std::fill(next_.begin(), next_.end(), 0);
      for (double f; (f = dfs(s, t, kInf)) > 0;) total += f;
    }
    return total;
  }

 private:
  struct Edge {
    int to;
    double cap;
  };
  bool bfs(int s, int t) {
    std::fill(level_.begin(), level_.end(), -1);
    std::deque<int> q{s};
    level_[s] = 0;
    while (!q.empty()) {
      const int v = q.front();
      q.pop_front();
      for (int e : adj_[v])
        if (edges_[e].cap > 1e-12 && level_[edges_[e].to] < 0) {
          level_[edges_[e].to] = level_[v] + 1;
          q.push_back(edges_[e].to);
        }
    }
    return level_[t] >= 0;
  }
  double dfs(int v, int t, double f) {
    if (v == t) return f;
    for (auto& i = next_[v]; i < static_cast<int>(adj_[v].size()); ++i) {
      const int e = adj_[v][i];
      Edge& edge = edges_[e];
      if (edge.cap <= 1e-12 || level_[edge.to] != level_[v] + 1) continue;
      const double pushed = dfs(edge.to, t, std::min(f, edge.cap));
      if (pushed > 0) {
        edge.cap -= pushed;
        edges_[e ^ 1].cap += pushed;
        return pushed;
      }
    }
    return 0;
  }
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> adj_;
  std::vector<int> level_, next_;
};

using BsMask = std::vector<std::uint64_t>;

// Fewest steps from `start` to every node (kUnreachable elsewhere), up to `depth`.
std::vector<int> steps_from(const World& world, int start, int depth) {
  std::vector<int> d(world.node_count(), kUnreachable);
  std::deque<int> q{start};
  d[start] = 0;
  while (!q.empty()) {
    const int p = q.front();
    q.pop_front();
    if (d[p] >= depth) continue;
    const std::uint8_t mask = world.move_mask(p);
    for (int m = 0; m < kMoveCount; ++m)
      if ((mask & (1u << m)) && d[world.move_target(p, m)] == kUnreachable) {
        d[world.move_target(p, m)] = d[p] + 1;
        q.push_back(world.move_target(p, m));
      }
  }
  return d;
}

// E_u(tau) for tau = 0..D: BSs eligible at some node p with
// s(p) <= tau <= horizon - g(p), by a difference array per BS.
std::vector<BsMask> eligible_sets(const World& world, int start, const std::vector<int>& to_goal, int horizon) {
  const int depth = to_goal[start];
  const int nb = world.bs_count();
  const std::size_t words = static_cast<std::size_t>(nb + 63) / 64;
  const std::vector<int> s = steps_from(world, start, depth);
  std::vector<int> diff(static_cast<std::size_t>(nb) * (depth + 2), 0);
  for (int p = 0; p < world.node_count(); ++p) {
    if (s[p] > depth || to_goal[p] == kUnreachable) continue;
    const int lo = s[p], hi = std::min(depth, horizon - to_goal[p]);
    if (lo > hi) continue;
    for (int b : world.eligible(p)) {
      ++diff[static_cast<std::size_t>(b) * (depth + 2) + lo];
      --diff[static_cast<std::size_t>(b) * (depth + 2) + hi + 1];
    }
  }
  std::vector<BsMask> out(depth + 1, BsMask(words, 0));
  for (int b = 0; b < nb; ++b) {
    int run = 0;
    for (int tau = 0; tau <= depth; ++tau) {
      run += diff[static_cast<std::size_t>(b) * (depth + 2) + tau];
      if (run > 0) out[tau][b / 64] |= 1ull << (b % 64);
    }
  }
  return out;
}

// Backhaul paths as used by the flow: the real ones when they form a forest,
// else a relaxation (each BS's first or last link only).
struct Backhaul {
  std::vector<std::vector<int>> paths;  // per BS
  std::vector<int> successor;           // per link: next link, -1 terminal
};

bool as_forest(const World& world, const std::vector<std::vector<int>>& paths, Backhaul& out) {
  constexpr int kUnset = -2;
  out.paths = paths;
  out.successor.assign(world.link_count(), kUnset);
  for (const auto& path : paths)
    for (std::size_t i = 0; i < path.size(); ++i) {
      const int next = i + 1 < path.size() ? path[i + 1] : -1;
      int& succ = out.successor[path[i]];
      if (succ != kUnset && succ != next) return false;
      succ = next;
    }
  return true;
}

struct Slice {
  std::map<BsMask, double> classes;  // E_u(t) -> summed rate, Mbps
  double total_mbps = 0;
  int uavs = 0;
};

// The least Z (to bisection precision, from below) for which the slice's
// flow carries every rate.
double slice_bound(const World& world, const Backhaul& bh, const Slice& slice, double floor_z) {
  const int nb = world.bs_count(), nl = world.link_count();
  const int nc = static_cast<int>(slice.classes.size());
  // Nodes: source, classes, BSs, link in, link out, sink.
  const int src = 0, cls0 = 1, bs0 = cls0 + nc, in0 = bs0 + nb, out0 = in0 + nl, sink = out0 + nl;
  MaxFlow flow(sink + 1);
  int c = 0;
  for (const auto& [mask, rate] : slice.classes) {
    flow.add_edge(src, cls0 + c, rate);
    for (int b = 0; b < nb; ++b)
      if (mask[b / 64] >> (b % 64) & 1) flow.add_edge(cls0 + c, bs0 + b, kInf);
    ++c;
  }
  for (int b = 0; b < nb; ++b) {
    if (bh.paths[b].empty())
      flow.add_edge(bs0 + b, sink, kInf);
    else
      flow.add_edge(bs0 + b, in0 + bh.paths[b].front(), kInf);
  }
  const auto& links = world.scenario().links;
  std::vector<int> link_edge(nl);
  for (int l = 0; l < nl; ++l) {
    link_edge[l] = flow.add_edge(in0 + l, out0 + l, 0.0);
    flow.add_edge(out0 + l, bh.successor[l] >= 0 ? in0 + bh.successor[l] : sink, kInf);
  }
  std::vector<double> caps = flow.capacities();
  auto feasible = [&](double z) {
    for (int l = 0; l < nl; ++l)
      caps[link_edge[l]] = std::max(0.0, z * links[l].capacity_gbps * 1000.0 - links[l].background_gbps * 1000.0);
    flow.reset_flow(caps);
    return flow.run(src, sink) >= slice.total_mbps * (1 - 1e-9);
  };
  double lo = floor_z, hi = floor_z;
  for (const auto& l : links)
    hi = std::max(hi, (l.background_gbps * 1000.0 + slice.total_mbps) / (l.capacity_gbps * 1000.0));
  if (feasible(lo)) return lo;
  for (int it = 0; it < 60 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (feasible(mid) ? hi : lo) = mid;
  }
  return lo;  // infeasible, so below Z*(t)
}

}  // namespace

PeakLoadBound peak_load_lower_bound(const World& world) {
  check_plannable(world);
  const auto nodes = validate_uavs(world);
  const Scenario& s = world.scenario();
  const int horizon = s.horizon();
  PeakLoadBound out;

  double background = 0;
  for (const auto& l : s.links) background = std::max(background, l.background_gbps / l.capacity_gbps);

  std::vector<std::vector<int>> paths(world.bs_count());
  for (int b = 0; b < world.bs_count(); ++b) paths[b] = world.backhaul(b);
  std::vector<Backhaul> models(1);
  out.tree_backhaul = as_forest(world, paths, models[0]);
  if (!out.tree_backhaul) {
    models.assign(2, {});
    std::vector<std::vector<int>> first(paths.size()), last(paths.size());
    for (std::size_t b = 0; b < paths.size(); ++b)
      if (!paths[b].empty()) first[b] = {paths[b].front()}, last[b] = {paths[b].back()};
    as_forest(world, first, models[0]);
    as_forest(world, last, models[1]);
  }

  // Per UAV: E_u(tau) for its certainly flying steps.
  std::map<int, std::vector<int>> to_goal;
  const std::vector<double> zero(world.node_count(), 0.0);
  int last_step = 0;
  std::vector<std::vector<BsMask>> sets(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    auto it = to_goal.find(nodes[k].goal);
    if (it == to_goal.end())
      it = to_goal.emplace(nodes[k].goal, static_cost_to_go(world, nodes[k].goal, zero, 0.0).steps).first;
    sets[k] = eligible_sets(world, nodes[k].start, it->second, horizon);
    last_step = std::max(last_step, s.uavs[k].departure + static_cast<int>(sets[k].size()) - 1);
  }
  std::vector<Slice> slices(last_step + 1);
  for (std::size_t k = 0; k < nodes.size(); ++k)
    for (std::size_t tau = 0; tau < sets[k].size(); ++tau) {
      Slice& slice = slices[s.uavs[k].departure + tau];
      slice.classes[sets[k][tau]] += s.uavs[k].rate_mbps;
      slice.total_mbps += s.uavs[k].rate_mbps;
      ++slice.uavs;
    }

  // Steps by total rate, largest first, so the cheap upper estimate of a
  // slice (all of its rate on its worst link) prunes most of them.
  std::vector<int> order(slices.size());
  for (std::size_t t = 0; t < order.size(); ++t) order[t] = static_cast<int>(t);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return slices[a].total_mbps > slices[b].total_mbps; });
  out.peak_load_lower_bound = background;
  for (int t : order) {
    const Slice& slice = slices[t];
    if (slice.uavs == 0) continue;
    double upper = 0;
    for (const auto& l : s.links)
      upper = std::max(upper, (l.background_gbps * 1000.0 + slice.total_mbps) / (l.capacity_gbps * 1000.0));
    if (upper <= out.peak_load_lower_bound) continue;
    double z = 0;
    for (const auto& model : models) z = std::max(z, slice_bound(world, model, slice, background));
    if (z > out.peak_load_lower_bound) {
      out.peak_load_lower_bound = z;
      out.at_step = t;
      out.uavs_flying = slice.uavs;
    }
  }
  std::ostringstream how;
  how << "time-slice flow relaxation: at step " << out.at_step << ", " << out.uavs_flying
      << " UAVs are certainly airborne (departure <= t <= departure + fewest steps to goal); "
         "each must be served by a BS eligible where it can be, and the least Z with a "
         "fractional assignment keeping every link <= Z * capacity (background included) is Z"
      << (out.tree_backhaul ? "" : " (backhaul paths are not a forest: relaxed to each BS's first or last link)");
  out.how = how.str();
  return out;
}

}  // namespace stwo
