// The command line as a user meets it: bad input gives one clear message, a
// non-zero status and no output file; reruns are byte-identical; the default
// scenario at N = 200 shows the paper's qualitative claims.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_fixture.hpp"
#include "csv_testing.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using stwo_testing::CliRun;
using stwo_testing::slurp;

class Cli : public stwo_testing::CliFixture {
 protected:
  // Runs `plan` on a scenario and expects a refusal (exit 1 or 2) naming
  // `needle`, with no output and no temporary left (the fixture's own
  // expect_refused wants exit 1 exactly).
  void expect_refused(const json& scenario, const std::string& needle, const std::string& extra = "") {
    write("bad.json", scenario.dump());
    const CliRun r = stwo("plan --scenario bad.json --method stwo --out out.json " + extra);
    EXPECT_TRUE(r.status == 1 || r.status == 2) << "status " << r.status << ", stderr: " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr: " << r.err;
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << "stderr should name the file: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one message: " << r.err;
    EXPECT_FALSE(fs::exists(path("out.json")));
    for (const auto& e : fs::directory_iterator(dir_))
      EXPECT_EQ(e.path().filename().string().find("out.json.tmp"), std::string::npos);
  }
};

TEST_F(Cli, HelpAndVersion) {
  for (const char* cmd :
       {"--help", "scenario --help", "plan --help", "compare --help", "check --help", "generate --help"}) {
    const CliRun r = stwo(cmd);
    EXPECT_EQ(r.status, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd;
  }
  const CliRun v = stwo("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find("stwo "), std::string::npos);
  EXPECT_EQ(stwo("").status, 2);  // a subcommand is required
}

TEST_F(Cli, UnreadableAndMalformedFiles) {
  CliRun r = stwo("plan --scenario missing.json --method stwo --out out.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("missing.json: cannot read"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.json")));
  write("broken.json", "{\"grid\": {\"width\": 10,");
  r = stwo("plan --scenario broken.json --method stwo --out out.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("broken.json: malformed JSON"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.json")));
}

TEST_F(Cli, MissingAndWrongTypedFields) {
  json s = default_scenario_json();
  json bad = s;
  bad.erase("links");
  expect_refused(bad, "links: missing required field");
  bad = s;
  bad["grid"]["height"] = "tall";
  expect_refused(bad, "grid.height: expected an integer, got string");
  bad = s;
  bad["cost"]["gamma"] = json::array();
  expect_refused(bad, "cost.gamma: expected a number, got array");
}

TEST_F(Cli, UnknownMethod) {
  const CliRun r = stwo("plan --method dijkstra --out out.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown method \"dijkstra\""), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.json")));
  const CliRun c = stwo("compare --methods stwo,nope");
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("unknown method \"nope\""), std::string::npos) << c.err;
  EXPECT_TRUE(c.out.empty());
}

TEST_F(Cli, UnknownLinkAndBadCapacities) {
  json s = default_scenario_json();
  json bad = s;
  bad["base_stations"][2]["backhaul"][1] = "AGG9-CORE";
  expect_refused(bad, "base_stations[2] (BS3).backhaul[1]: unknown link \"AGG9-CORE\"");
  bad = s;
  bad["links"][0]["capacity_gbps"] = 0;
  expect_refused(bad, "links[0] (BS1-AGG1).capacity_gbps must be a positive number, got 0");
  bad = s;
  bad["links"][6]["capacity_gbps"] = -5;
  expect_refused(bad, "capacity_gbps must be a positive number, got -5");
  bad = s;
  bad["uavs"][1]["rate_mbps"] = -1000;
  expect_refused(bad, "uavs[1] (id 1).rate_mbps must be a positive number");
  bad = s;
  bad["grid"]["width"] = 0;
  expect_refused(bad, "grid.width: must be positive");
  // Overrides are checked too.
  const CliRun r = stwo("plan --method stwo --rate-mbps 0 --out out.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--rate-mbps must be a positive number"), std::string::npos) << r.err;
  EXPECT_EQ(stwo("plan --method stwo --agg-core-gbps -1 --out out.json").status, 2);
  EXPECT_FALSE(fs::exists(path("out.json")));
}

