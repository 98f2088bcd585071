// Validated input through the real binary: each finding of the
// issue's reproducers, refused or warned about with one clear message.
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

using nlohmann::json;
using stwo_testing::CliRun;
using stwo_testing::slurp;
namespace fs = std::filesystem;

// Not in an anonymous namespace: TEST_F derives a global class from it, and
// the unity build (tests/CMakeLists.txt) would warn of its linkage.
class CliInput : public stwo_testing::CliFixture {};

TEST_F(CliInput, BrokenBackhaulPathsAreRefusedNamingTheField) {
  const json s = default_scenario_json();
  json bad = s;
  bad["base_stations"][0]["backhaul"] = {"BS1-AGG1", "BS1-AGG1", "AGG1-CORE"};
  expect_refused(bad, "base_stations[0] (BS1).backhaul[1]: link \"BS1-AGG1\" is already backhaul[0]");
  bad = s;
  bad["base_stations"][0]["backhaul"] = {"AGG1-CORE", "BS1-AGG1"};
  expect_refused(bad,
                 "base_stations[0] (BS1).backhaul[0]: link \"AGG1-CORE\" (agg_core) starts at an aggregation node");
  bad = s;
  bad["base_stations"][0]["backhaul"] = {"BS1-AGG1"};
  expect_refused(bad, "short of the core");
  bad = s;
  bad["base_stations"][1]["backhaul"] = {"BS1-AGG1", "AGG1-CORE"};
  expect_refused(bad,
                 "base_stations[1] (BS2).backhaul[0]: link \"BS1-AGG1\" is the access link of base_stations[0] (BS1)");
  bad = s;
  bad["base_stations"][1]["name"] = "BS1";
  expect_refused(bad, "base_stations[1] (BS1).name \"BS1\" is used twice");
  bad = s;
  bad["buildings"][1]["name"] = bad["buildings"][0]["name"];
  expect_refused(bad, "buildings[1].name \"B1\" is used twice");
  bad = s;
  bad["links"][0]["kind"] = "bsagg";
  expect_refused(bad, "links[0] (BS1-AGG1).kind \"bsagg\" is not a known kind");
}

