// STWO-NC (`--method nc`): negotiated-congestion re-planning in the spirit of
// PathFinder (McMurchie & Ebeling) on top of the STWO plan.
//
// Round 0 is the STWO plan. Each round r = 1..R picks, under the load at its
// start, the UAVs it re-plans (PlanOptions::nc_replan): by default those with
// a step served by a BS whose backhaul has a link above the congestion
// threshold (U > 1), as in PathFinder's incremental variants, which rip up
// only the nets on overused resources; or every UAV. Each, in planning order,
// is ripped up and re-planned exactly (space-time A*) against every other
// UAV's current traffic under the negotiated step cost into (p, t):
//   alpha*C_dist + min_b [ beta*C_sig(p, b)
//                          + gamma*( C_opt^own(b, t) + pres_r * over(b, t) + hist(b, t) ) ]
// where C_opt^own is Eq. (6) with the UAV's own rate counted in U (so airborne
// time is never free), over(b, t) = max(0, U_max^own(b, t) - 1) the overuse of
// the congestion threshold, pres_r = 0.5 * 1.6^(r-1) the present-congestion
// factor, and hist(b, t) = max over l in P_b of the history of (l, t): after
// each round every cell above the threshold adds 0.5 * (U - 1). The run stops
// early after a round that changes no path and no serving BS, or before one
// that has no UAV to re-plan. The plan kept is the best
// seen, round 0 included, by (PeakLoad, congestion ratio, total cost); a
// UAV's reported cost is its own-traffic STWO cost under the kept plan's final
// load (checkable without the negotiation's state).
//
// Exactness when load falls. The cost-to-go table of heuristic.hpp was built
// for "load only grows"; here it comes from plan()'s cache
// (CostToGoCache::bound_for, same budget, layer cap and threads) and is
// brought up to date before each re-plan (every cell the search can reach,
// from its departure up to the last step whose load changed, whichever
// direction it changed in) to the load of all other UAVs, so it is the
// exact cost to go of the STWO cost under that load, and the negotiated cost is
// at least that cost step by step (own traffic only raises U, C_opt is
// monotone in U, the penalties are >= 0). A consistent bound of a smaller step
// cost is consistent for the larger one: J(p,t) <= c_stwo + J(p',t+1) <= c_nc
// + J(p',t+1). The time prefix M(t) is recomputed from the same load.
#pragma once

#include <vector>

#include "stwo/search/planners.hpp"

namespace stwo {

PlanResult plan_negotiated(const World& world, const PlanOptions& options);

// The negotiated step cost's node part at (node, t) for a UAV of `rate_mbps`
// under `others` (the load of every other UAV) with the given factors and
// history [link][t] (empty: none). Exposed for the tests' brute force.
Serving negotiated_serve(const World& world, const LoadState& others, double rate_mbps, double present_factor,
                         const std::vector<std::vector<double>>& history, int node, int t);

// The same for one eligible BS b (what negotiated_serve minimises over b).
double negotiated_choice_cost(const World& world, const LoadState& others, double rate_mbps, double present_factor,
                              const std::vector<std::vector<double>>& history, int node, int b, int t);

// The own-traffic STWO node part for the UAV's chosen BS `bs` under the final
// load `all` (which includes the UAV): what a result's cost reports.
double own_traffic_cost(const World& world, const LoadState& all, int node, int bs, int t);

}  // namespace stwo
