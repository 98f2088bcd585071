// Sweep parameters: --vary parsing, their setters on a scenario, the job
// enumeration (the cartesian product x seeds) and shards.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "stwo/model/generator.hpp"
#include "stwo/sweep/sweep.hpp"
#include "stwo/sweep/sweep_files.hpp"

namespace stwo {

using sweep_detail::fail;

namespace {

bool is_integer_param(const std::string& name) { return name == "uavs" || name == "horizon"; }

}  // namespace

const std::vector<std::string>& sweep_parameter_names() {
  static const std::vector<std::string> names = {
      "uavs",         "rate_mbps", "agg_core_gbps", "bs_agg_gbps",      "alpha", "beta", "gamma", "theta", "k",
      "rsrp_min_dbm", "horizon",   "handover_cost", "count_own_traffic"};
  return names;
}

SweepParam parse_vary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) fail("--vary " + text + ": expected PARAM=v1,v2,... (e.g. uavs=40,80,120)");
  SweepParam p;
  p.name = text.substr(0, eq);
  const auto& names = sweep_parameter_names();
  if (std::find(names.begin(), names.end(), p.name) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    fail("--vary " + text + ": unknown parameter \"" + p.name + "\" (known: " + known + ")");
  }
  std::stringstream ss(text.substr(eq + 1));
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(v))
      fail("--vary " + text + ": \"" + item + "\" is not a number");
    if (p.name == "count_own_traffic" && v != 0 && v != 1)
      fail("--vary " + text + ": count_own_traffic takes 0 (off) or 1 (on), got \"" + item + "\"");
    if (is_integer_param(p.name) && (v != std::floor(v) || v < 1))
      fail("--vary " + text + ": " + p.name + " takes positive integers, got \"" + item + "\"");
    const bool positive = p.name == "rate_mbps" || p.name == "agg_core_gbps" || p.name == "bs_agg_gbps";
    if (positive && !(v > 0)) fail("--vary " + text + ": " + p.name + " must be positive, got " + item);
    if (!positive && p.name != "rsrp_min_dbm" && v < 0)
      fail("--vary " + text + ": " + p.name + " must be >= 0, got " + item);
    p.values.push_back(v);
  }
  if (p.values.empty()) fail("--vary " + text + ": the list of values is empty");
  return p;
}

void apply_sweep_param(Scenario& s, const std::string& name, double v) {
  if (name == "uavs") {
    if (!s.uav_generator) fail("--vary uavs needs a uav_generator in the scenario");
    s.uav_generator->count = static_cast<int>(v);
  } else if (name == "rate_mbps") {
    if (s.uav_generator) s.uav_generator->rate_mbps = v;
    for (auto& u : s.uavs) u.rate_mbps = v;
  } else if (name == "agg_core_gbps" || name == "bs_agg_gbps") {
    const std::string kind = name == "agg_core_gbps" ? "agg_core" : "bs_agg";
    for (auto& l : s.links)
      if (l.kind == kind) l.capacity_gbps = v;
  } else if (name == "alpha") {
    s.cost.alpha = v;
  } else if (name == "beta") {
    s.cost.beta = v;
  } else if (name == "gamma") {
    s.cost.gamma = v;
  } else if (name == "theta") {
    s.cost.theta = v;
  } else if (name == "k") {
    s.cost.k = v;
  } else if (name == "rsrp_min_dbm") {
    s.radio.rsrp_min_dbm = v;
  } else if (name == "handover_cost") {
    s.cost.handover_cost = v;
  } else if (name == "count_own_traffic") {
    s.cost.count_own_traffic = v != 0;
  } else if (name == "horizon") {
    s.motion.horizon = static_cast<int>(v);
  } else {
    fail("unknown sweep parameter \"" + name + "\"");
  }
}

std::vector<SweepJob> sweep_jobs(const SweepSpec& spec) {
  std::vector<SweepJob> jobs;
  std::vector<std::size_t> idx(spec.vary.size(), 0);
  for (;;) {
    std::vector<double> point;
    for (std::size_t i = 0; i < spec.vary.size(); ++i) point.push_back(spec.vary[i].values[idx[i]]);
    for (int seed = spec.first_seed; seed < spec.first_seed + spec.seeds; ++seed)
      jobs.push_back({static_cast<int>(jobs.size()), point, seed});
    // Odometer: the last parameter varies fastest.
    int i = static_cast<int>(spec.vary.size()) - 1;
    while (i >= 0 && ++idx[i] == spec.vary[i].values.size()) idx[i--] = 0;
    if (i < 0) break;
  }
  return jobs;
}

Scenario job_scenario(const Scenario& base, const SweepSpec& spec, const SweepJob& job) {
  Scenario s = base;
  const bool generated = spec.regenerate && s.uav_generator.has_value();
  if (generated) s.uav_generator->seed = static_cast<std::uint64_t>(job.seed);
  for (std::size_t i = 0; i < spec.vary.size(); ++i) apply_sweep_param(s, spec.vary[i].name, job.point[i]);
  if (generated) {
    regenerate_uavs(s);
    for (std::size_t i = 0; i < spec.vary.size(); ++i)  // rates apply to the regenerated UAVs
      if (spec.vary[i].name == "rate_mbps") apply_sweep_param(s, "rate_mbps", job.point[i]);
  }
  return s;
}

Shard parse_shard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  char* end = nullptr;
  if (slash != std::string::npos) {
    s.index = static_cast<int>(std::strtol(text.c_str(), &end, 10));
    const bool first_ok = end == text.c_str() + slash;
    s.count = static_cast<int>(std::strtol(text.c_str() + slash + 1, &end, 10));
    if (first_ok && *end == '\0' && s.count >= 1 && s.index >= 1 && s.index <= s.count) return s;
  }
  fail("--shard " + text + ": expected i/n with 1 <= i <= n, e.g. 2/8");
}

}  // namespace stwo