TEST_F(CliInput, UnknownFieldsWarnAndStrictRefuses) {
  json s = default_scenario_json();
  s["links"][0]["backgroud_gbps"] = 5;
  s["motion"]["allow_waits"] = true;
  s["uavs"][0]["rate"] = 10;
  s["radio"]["rsrp_tar_dbm"] = -70;
  s["geo"] = {{"crs", "EPSG:32633"}, {"origin", {500000, 5000000}}};  // docs/FORMATS.md: known, not flagged
  write("typo.json", s.dump());
  CliRun r = stwo("plan --scenario typo.json --method vanilla --out out.json");
  EXPECT_EQ(r.status, 0) << r.err;
  for (const char* m :
       {"stwo: warning: typo.json: links[0].backgroud_gbps is not a known field (did you mean background_gbps?)",
        "motion.allow_waits is not a known field (did you mean allow_wait?)",
        "uavs[0].rate is not a known field (did you mean rate_mbps?)",
        "radio.rsrp_tar_dbm is not a known field (did you mean rsrp_target_dbm?)"})
    EXPECT_NE(r.err.find(m), std::string::npos) << m << "\n" << r.err;
  EXPECT_EQ(r.err.find("geo"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(path("out.json")));
  for (const std::string cmd :
       {"plan --method vanilla --out strict.json", "compare --methods vanilla", "scenario --out strict.json",
        "sweep --vary alpha=1 --methods vanilla --out strict.json"}) {
    r = stwo(cmd + " --scenario typo.json --strict");
    EXPECT_EQ(r.status, 1) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("typo.json: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(and 3 more) [--strict]"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << cmd << ": " << r.err;
    EXPECT_FALSE(fs::exists(path("strict.json"))) << cmd;
    EXPECT_TRUE(r.out.empty()) << cmd;
  }
  // check: the result file's own keys and its embedded scenario.
  json result = json::parse(slurp(path("out.json")));
  result["uavs"][0]["serving"] = json::array();
  write("r.json", result.dump());
  r = stwo("check r.json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("uavs[0].serving is not a known field (did you mean serving_bs?)"), std::string::npos) << r.err;
  r = stwo("check r.json --strict");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("[--strict]"), std::string::npos) << r.err;
}

TEST_F(CliInput, WhichUavsWin) {
  json s = default_scenario_json();  // lists 4 UAVs and keeps the generator
  json empty = s;
  empty["uavs"] = json::array();
  expect_refused(empty, "uavs: the list is empty; remove \"uavs\" to draw the UAVs from uav_generator");
  json edited = s;
  edited["uav_generator"]["count"] = 50;
  write("edited.json", edited.dump());
  CliRun r = stwo("scenario --scenario edited.json --out resolved.json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(
      r.err.find("warning: edited.json: uav_generator.count is 50 but uavs lists 4 UAVs: the uavs list is planned"),
      std::string::npos)
      << r.err;
  EXPECT_EQ(json::parse(slurp(path("resolved.json")))["uavs"].size(), 4u);
  r = stwo("scenario --scenario edited.json --uavs 6 --out resolved.json");  // the generator, asked for
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_EQ(json::parse(slurp(path("resolved.json")))["uavs"].size(), 6u);
  json absent = s;
  absent.erase("uavs");
  write("absent.json", absent.dump());
  r = stwo("scenario --scenario absent.json --out resolved.json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json::parse(slurp(path("resolved.json")))["uavs"].size(), 4u);  // count 4, drawn
}

TEST_F(CliInput, ExtremeNumbersAreRefusedBeforeUse) {
  const json s = default_scenario_json();
  struct Case {
    const char* pointer;
    double value;
    const char* needle;
  };
  const Case cases[] = {
      {"/links/0/capacity_gbps", 1e-308, "links[0] (BS1-AGG1).capacity_gbps must be in [0.001, 1e+06] Gbps"},
      {"/links/0/capacity_gbps", 1e-300, "got 1e-300"},
      {"/links/0/background_gbps", 1e308, "background_gbps must be in"},
      {"/uavs/0/rate_mbps", 1e308, "uavs[0] (id 0).rate_mbps must be in"},
      {"/cost/beta", 1e308, "cost.beta must be in"},
      {"/altitude_m", 1e308, "altitude_m must be in"},
      {"/radio/p0_dbm", 1e308, "radio.p0_dbm must be in"},
      {"/buildings/0/x1", 1e10, "buildings[0] (B1).x1 must be in"},
      {"/buildings/0/x0", -1e308, "buildings[0] (B1).x0 must be in"},
      {"/uav_generator/start_region/2", 1e300, "uav_generator.start_region[2] must be in"},
  };
  for (const auto& c : cases) {
    json bad = s;
    bad[json::json_pointer(c.pointer)] = c.value;
    expect_refused(bad, c.needle);
  }
  // A region far off the grid, used by --uavs, is refused before any cast.
  json far = s;
  far["uav_generator"]["start_region"] = {-1e300, -1e300, 1e300, 1e300};
  expect_refused(far, "uav_generator.start_region[0] must be in", "--uavs 3");
}

TEST_F(CliInput, ResultFilesWithHugeIntegersAreRefused) {
  ASSERT_EQ(stwo("plan --method vanilla --uavs 2 --out r.json").status, 0);
  json r = json::parse(slurp(path("r.json")));
  for (const char* pointer : {"/uavs/0/path/1/0", "/uavs/0/serving_bs/0", "/uavs/0/departure", "/uavs/1/id"}) {
    json bad = r;
    bad[json::json_pointer(pointer)] = 1e10;
    write("bad.json", bad.dump());
    const CliRun c = stwo("check bad.json");
    EXPECT_EQ(c.status, 1) << pointer << ": " << c.err;
    EXPECT_NE(c.err.find("expected an integer in +-2e9, got 10000000000.0"), std::string::npos)
        << pointer << ": " << c.err;
  }
}

TEST_F(CliInput, MessagesNameTheFileAndReadSensibly) {
  write("big.json", R"({"grid": {"width": 1e400}})");
  CliRun r = stwo("plan --scenario big.json --method stwo --out out.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("stwo: error: big.json: malformed JSON: number overflow", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find("[json.exception"), std::string::npos) << r.err;
  fs::create_directory(path("adir"));
  r = stwo("plan --scenario adir --method stwo --out out.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("adir: is a directory, not a JSON file"), std::string::npos) << r.err;
  r = stwo("check adir");
  EXPECT_NE(r.err.find("adir: is a directory"), std::string::npos) << r.err;
  for (const char* option : {"--table-memory-mb 0", "--memory-mb 0", "--memory-mb -3"}) {
    r = stwo(std::string("plan --method stwo --out out.json ") + option);
    EXPECT_EQ(r.status, 2) << option;
    EXPECT_NE(r.err.find("must be a positive number of MB"), std::string::npos) << option << ": " << r.err;
    EXPECT_LT(r.err.size(), 200u) << r.err;
  }
  r = stwo("plan --method stwo --uavs 2 --cost-to-go tables --table-memory-mb 0.001 --out out.json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("stwo: note: method stwo: the exact cost-to-go tables outgrew"), std::string::npos) << r.err;
  // Said up front too, with the size they may need.
  EXPECT_NE(r.err.find("stwo: note: method stwo: the exact cost-to-go tables of 1 goal may need up to"),
            std::string::npos)
      << r.err;
  EXPECT_LT(r.err.find("may need up to"), r.err.find("outgrew")) << r.err;
  EXPECT_EQ(r.err.find("note: stwo:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.json.tmp")));
}

TEST_F(CliInput, CheckNamesBssLinksAndSteps) {
  ASSERT_EQ(stwo("plan --method stwo --uavs 4 --out r.json").status, 0);
  const json r = json::parse(slurp(path("r.json")));
  json bad = r;
  const int served = bad["uavs"][3]["serving_bs"][5];
  bad["uavs"][3]["serving_bs"][5] = (served + 1) % 5;
  write("bad.json", bad.dump());
  CliRun c = stwo("check bad.json");
  EXPECT_EQ(c.status, 1);
  const std::string other = r["scenario"]["base_stations"][(served + 1) % 5]["name"];
  EXPECT_NE(c.err.find("uavs[3] (id 3): step 5 (t=5): serving BS \"" + other + "\" is not the method's choice \""),
            std::string::npos)
      << c.err;
  bad = r;
  bad["links"][1]["load_gbps"][2] = 42.5;
  write("bad.json", bad.dump());
  c = stwo("check bad.json");
  EXPECT_EQ(c.status, 1);
  const std::string link = r["links"][1]["name"];
  EXPECT_NE(c.err.find("links[1] (" + link + ") t=2: load_gbps 42.5 but the paths give"), std::string::npos) << c.err;
  // A plan over a broken topology is no longer "ok": the embedded scenario is validated.
  bad = r;
  bad["scenario"]["base_stations"][0]["backhaul"] = {"BS1-AGG1", "BS1-AGG1", "AGG1-CORE"};
  write("bad.json", bad.dump());
  c = stwo("check bad.json");
  EXPECT_EQ(c.status, 1);
  EXPECT_NE(c.err.find("bad.json: scenario.base_stations[0] (BS1).backhaul[1]: link \"BS1-AGG1\" is already"),
            std::string::npos)
      << c.err;
  // A path through a no-fly node says so, not "choice -1".
  bad = r;
  bad["scenario"]["buildings"].push_back(
      {{"name", "new"}, {"x0", 0}, {"y0", 0}, {"x1", 1000}, {"y1", 1000}, {"height_m", 500}});
  bad["scenario"]["buildings"].back()["x0"] = bad["uavs"][0]["path"][2][0].get<int>() * 10;
  bad["scenario"]["buildings"].back()["x1"] = bad["uavs"][0]["path"][2][0].get<int>() * 10;
  bad["scenario"]["buildings"].back()["y0"] = bad["uavs"][0]["path"][2][1].get<int>() * 10;
  bad["scenario"]["buildings"].back()["y1"] = bad["uavs"][0]["path"][2][1].get<int>() * 10;
  write("bad.json", bad.dump());
  c = stwo("check bad.json");
  EXPECT_EQ(c.status, 1);
  EXPECT_NE(c.err.find("uavs[0] (id 0): step 2 (t=2): node"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("is inside a building taller than the flight altitude"), std::string::npos) << c.err;
  EXPECT_EQ(c.err.find("choice -1"), std::string::npos) << c.err;
}

TEST_F(CliInput, HugeInputsAreRefusedQuicklyWithTheEstimate) {
  json s = default_scenario_json();
  json grid = s;
  grid["grid"]["width"] = 7071;
  grid["grid"]["height"] = 7071;
  grid["motion"].erase("horizon");
  write("grid.json", grid.dump());
  CliRun r = stwo("plan --scenario grid.json --method stwo --memory-mb 16384 --out out.json");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("grid.json: needs about"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("search arrays"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("radio tables"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("raise --memory-mb"), std::string::npos) << r.err;
  EXPECT_LT(r.seconds, 2.0);
  EXPECT_FALSE(fs::exists(path("out.json")));
  r = stwo("plan --method stwo --uavs 1000000000 --memory-mb 16384 --out out.json");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("default scenario: needs about"), std::string::npos) << r.err;
  EXPECT_LT(r.seconds, 2.0);
  r = stwo("compare --uavs 1000000000 --memory-mb 16384");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_LT(r.seconds, 2.0);
  // A side near INT_MAX: its default horizon 2 * (w + h) must not overflow before the checks.
  json wide = s;
  wide["grid"]["width"] = 2000000000;
  wide["motion"].erase("horizon");
  write("wide.json", wide.dump());
  r = stwo("plan --scenario wide.json --method stwo --memory-mb 16384 --out out.json");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("wide.json: needs about"), std::string::npos) << r.err;
  // A sweep estimates every varied point before any job runs.
  r = stwo("sweep --vary uavs=10,1000000000 --methods vanilla --memory-mb 16384 --out sw");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("default scenario: sweep job 1: needs about"), std::string::npos) << r.err;
  EXPECT_LT(r.seconds, 2.0);
  EXPECT_FALSE(fs::exists(path("sw/runs.csv")));
  // The default scenario fits a small budget; a smaller one names the estimate.
  EXPECT_EQ(stwo("plan --method stwo --uavs 3 --memory-mb 512 --out out.json").status, 0);
  r = stwo("plan --method stwo --uavs 3 --memory-mb 1 --out out2.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("more than --memory-mb 1 allows"), std::string::npos) << r.err;
  r = stwo("check out.json --memory-mb 0.25");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("out.json: needs about"), std::string::npos) << r.err;
  EXPECT_EQ(stwo("check out.json --memory-mb 512").status, 0);
}
