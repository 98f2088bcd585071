// Shared by the libFuzzer harnesses: size limits that keep one input cheap,
// and the plan -> result file -> re-evaluation round trip whose failure is a
// bug (abort) rather than a refusal.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "stwo/eval/evaluate.hpp"
#include "stwo/model/metrics.hpp"
#include "stwo/io/result_io.hpp"
#include "stwo/model/world.hpp"
#include "stwo/search/planners.hpp"

namespace stwo::fuzz {

[[noreturn]] inline void violated(const std::string& what) {
  std::fprintf(stderr, "fuzz invariant violated: %s\n", what.c_str());
  std::abort();
}

// Inputs beyond these are parsed but not compiled or planned: the fuzzer
// looks for wrong answers and crashes, not for slow inputs.
inline bool cheap_to_build(const Scenario& s) {
  return s.grid.width > 0 && s.grid.height > 0 && s.grid.width <= 48 && s.grid.height <= 48 &&
         s.base_stations.size() <= 8 && s.links.size() <= 16 && s.buildings.size() <= 16;
}
inline bool cheap_to_plan(const World& w) {
  const Scenario& s = w.scenario();
  return s.uavs.size() <= 6 && s.motion.horizon <= 4 * (s.grid.width + s.grid.height);
}

inline bool close(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b));
}

// What `stwo check` re-derives from a result file: legal paths and serving
// BSs (evaluate_plans), each UAV's cost and length, the metrics. Returns the
// first disagreement, empty when the result checks out.
inline std::string recheck(const LoadedResult& r) {
  const World world(r.scenario);
  const Evaluation ev = evaluate_plans(world, r.method, r.uavs);
  if (!ev.problems.empty()) return ev.problems.front();
  for (std::size_t k = 0; k < r.uavs.size(); ++k) {
    if (!close(ev.costs[k], r.uavs[k].cost)) return "uavs[" + std::to_string(k) + "]: cost differs";
    if (!close(ev.lengths_m[k], r.uavs[k].length_m)) return "uavs[" + std::to_string(k) + "]: length differs";
  }
  const nlohmann::json recomputed = metrics_to_json(ev.metrics);
  for (const auto& [key, value] : recomputed.items()) {
    const nlohmann::json& got = r.reported_metrics.contains(key) ? r.reported_metrics[key] : nlohmann::json();
    const bool same =
        got == value || (value.is_number() && got.is_number() && close(got.get<double>(), value.get<double>()));
    if (!same) return "metrics." + key + ": reported " + got.dump() + ", recomputed " + value.dump();
  }
  return "";
}

// An accepted scenario's plan must be accepted by check: plan, write the
// result file, read it back and re-evaluate it.
inline void plan_and_check(const World& world, Method method) {
  const PlanResult plan_result = plan(world, method);
  const Metrics m = compute_metrics(world, plan_result.uavs);
  const std::string text = result_to_json(world, plan_result, m, false).dump();
  LoadedResult back;
  try {
    back = result_from_json(nlohmann::json::parse(text));
  } catch (const std::exception& e) {
    violated(method_name(method) + ": its own result file is refused: " + e.what());
  }
  const std::string problem = recheck(back);
  if (!problem.empty()) violated(method_name(method) + ": check rejects the plan: " + problem);
}

}  // namespace stwo::fuzz
