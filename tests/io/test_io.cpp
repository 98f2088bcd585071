// Scenario and result files: round trips, field-naming errors, and metrics
// recomputed from a result file equal to the reported ones.
#include <gtest/gtest.h>

#include "stwo/model/default_scenario.hpp"
#include "stwo/eval/evaluate.hpp"
#include "stwo/io/result_io.hpp"
#include "stwo/io/scenario_io.hpp"

using namespace stwo;
using nlohmann::json;

namespace {
std::string error_of(const json& j) {
  try {
    scenario_from_json(j);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ScenarioIo, DefaultRoundTrips) {
  const Scenario s = default_scenario();
  EXPECT_EQ(s.uavs.size(), 120u);
  const json j = scenario_to_json(s);
  EXPECT_EQ(j["schema"], "stwo.scenario/1");
  EXPECT_EQ(j["grid"]["width"], 100);
  EXPECT_EQ(j["buildings"].size(), 3u);
  EXPECT_EQ(j["base_stations"].size(), 5u);
  EXPECT_EQ(j["motion"]["horizon"], 400);
  EXPECT_EQ(j["radio"]["rsrp_min_dbm"], -88.0);  // the attach floor chosen for the default
  EXPECT_EQ(scenario_to_json(scenario_from_json(j)), j);
}

TEST(ScenarioIo, DefaultMatchesTableI) {
  const Scenario s = default_scenario();
  EXPECT_EQ(s.grid.width, 100);
  EXPECT_EQ(s.grid.resolution_m, 10.0);
  EXPECT_EQ(s.altitude_m, 100.0);
  EXPECT_EQ(s.buildings.size(), 3u);
  EXPECT_EQ(s.base_stations.size(), 5u);
  int aggs = 0;
  for (const auto& l : s.links) {
    if (l.kind == "agg_core") {
      ++aggs;
      EXPECT_EQ(l.capacity_gbps, 100.0);
    } else {
      EXPECT_EQ(l.kind, "bs_agg");
      EXPECT_EQ(l.capacity_gbps, 50.0);
    }
    EXPECT_EQ(l.background_gbps, 0.0);
  }
  EXPECT_EQ(aggs, 3);
  EXPECT_EQ(s.radio.p0_dbm, -35.0);
  EXPECT_EQ(s.radio.block_loss_db, 25.0);
  EXPECT_EQ(s.radio.rsrp_target_dbm, -76.0);
  EXPECT_EQ(s.cost.alpha, 1.0);
  EXPECT_EQ(s.cost.beta, 2.5);
  EXPECT_EQ(s.cost.gamma, 1800.0);
  EXPECT_EQ(s.cost.theta, 0.8);
  EXPECT_EQ(s.cost.k, 16.0);
  for (const auto& u : s.uavs) {
    EXPECT_EQ(u.goal.x, 900.0);
    EXPECT_EQ(u.goal.y, 900.0);
    EXPECT_EQ(u.rate_mbps, 1000.0);
  }
}

TEST(ScenarioIo, ErrorsNameTheField) {
  json j = scenario_to_json(default_scenario());
  json bad = j;
  bad["grid"]["width"] = "wide";
  EXPECT_NE(error_of(bad).find("grid.width: expected an integer, got string"), std::string::npos) << error_of(bad);
  bad = j;
  bad["links"][2].erase("capacity_gbps");
  EXPECT_NE(error_of(bad).find("links[2].capacity_gbps: missing required field"), std::string::npos) << error_of(bad);
  bad = j;
  bad["base_stations"][1]["backhaul"][0] = 7;
  EXPECT_NE(error_of(bad).find("base_stations[1].backhaul[0]: expected a string"), std::string::npos) << error_of(bad);
  bad = j;
  bad["uavs"][3]["start"] = json::array({1});
  EXPECT_NE(error_of(bad).find("uavs[3].start: expected [x, y]"), std::string::npos) << error_of(bad);
  bad = j;
  bad["schema"] = "stwo.scenario/9";
  EXPECT_NE(error_of(bad).find("schema"), std::string::npos);
  bad = j;
  bad.erase("uavs");
  bad.erase("uav_generator");
  EXPECT_NE(error_of(bad).find("uavs"), std::string::npos);
  bad = j;
  bad["motion"]["allow_wait"] = 1;
  EXPECT_NE(error_of(bad).find("motion.allow_wait: expected true or false"), std::string::npos);
}

TEST(ResultIo, ResultFileReevaluatesToItsOwnNumbers) {
  Scenario s = default_scenario();
  s.uav_generator->count = 12;
  regenerate_uavs(s);
  const World world(s);
  for (Method m : kPaperMethods) {
    const PlanResult r = plan(world, m);
    const Metrics metrics = compute_metrics(world, r.uavs);
    const json file = json::parse(result_to_json(world, r, metrics, true).dump());
    EXPECT_TRUE(file["stats"].contains("wall_ms"));
    const LoadedResult back = result_from_json(file);
    EXPECT_EQ(back.method, m);
    const World again(back.scenario);  // self-contained: no scenario file needed
    const Evaluation ev = evaluate_plans(again, back.method, back.uavs);
    ASSERT_TRUE(ev.problems.empty()) << ev.problems.front();
    for (std::size_t k = 0; k < back.uavs.size(); ++k) EXPECT_EQ(ev.costs[k], back.uavs[k].cost);
    EXPECT_EQ(metrics_to_json(ev.metrics), back.reported_metrics) << method_name(m);
    EXPECT_EQ(file["links"].size(), s.links.size());
    EXPECT_EQ(file["links"][0]["load_gbps"].size(), static_cast<std::size_t>(metrics.makespan + 1));
  }
}

TEST(ResultIo, WithoutTimingTwoRunsAreByteIdentical) {
  Scenario s = default_scenario();
  s.uav_generator->count = 15;
  regenerate_uavs(s);
  const World world(s);
  const PlanResult a = plan(world, Method::Stwo), b = plan(world, Method::Stwo);
  EXPECT_EQ(result_to_json(world, a, compute_metrics(world, a.uavs), false).dump(),
            result_to_json(world, b, compute_metrics(world, b.uavs), false).dump());
}