TEST_F(Cli, BadStartsAndGoals) {
  json s = default_scenario_json();
  json bad = s;
  bad["uavs"][0]["start"] = json::array({2000, 10});
  expect_refused(bad, "uavs[0] (id 0).start (2000, 10) is outside the grid");
  bad = s;
  bad["uavs"][1]["goal"] = json::array({-100, 0});
  expect_refused(bad, "uavs[1] (id 1).goal (-100, 0) is outside the grid");
  bad = s;
  const auto& b1 = s["buildings"][0];
  bad["uavs"][2]["start"] = json::array({b1["x0"], b1["y0"]});
  expect_refused(bad, "uavs[2] (id 2).start");
  expect_refused(bad, "is inside a building");
  bad = s;
  bad["radio"]["rsrp_min_dbm"] = -80.0;  // far corners of the map fall below the floor
  bad["uavs"] = json::array({s["uavs"][3]});
  bad["uav_generator"]["count"] = 1;  // else: a warning that the list, not the generator, is planned
  bad["uavs"][0]["start"] = json::array({0, 990});
  expect_refused(bad, "uavs[0] (id 3).start (0, 990) is in a coverage hole");
  bad = s;
  bad["motion"]["horizon"] = 20;
  expect_refused(bad, "more than motion.horizon = 20");
  // A goal walled in by buildings.
  bad = s;
  bad["buildings"].push_back({{"name", "wall"}, {"x0", 850}, {"y0", 850}, {"x1", 950}, {"y1", 950}, {"height_m", 300}});
  bad["buildings"].push_back({{"name", "hole"}, {"x0", 900}, {"y0", 900}, {"x1", 900}, {"y1", 900}, {"height_m", 0}});
  bad["uavs"][0]["goal"] = json::array({900, 900});
  expect_refused(bad, "is inside a building");
}

TEST_F(Cli, UnreachableGoalNamesTheUav) {
  json s = default_scenario_json();
  // A ring of tall buildings around the goal (900, 900) leaves it unreachable
  // (no attach floor here, or the ring's radio shadow would make a coverage hole).
  s["radio"]["rsrp_min_dbm"] = nullptr;
  s["buildings"] =
      json::array({{{"name", "S"}, {"x0", 860}, {"y0", 860}, {"x1", 940}, {"y1", 860}, {"height_m", 300}},
                   {{"name", "N"}, {"x0", 860}, {"y0", 940}, {"x1", 940}, {"y1", 940}, {"height_m", 300}},
                   {{"name", "W"}, {"x0", 860}, {"y0", 860}, {"x1", 860}, {"y1", 940}, {"height_m", 300}},
                   {{"name", "E"}, {"x0", 940}, {"y0", 860}, {"x1", 940}, {"y1", 940}, {"height_m", 300}}});
  expect_refused(s, "uavs[0] (id 0): no flyable path joins its start and goal");
}

