// Validated input: ranges, unique names, the backhaul topology, the
// unknown-field finder and the memory estimate, below the command line.
#include <gtest/gtest.h>

#include <string>

#include "stwo/io/known_fields.hpp"
#include "stwo/io/scenario_io.hpp"
#include "stwo/model/default_scenario.hpp"
#include "stwo/model/validate.hpp"
#include "stwo/model/world.hpp"
#include "stwo/search/memory_estimate.hpp"

using namespace stwo;
using nlohmann::json;

namespace {

// Two BSs, each BS -> AGG -> Core, sharing one AGG.
Scenario two_bs() {
  Scenario s;
  s.grid = {6, 6, 10.0};
  s.base_stations = {{"BS1", 0, 0, 25, {"BS1-AGG1", "AGG1-CORE"}}, {"BS2", 50, 50, 25, {"BS2-AGG1", "AGG1-CORE"}}};
  s.links = {{"BS1-AGG1", "bs_agg", 10, 0}, {"BS2-AGG1", "bs_agg", 10, 0}, {"AGG1-CORE", "agg_core", 20, 0}};
  s.buildings = {{"B1", 20, 20, 30, 30, 50}};
  s.uavs = {{0, {0, 50}, {50, 0}, 1000, 0}};
  return s;
}

std::string error_of(const Scenario& s) {
  try {
    validate_scenario_input(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_REFUSED(scenario, needle)                                                            \
  do {                                                                                              \
    const std::string err = error_of(scenario);                                                     \
    EXPECT_NE(err.find(needle), std::string::npos) << "got: \"" << err << "\", wanted: " << needle; \
  } while (0)

}  // namespace

TEST(Topology, ThePapersShapeAndItsVariantsAreAccepted) {
  EXPECT_EQ(error_of(two_bs()), "");
  EXPECT_EQ(error_of(default_scenario()), "");
  Scenario s = two_bs();
  s.links.push_back({"AGG1-AGG2", "agg_agg", 10, 0});
  s.base_stations[1].backhaul = {"BS2-AGG1", "AGG1-AGG2", "AGG1-CORE"};  // a ring hop
  EXPECT_EQ(error_of(s), "");
  s.links.push_back({"BS3-CORE", "bs_core", 10, 0});
  s.base_stations.push_back({"BS3", 10, 50, 25, {"BS3-CORE"}});
  EXPECT_EQ(error_of(s), "");
  // Two sectors on one mast share their access link.
  s.base_stations.push_back({"BS1b", 0, 0, 30, {"BS1-AGG1", "AGG1-CORE"}});
  EXPECT_EQ(error_of(s), "");
  // Custom kinds are not shape-checked.
  s = two_bs();
  s.links.push_back({"MW", "x-microwave", 1, 0});
  s.base_stations[0].backhaul = {"MW", "BS2-AGG1"};
  s.links[1].kind = "";
  EXPECT_EQ(error_of(s), "");
}

TEST(Topology, EachBrokenPathIsRefusedNamingTheField) {
  Scenario s = two_bs();
  s.base_stations[0].backhaul = {"BS1-AGG1", "BS1-AGG1", "AGG1-CORE"};
  EXPECT_REFUSED(s, "base_stations[0] (BS1).backhaul[1]: link \"BS1-AGG1\" is already backhaul[0]");
  s = two_bs();
  s.base_stations[0].backhaul = {"AGG1-CORE", "BS1-AGG1"};
  EXPECT_REFUSED(s, "base_stations[0] (BS1).backhaul[0]: link \"AGG1-CORE\" (agg_core) starts at an aggregation node");
  s = two_bs();
  s.base_stations[0].backhaul = {"BS1-AGG1"};
  EXPECT_REFUSED(s, "base_stations[0] (BS1).backhaul[0]: link \"BS1-AGG1\" (bs_agg) ends the path short of the core");
  s = two_bs();
  s.base_stations[1].backhaul = {"BS1-AGG1", "AGG1-CORE"};
  EXPECT_REFUSED(s,
                 "base_stations[1] (BS2).backhaul[0]: link \"BS1-AGG1\" is the access link of base_stations[0] (BS1)");
  s = two_bs();
  s.base_stations[0].backhaul = {"BS1-AGG1", "BS2-AGG1", "AGG1-CORE"};
  EXPECT_REFUSED(s, "backhaul[1]: link \"BS2-AGG1\" (bs_agg) leaves a BS");
  s = two_bs();
  s.links[1].kind = "agg_core";
  s.base_stations[1].backhaul = {"BS2-AGG1", "AGG1-CORE"};
  EXPECT_REFUSED(s, "base_stations[1] (BS2).backhaul[0]: link \"BS2-AGG1\" (agg_core) starts at an aggregation node");
  s = two_bs();
  s.links[2].kind = "agg-core";
  EXPECT_REFUSED(s, "links[2] (AGG1-CORE).kind \"agg-core\" is not a known kind");
  EXPECT_REFUSED(s, "did you mean agg_core?");
  s = two_bs();
  s.base_stations[0].backhaul = {"BS1-AGG", "AGG1-CORE"};
  EXPECT_REFUSED(s, "base_stations[0] (BS1).backhaul[0]: unknown link \"BS1-AGG\" (did you mean BS1-AGG1?)");
}

TEST(Names, BsBuildingAndLinkNamesAreUnique) {
  Scenario s = two_bs();
  s.base_stations[1].name = "BS1";
  EXPECT_REFUSED(s, "base_stations[1] (BS1).name \"BS1\" is used twice (also base_stations[0])");
  s = two_bs();
  s.buildings.push_back({"B1", 0, 0, 5, 5, 10});
  EXPECT_REFUSED(s, "buildings[1].name \"B1\" is used twice (also buildings[0])");
  s = two_bs();
  s.buildings.push_back({"", 0, 0, 5, 5, 10});
  s.buildings.push_back({"", 0, 0, 5, 5, 10});
  EXPECT_EQ(error_of(s), "") << "unnamed buildings are fine";
}

TEST(Ranges, ExtremesAreRefusedWithTheFieldAndAShortNumber) {
  struct Case {
    void (*edit)(Scenario&);
    const char* needle;
  };
  const Case cases[] = {
      {[](Scenario& s) { s.links[0].capacity_gbps = 1e-308; },
       "links[0] (BS1-AGG1).capacity_gbps must be in [0.001, 1e+06] Gbps"},
      {[](Scenario& s) { s.links[0].capacity_gbps = 1e-300; }, "got 1e-300"},
      {[](Scenario& s) { s.links[1].background_gbps = 1e308; },
       "links[1] (BS2-AGG1).background_gbps must be in [0, 1e+06]"},
      {[](Scenario& s) { s.uavs[0].rate_mbps = 1e308; }, "uavs[0] (id 0).rate_mbps must be in"},
      {[](Scenario& s) { s.cost.beta = 1e308; }, "cost.beta must be in [0, 1e+18]"},
      {[](Scenario& s) { s.altitude_m = 1e308; }, "altitude_m must be in"},
      {[](Scenario& s) { s.radio.p0_dbm = 1e308; }, "radio.p0_dbm must be in [-300, 300] dBm"},
      {[](Scenario& s) { s.buildings[0].x1 = 1e10; }, "buildings[0] (B1).x1 must be in [-1e+07, 1e+07] m"},
      {[](Scenario& s) { s.buildings[0].x0 = -1e308; }, "buildings[0] (B1).x0 must be in"},
      {[](Scenario& s) { s.base_stations[1].y = 1e300; }, "base_stations[1] (BS2).y must be in"},
      {[](Scenario& s) { s.uavs[0].goal.x = 1e300; }, "uavs[0] (id 0).goal[0] must be in"},
      {[](Scenario& s) { s.grid.resolution_m = 1e300; }, "grid.resolution_m must be in"},
      {[](Scenario& s) {
         s.uav_generator = UavGenerator{3, 1, {0, 0, 1e300, 50}, {50, 0}, 1000, {}, 0};
       },
       "uav_generator.start_region[2] must be in"},
  };
  for (const auto& c : cases) {
    Scenario s = two_bs();
    c.edit(s);
    const std::string err = error_of(s);
    EXPECT_NE(err.find(c.needle), std::string::npos) << "got: " << err << "\nwanted: " << c.needle;
    EXPECT_LT(err.size(), 200u) << "a short message, no 300-digit number: " << err;
    // The World refuses them too (it calls the validation).
    EXPECT_THROW(World{s}, InputError) << c.needle;
  }
}

TEST(Ranges, ABuildingCoveringTheWholeGridIsNoFly) {
  Scenario s = two_bs();
  s.buildings = {{"huge", -1e7, -1e7, 1e7, 1e7, 150}};
  s.altitude_m = 100;
  const World w(s);
  for (int n = 0; n < w.node_count(); ++n) EXPECT_TRUE(w.no_fly(n)) << n;
}

TEST(Ranges, TheTableCoversEveryFieldItNames) {
  EXPECT_GE(input_ranges().size(), 10u);
  for (const auto& r : input_ranges()) EXPECT_LE(r.min, r.max) << r.field;
}

TEST(KnownFields, WhatTheWriterWritesIsKnown) {
  Scenario s = default_scenario();
  s.uav_generator->count = static_cast<int>(s.uavs.size());
  EXPECT_TRUE(unknown_scenario_fields(scenario_to_json(s)).empty());
  // docs/FORMATS.md's fields are known although other parts parse them.
  json j = scenario_to_json(s);
  j["geo"] = {{"crs", "EPSG:32633"}, {"origin", {500000, 5000000}}};
  j["buildings"][0]["footprint"] = json::array();
  j["buildings"][0]["holes"] = json::array();
  j["buildings"][0]["min_height_m"] = 0;
  j["buildings"][0]["source_id"] = "way/1";
  j["_comment"] = "comments start with an underscore";
  EXPECT_TRUE(unknown_scenario_fields(j).empty());
}

TEST(KnownFields, TyposGetTheirPathAndTheNearestName) {
  json j = scenario_to_json(default_scenario());
  j["radio"]["rsrp_tar_dbm"] = -70;
  j["links"][1]["backgroud_gbps"] = 3;
  j["motion"]["allow_waits"] = true;
  j["uavs"][2]["rate"] = 500;
  j["allow_wait"] = true;
  j["zzzz"] = 1;
  std::vector<std::string> messages;
  for (const auto& u : unknown_scenario_fields(j)) messages.push_back(u.message());
  auto has = [&](const std::string& m) { return std::find(messages.begin(), messages.end(), m) != messages.end(); };
  EXPECT_TRUE(has("radio.rsrp_tar_dbm is not a known field (did you mean rsrp_target_dbm?)"));
  EXPECT_TRUE(has("links[1].backgroud_gbps is not a known field (did you mean background_gbps?)"));
  EXPECT_TRUE(has("motion.allow_waits is not a known field (did you mean allow_wait?)"));
  EXPECT_TRUE(has("uavs[2].rate is not a known field (did you mean rate_mbps?)"));
  EXPECT_TRUE(has("allow_wait is not a known field (did you mean motion.allow_wait?)"));
  EXPECT_TRUE(has("zzzz is not a known field"));
  EXPECT_EQ(messages.size(), 6u);
}

TEST(KnownFields, ResultFilesAreCheckedWithTheirScenario) {
  json r = {{"schema", "stwo.result/1"},
            {"method", "stwo"},
            {"scenario", {{"radio", {{"p0", 1}}}}},
            {"uavs", {{{"id", 0}, {"serving", json::array()}}}},
            {"metrics", {{"anything", 1}}}};
  std::vector<std::string> paths;
  for (const auto& u : unknown_result_fields(r)) paths.push_back(u.path);
  EXPECT_EQ(paths, (std::vector<std::string>{"scenario.radio.p0", "uavs[0].serving"}));
}

TEST(MemoryEstimate, CountsTheRadioTablesExactlyAndRefusesHugeInputs) {
  Scenario s = default_scenario();
  Workload w;
  const MemoryEstimate small = estimate_memory(s, w);
  double radio = -1;
  for (const auto& t : small.terms)
    if (t.name == "radio tables") radio = t.bytes;
  EXPECT_EQ(radio, 100.0 * 100 * 5 * 10);  // rsrp_ (double) + order_ (uint16) per node and BS
  EXPECT_LT(small.total_bytes(), 1024.0 * 1024 * 1024) << small.describe();
  EXPECT_NO_THROW(require_memory(small, 4096));

  auto refused = [&](const Scenario& big, const std::string& term) {
    try {
      require_memory(estimate_memory(big, w), 8192);
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("needs about"), std::string::npos) << m;
      EXPECT_NE(m.find(term), std::string::npos) << m;
      EXPECT_NE(m.find("raise --memory-mb"), std::string::npos) << m;
      return;
    }
    ADD_FAILURE() << "not refused: " << term;
  };
  Scenario grid = s;
  grid.grid = {7071, 7071, 10.0};
  grid.motion.horizon.reset();
  refused(grid, "search arrays");
  Scenario uavs = s;
  uavs.uavs.clear();
  uavs.uav_generator->count = 1'000'000'000;
  refused(uavs, "plans and result file");
  Scenario bss = s;
  for (int b = 0; b < 65535 - 5; ++b) bss.base_stations.push_back(bss.base_stations[0]);
  refused(bss, "radio tables");
}

TEST(MemoryEstimate, TablesAreCappedByTheirBudgetAndOmittedWithout) {
  Scenario s = default_scenario();
  Workload with, without, small_budget;
  without.use_tables = false;
  small_budget.table_memory_mb = 1;
  auto term = [](const MemoryEstimate& e, const std::string& name) {
    for (const auto& t : e.terms)
      if (t.name == name) return t.bytes;
    return -1.0;
  };
  EXPECT_GT(term(estimate_memory(s, with), "cost-to-go tables"),
            term(estimate_memory(s, small_budget), "cost-to-go tables"));
  EXPECT_EQ(term(estimate_memory(s, without), "cost-to-go tables"), -1.0);
  EXPECT_GT(term(estimate_memory(s, without), "search arrays"), term(estimate_memory(s, with), "search arrays"));
}

TEST(Names, NearestNameFindsTyposOnly) {
  EXPECT_EQ(name_distance("backgroud_gbps", "background_gbps"), 1);
  EXPECT_EQ(name_distance("rate", "rate_mbps"), 1);
  EXPECT_EQ(nearest_name("rsrp_tar_dbm", {"p0_dbm", "rsrp_target_dbm", "rsrp_min_dbm"}), "rsrp_target_dbm");
  EXPECT_EQ(nearest_name("zzzz", {"alpha", "beta"}), "");
}
