// Planner benchmarks: wall time of one stwo::plan(world, method) call, i.e. all
// UAVs of a scenario planned with one method (Alg. 1 for the load-aware ones).
// Scenario and World are built outside the timed loop. Method numbers:
// 0 vanilla, 1 signal, 2 optical, 3 stwo, 4 nc (stwo::Method order).
//
//   BM_DefaultScenario/method:M/uavs:N   embedded paper scenario, N UAVs
//   BM_Negotiated/replan:R/uavs:N        STWO-NC on it, --nc-replan congested
//                                        (R 0) or all (R 1)
//   BM_GridSize/method:M/side:S          generate_city S x S nodes, 100 UAVs
//   BM_BaseStations/method:M/bs:B        generate_city 100 x 100, B BSs, 100 UAVs
//   BM_Tables/method:M/tables:T          default scenario, 40 UAVs, exact
//                                        cost-to-go tables on (1) or off (0)
//   BM_Preset/method:M/preset:P/eps_pct:E  `stwo generate --preset district` (P 0)
//                                        or `city` (P 1), --suboptimality E/100
//   BM_CostToGo/preset:P/uavs:N/mode:C   STWO on the district preset (P 0) cut to
//                                        N UAVs, --cost-to-go auto (0), tables (1)
//                                        or coarse (3)
//
// Iteration counts are Google Benchmark's default (enough for 0.5 s, so one
// for the slow cases); the slowest case takes about 10 s and the whole suite
// a few minutes on 2 cores. Override with --benchmark_min_time=SECONDS.
//
// Counters (from the last iteration; planning is deterministic): uavs,
// expansions (PlanResult::expansions), exp_per_step (expansions per path step,
// summed over UAVs) and table_updates (PlanResult::table_updates).
//
// Run:  make bench
//   or  ./build/bench/stwo_bench --benchmark_counters_tabular=true
//           --benchmark_filter='BM_GridSize/.*'
//           --benchmark_out=bench.json --benchmark_out_format=json
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <string>

#include "stwo/model/default_scenario.hpp"
#include "stwo/model/generator.hpp"
#include "stwo/search/planners.hpp"
#include "stwo/model/world.hpp"