TEST_F(Cli, PlanWritesACheckableResultAndRerunsAreByteIdentical) {
  CliRun r = stwo("plan --method stwo --uavs 30 --no-timing --out a.json");
  ASSERT_EQ(r.status, 0) << r.err;
  r = stwo("plan --method stwo --uavs 30 --no-timing --out b.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(path("a.json")), slurp(path("b.json")));
  const json a = json::parse(slurp(path("a.json")));
  EXPECT_EQ(a["schema"], "stwo.result/1");
  EXPECT_EQ(a["uavs"].size(), 30u);
  EXPECT_FALSE(a["stats"].contains("wall_ms"));
  r = stwo("check a.json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("ok"), std::string::npos);

  // With timing, files differ only in stats.wall_ms.
  ASSERT_EQ(stwo("plan --method stwo --uavs 30 --out c.json").status, 0);
  json c = json::parse(slurp(path("c.json")));
  EXPECT_TRUE(c["stats"].contains("wall_ms"));
  c["stats"].erase("wall_ms");
  EXPECT_EQ(c, a);

  // Malformed plans are refused, not crashed on.
  for (const auto& [field, value] : {std::pair<const char*, json>{"serving_bs", json::array({70000})},
                                     std::pair<const char*, json>{"length_m", json(1.0)}}) {
    json bad = a;
    if (std::string(field) == "serving_bs")
      bad["uavs"][2]["serving_bs"][0] = value[0];
    else
      bad["uavs"][2][field] = value;
    write("bad.json", bad.dump());
    const CliRun refused = stwo("check bad.json");
    EXPECT_EQ(refused.status, 1) << field << ": " << refused.err;
    EXPECT_NE(refused.err.find("uavs[2]"), std::string::npos) << field << ": " << refused.err;
  }
  json off = a;
  off["uavs"][0]["path"][0] = json::array({150, 0});  // i beyond the 100-node width
  write("off.json", off.dump());
  const CliRun o = stwo("check off.json");
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find("uavs[0].path[0]: node (150, 0) is outside the grid"), std::string::npos) << o.err;

  // A tampered cost is caught.
  json t = a;
  t["uavs"][4]["cost"] = t["uavs"][4]["cost"].get<double>() + 1.0;
  write("t.json", t.dump());
  r = stwo("check t.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("uavs[4] (id 4): reported cost"), std::string::npos) << r.err;
}

TEST_F(Cli, ScenarioCommandRoundTrips) {
  ASSERT_EQ(stwo("scenario --uavs 7 --seed 3 --rate-mbps 1500 --agg-core-gbps 60 --out s.json").status, 0);
  const json s = json::parse(slurp(path("s.json")));
  EXPECT_EQ(s["schema"], "stwo.scenario/1");
  EXPECT_EQ(s["uavs"].size(), 7u);
  EXPECT_EQ(s["uav_generator"]["seed"], 3);
  for (const auto& u : s["uavs"]) EXPECT_EQ(u["rate_mbps"], 1500.0);
  for (const auto& l : s["links"]) EXPECT_EQ(l["capacity_gbps"], l["kind"] == "agg_core" ? 60.0 : 50.0);
  ASSERT_EQ(stwo("scenario --scenario s.json --out s2.json").status, 0);
  EXPECT_EQ(json::parse(slurp(path("s2.json"))), s);
}

TEST_F(Cli, CompareFormats) {
  CliRun r = stwo("compare --uavs 10 --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["schema"], "stwo.compare/1");
  ASSERT_EQ(j["results"].size(), 4u);
  EXPECT_EQ(j["results"][0]["method"], "vanilla");
  EXPECT_EQ(j["results"][3]["method"], "stwo");
  for (const auto& row : j["results"]) {
    EXPECT_TRUE(row["metrics"].contains("peak_load"));
    EXPECT_TRUE(row["stats"].contains("wall_ms"));
  }
  r = stwo("compare --uavs 10 --methods vanilla,stwo --format csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 3);
  EXPECT_EQ(r.out.rfind("method,peak_load,", 0), 0u);
  r = stwo("compare --uavs 10");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* label :
       {"Vanilla A*", "Signal-Aware A*", "Sequential Optical-only A*", "STWO", "PeakLoad(%)", "AvgRSRP(dBm)"})
    EXPECT_NE(r.out.find(label), std::string::npos) << label;
  EXPECT_EQ(stwo("compare --format xml").status, 2);
}

TEST_F(Cli, DefaultScenarioShowsThePapersClaimsAtN200) {
  const CliRun r = stwo("compare --uavs 200 --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  std::map<std::string, json> m;
  for (const auto& row : j["results"]) m[row["method"]] = row["metrics"];
  auto v = [&](const char* method, const char* key) { return m.at(method)[key].get<double>(); };
  const double best_peak = std::min(v("vanilla", "peak_load"), v("signal", "peak_load"));
  const double best_cong = std::min(v("vanilla", "congestion_ratio"), v("signal", "congestion_ratio"));
  EXPECT_LE(v("stwo", "peak_load"), 0.6 * best_peak);
  EXPECT_GT(best_cong, 0.0);
  EXPECT_LE(v("stwo", "congestion_ratio"), 0.5 * best_cong);
  EXPECT_GE(v("stwo", "avg_rsrp_dbm"), v("vanilla", "avg_rsrp_dbm") - 1.0);
  EXPECT_GT(v("signal", "avg_rsrp_dbm"), v("vanilla", "avg_rsrp_dbm"));
  for (const char* other : {"signal", "optical", "stwo"})
    EXPECT_LE(v("vanilla", "avg_length_m"), v(other, "avg_length_m")) << other;
}

TEST_F(Cli, GenerateWritesADeterministicPlannableCity) {
  const std::string args = "generate --width 60 --height 50 --buildings 5 --bs 7 --aggs 3 --uavs 12 --seed 4";
  ASSERT_EQ(stwo(args + " --out a.json").status, 0);
  ASSERT_EQ(stwo(args + " --out b.json").status, 0);
  EXPECT_EQ(slurp(path("a.json")), slurp(path("b.json")));
  const json a = json::parse(slurp(path("a.json")));
  EXPECT_EQ(a["grid"]["width"], 60);
  EXPECT_EQ(a["grid"]["height"], 50);
  EXPECT_EQ(a["buildings"].size(), 5u);
  EXPECT_EQ(a["base_stations"].size(), 7u);
  EXPECT_EQ(a["uavs"].size(), 12u);
  EXPECT_EQ(a["links"].size(), 10u);  // 7 BS-AGG + 3 AGG-Core
  const CliRun r = stwo("compare --scenario a.json --format csv");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 5);
  const CliRun bad = stwo("generate --bs 0 --out c.json");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--bs must be positive"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(path("c.json")));
}

TEST_F(Cli, GeneratePresetTakesOverridesAndSuboptimalityRecordsBounds) {
  // The district preset, shrunk by explicit options (which override it).
  const std::string args = "generate --preset district --width 50 --height 40 --buildings 20 --bs 6 --uavs 15 --seed 3";
  ASSERT_EQ(stwo(args + " --out d.json").status, 0);
  const json d = json::parse(slurp(path("d.json")));
  EXPECT_EQ(d["grid"]["width"], 50);
  EXPECT_EQ(d["base_stations"].size(), 6u);
  EXPECT_EQ(d["links"].size(), 12u);  // the preset's 6 AGGs kept
  EXPECT_EQ(d["radio"]["rsrp_min_dbm"], -100.0);
  EXPECT_FALSE(d.contains("uav_generator"));
  std::set<std::pair<double, double>> goals;
  int latest = 0;
  for (const auto& u : d["uavs"]) {
    goals.insert({u["goal"][0].get<double>(), u["goal"][1].get<double>()});
    latest = std::max(latest, u["departure"].get<int>());
  }
  EXPECT_GE(goals.size(), 2u);
  EXPECT_LE(goals.size(), 4u);
  EXPECT_GT(latest, 0);
  EXPECT_LE(latest, 600);
  ASSERT_EQ(stwo("plan --scenario d.json --method stwo --suboptimality 0.1 --out r.json").status, 0);
  const json r = json::parse(slurp(path("r.json")));
  for (const auto& u : r["uavs"]) {
    ASSERT_TRUE(u.contains("bound"));
    EXPECT_LE(u["bound"].get<double>(), u["cost"].get<double>() * (1 + 1e-12));
    EXPECT_LE(u["cost"].get<double>(), 1.1 * u["bound"].get<double>() * (1 + 1e-9));
  }
  EXPECT_EQ(r["stats"]["suboptimality"], 0.1);
  EXPECT_EQ(stwo("generate --preset town --out x.json").status, 2);
  EXPECT_EQ(stwo("plan --scenario d.json --suboptimality -1 --out y.json").status, 2);
  EXPECT_FALSE(fs::exists(path("y.json")));
}

}  // namespace