namespace {

using stwo::Method;

constexpr auto kVanilla = static_cast<std::int64_t>(Method::Vanilla);
constexpr auto kSignal = static_cast<std::int64_t>(Method::Signal);
constexpr auto kOptical = static_cast<std::int64_t>(Method::Optical);
constexpr auto kStwo = static_cast<std::int64_t>(Method::Stwo);

stwo::Scenario default_with_uavs(int n) {
  stwo::Scenario s = stwo::default_scenario();
  s.uav_generator->count = n;
  stwo::regenerate_uavs(s);
  return s;
}

stwo::Scenario city(int side, int buildings, int base_stations) {
  stwo::CityOptions o;
  o.width = o.height = side;
  o.resolution_m = 10.0;
  o.buildings = buildings;
  o.base_stations = base_stations;
  o.aggregation_nodes = std::max(3, base_stations / 3);
  o.uavs = 100;
  return stwo::generate_city(o);
}

// Times plan() over the benchmark loop and reports the counters.
void time_plan(benchmark::State& state, const stwo::Scenario& scenario, Method method,
               const stwo::PlanOptions& options = {}) {
  const stwo::World world(scenario);
  stwo::PlanResult result;
  for (auto _ : state) {
    try {
      result = stwo::plan(world, method, options);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      break;
    }
    benchmark::DoNotOptimize(result.expansions);
  }
  std::int64_t steps = 0;
  for (const stwo::UavPlan& u : result.uavs)
    if (!u.nodes.empty()) steps += static_cast<std::int64_t>(u.nodes.size()) - 1;
  state.counters["uavs"] = static_cast<double>(result.uavs.size());
  state.counters["expansions"] = static_cast<double>(result.expansions);
  state.counters["exp_per_step"] =
      steps > 0 ? static_cast<double>(result.expansions) / static_cast<double>(steps) : 0.0;
  state.counters["table_updates"] = static_cast<double>(result.table_updates);
  state.counters["coarse_solves"] = static_cast<double>(result.coarse_solves);
  state.counters["dp_states_per_step"] = steps > 0 ? result.coarse_states / static_cast<double>(steps) : 0.0;
  state.SetLabel(stwo::method_name(method));
}

Method method_of(const benchmark::State& state) { return static_cast<Method>(state.range(0)); }

// 1. Against UAV count on the embedded default scenario.
void BM_DefaultScenario(benchmark::State& state) {
  time_plan(state, default_with_uavs(static_cast<int>(state.range(1))), method_of(state));
}
BENCHMARK(BM_DefaultScenario)
    ->ArgNames({"method", "uavs"})
    ->ArgsProduct({{kVanilla, kSignal, kOptical, kStwo}, {40, 80, 120, 160, 200}})
    ->Args({kVanilla, 400})
    ->Args({kStwo, 400})
    ->Args({kVanilla, 1000})
    ->Args({kStwo, 1000})
    ->Unit(benchmark::kMillisecond);

// 1b. STWO-NC on the default scenario (#18: within 5 x STWO's time at N = 200).
void BM_Negotiated(benchmark::State& state) {
  stwo::PlanOptions options;
  options.nc_replan = state.range(0) ? stwo::PlanOptions::NcReplan::All : stwo::PlanOptions::NcReplan::Congested;
  time_plan(state, default_with_uavs(static_cast<int>(state.range(1))), Method::Nc, options);
}
BENCHMARK(BM_Negotiated)->ArgNames({"replan", "uavs"})->Args({0, 200})->Args({1, 200})->Unit(benchmark::kMillisecond);

// 2. Against grid size: side x side nodes at 10 m, 100 UAVs, 5 BSs, 3 AGGs.
// generate_city sizes building footprints as a fraction of the side, so a
// fixed count of 10 keeps the layout (about 5 % impassable) the same at every
// size. Stwo at 400 and 1000 is left out: its cost-to-go table outgrows the
// default table memory budget there and the plain-bound fallback takes minutes.
void BM_GridSize(benchmark::State& state) {
  time_plan(state, city(static_cast<int>(state.range(1)), 10, 5), method_of(state));
}
BENCHMARK(BM_GridSize)
    ->ArgNames({"method", "side"})
    ->ArgsProduct({{kVanilla, kStwo}, {100, 200}})
    ->Args({kVanilla, 400})
    ->Args({kVanilla, 1000})
    ->Unit(benchmark::kMillisecond);

// 3. Against BS count: 100 x 100 city, 100 UAVs, max(3, bs / 3) AGGs.
void BM_BaseStations(benchmark::State& state) {
  time_plan(state, city(100, 10, static_cast<int>(state.range(1))), method_of(state));
}
BENCHMARK(BM_BaseStations)
    ->ArgNames({"method", "bs"})
    ->ArgsProduct({{kVanilla, kStwo}, {5, 10, 25, 50, 100}})
    ->Unit(benchmark::kMillisecond);

// 4. Heuristic ablation: exact cost-to-go tables on vs off.
void BM_Tables(benchmark::State& state) {
  stwo::PlanOptions options;
  options.use_tables = state.range(1) != 0;
  time_plan(state, default_with_uavs(40), method_of(state), options);
}
BENCHMARK(BM_Tables)
    ->ArgNames({"method", "tables"})
    ->ArgsProduct({{kOptical, kStwo}, {1, 0}})
    ->Unit(benchmark::kMillisecond);

// 5. The district and city presets (docs/CLI.md, generate). World construction is outside the
// timed loop (about 1 s for district, see docs/PERFORMANCE.md for city).
void BM_Preset(benchmark::State& state) {
  stwo::CityOptions o;
  stwo::apply_city_preset(state.range(1) == 0 ? "district" : "city", o);
  stwo::PlanOptions options;
  options.suboptimality = static_cast<double>(state.range(2)) / 100.0;
  time_plan(state, stwo::generate_city(o), method_of(state), options);
}
BENCHMARK(BM_Preset)
    ->ArgNames({"method", "preset", "eps_pct"})
    ->Args({kVanilla, 0, 0})
    ->Args({kStwo, 0, 0})
    ->Args({kStwo, 0, 5})
    ->Args({kVanilla, 1, 0})
    ->Args({kStwo, 1, 5})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// 6. The cost-to-go options on the district preset,
// its first N UAVs: auto, the exact goal tables, and the coarse option.
void BM_CostToGo(benchmark::State& state) {
  stwo::CityOptions o;
  stwo::apply_city_preset(state.range(0) == 0 ? "district" : "city", o);
  o.uavs = static_cast<int>(state.range(1));
  stwo::PlanOptions options;
  options.cost_to_go = static_cast<stwo::PlanOptions::CostToGo>(state.range(2));
  time_plan(state, stwo::generate_city(o), Method::Stwo, options);
}
BENCHMARK(BM_CostToGo)
    ->ArgNames({"preset", "uavs", "mode"})
    ->Args({0, 60, 1})
    ->Args({0, 60, 3})
    ->Args({0, 300, 0})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
