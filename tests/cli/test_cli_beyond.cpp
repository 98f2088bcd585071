// The beyond-the-paper commands and options through the real binary.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using stwo_testing::CliRun;
using stwo_testing::slurp;

class Beyond : public stwo_testing::CliFixture {};

TEST_F(Beyond, BoundPrintsTheSpecShape) {
  const CliRun r = stwo("bound --uavs 200");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("schema"), "stwo.bound/1");
  EXPECT_NEAR(j.at("peak_load_lower_bound").get<double>(), 1.0, 1e-6);
  EXPECT_EQ(j.at("at_step"), 0);
  EXPECT_FALSE(j.at("how").get<std::string>().empty());
}

TEST_F(Beyond, BoundRefusesBadInputWithOneMessage) {
  const CliRun r = stwo("bound --scenario missing.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
  EXPECT_EQ(stwo("bound --uavs 0").status, 2);
}

TEST_F(Beyond, CompareBoundGivesEachMethodsGap) {
  const CliRun r = stwo("compare --uavs 30 --bound --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  const double z = j.at("bound").at("peak_load_lower_bound").get<double>();
  EXPECT_GT(z, 0.0);
  ASSERT_EQ(j.at("results").size(), 4u);
  for (const auto& row : j.at("results")) {
    const double peak = row.at("metrics").at("peak_load").get<double>();
    EXPECT_LE(z, peak + 1e-12) << row.at("method");
    EXPECT_NEAR(row.at("gap_to_bound").get<double>(), peak - z, 1e-12);
  }
  const CliRun csv = stwo("compare --uavs 30 --bound --format csv --methods vanilla");
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_NE(csv.out.find(",peak_load_lower_bound,gap_to_bound\n"), std::string::npos) << csv.out;
  const CliRun plain = stwo("compare --uavs 30 --format csv --methods vanilla");
  EXPECT_EQ(plain.out.find("peak_load_lower_bound"), std::string::npos);
}

}  // namespace

namespace {

TEST_F(Beyond, OrderedPlanPassesCheckAndBadOrderIsAUsageError) {
  const CliRun r = stwo("plan --uavs 20 --method stwo --order longest-first --out r.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(slurp(dir_ / "r.json"));
  ASSERT_TRUE(j.contains("planning_order"));
  EXPECT_EQ(j.at("planning_order").size(), 20u);
  for (std::size_t k = 0; k < 20; ++k) EXPECT_EQ(j.at("uavs")[k].at("id"), k);  // scenario order
  const CliRun c = stwo("check r.json");
  EXPECT_EQ(c.status, 0) << c.out << c.err;
  const CliRun bad = stwo("plan --uavs 20 --method stwo --order tallest --out x.json");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--order"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.json"));
}

}  // namespace

namespace {

TEST_F(Beyond, NcRecordsItsRoundsAndPassesCheck) {
  const CliRun r = stwo("plan --uavs 8 --method nc --rounds 2 --nc-replan all --out nc.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(slurp(dir_ / "nc.json"));
  EXPECT_EQ(j.at("method"), "nc");
  const auto& rounds = j.at("stats").at("rounds");
  ASSERT_GE(rounds.size(), 2u);
  EXPECT_LE(rounds.size(), 3u);
  EXPECT_EQ(rounds[0].at("round"), 0);
  EXPECT_EQ(rounds[1].at("replanned"), 8);
  // By default a round re-plans only UAVs on links above the threshold: 8
  // UAVs load no link that far, so the STWO plan (round 0) is all there is.
  ASSERT_EQ(stwo("plan --uavs 8 --method nc --out quiet.json").status, 0);
  const json quiet = json::parse(slurp(dir_ / "quiet.json"));
  EXPECT_LT(quiet.at("metrics").at("peak_load").get<double>(), 1.0);
  EXPECT_EQ(quiet.at("stats").at("rounds").size(), 1u);
  const CliRun bad = stwo("plan --uavs 8 --method nc --nc-replan some --out x.json");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--nc-replan"), std::string::npos) << bad.err;
  EXPECT_LE(j.at("metrics").at("peak_load").get<double>(), rounds[0].at("peak_load").get<double>() + 1e-12);
  const CliRun c = stwo("check nc.json");
  EXPECT_EQ(c.status, 0) << c.out << c.err;
  EXPECT_EQ(stwo("plan --uavs 8 --method nc --rounds -1 --out x.json").status, 2);
}

}  // namespace

namespace {

// --cost-to-go only changes effort: every method's costs are the same, the
// region tables are recorded in stats, and both results pass check.
TEST_F(Beyond, CostToGoRegionsGivesTheTablesCosts) {
  const CliRun g = stwo(
      "generate --width 60 --height 60 --bs 8 --aggs 3 --uavs 24 --goals 3 "
      "--departure-window 40 --bs-agg-gbps 5 --seed 3 --out city.json");
  ASSERT_EQ(g.status, 0) << g.err;
  const CliRun a = stwo("plan --scenario city.json --method stwo --cost-to-go tables --out a.json");
  const CliRun b = stwo("plan --scenario city.json --method stwo --cost-to-go regions --out b.json");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const json ja = json::parse(slurp(dir_ / "a.json")), jb = json::parse(slurp(dir_ / "b.json"));
  EXPECT_FALSE(ja.at("stats").contains("region_tables"));
  EXPECT_EQ(jb.at("stats").at("region_tables"), 24);
  for (std::size_t k = 0; k < 24; ++k) {
    const double ca = ja.at("uavs")[k].at("cost").get<double>(), cb = jb.at("uavs")[k].at("cost").get<double>();
    EXPECT_NEAR(ca, cb, 1e-9 * ca) << "uav " << k;
    if (ja.at("uavs")[k].at("path") != jb.at("uavs")[k].at("path")) break;  // a tie: later loads differ
  }
  EXPECT_EQ(stwo("check b.json").status, 0);
  const CliRun bad = stwo("plan --scenario city.json --method stwo --cost-to-go sometimes --out x.json");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--cost-to-go"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.json"));
}

}  // namespace

namespace {

int handovers_of(const json& result) { return result.at("metrics").at("handovers").get<int>(); }

// --handover-cost and --own-traffic reach the scenario the result embeds, so
// `check` re-evaluates under the same costs; bad values are refused.
TEST_F(Beyond, HandoverCostAndOwnTrafficPlanAndPassCheck) {
  ASSERT_EQ(stwo("plan --uavs 20 --method stwo --out paper.json").status, 0);
  const CliRun h = stwo("plan --uavs 20 --method stwo --handover-cost 200 --out h.json");
  ASSERT_EQ(h.status, 0) << h.err;
  const json jp = json::parse(slurp(dir_ / "paper.json")), jh = json::parse(slurp(dir_ / "h.json"));
  EXPECT_EQ(jh.at("scenario").at("cost").at("handover_cost"), 200.0);
  EXPECT_LT(handovers_of(jh), handovers_of(jp));
  const CliRun ch = stwo("check h.json");
  EXPECT_EQ(ch.status, 0) << ch.out << ch.err;
  // Region tables ignore handovers: asked for, they give way to the goal tables, with a note.
  const CliRun hr = stwo("plan --uavs 20 --method stwo --handover-cost 200 --cost-to-go regions --out hr.json");
  ASSERT_EQ(hr.status, 0) << hr.err;
  EXPECT_NE(hr.err.find("--cost-to-go regions is not used with cost.handover_cost > 0"), std::string::npos) << hr.err;
  EXPECT_EQ(json::parse(slurp(dir_ / "hr.json")).at("uavs"), jh.at("uavs"));

  const CliRun o = stwo("plan --uavs 20 --method optical --own-traffic --out o.json");
  ASSERT_EQ(o.status, 0) << o.err;
  const json jo = json::parse(slurp(dir_ / "o.json"));
  EXPECT_EQ(jo.at("scenario").at("cost").at("count_own_traffic"), true);
  EXPECT_EQ(stwo("check o.json").status, 0);
  EXPECT_FALSE(jp.at("scenario").at("cost").contains("handover_cost"));  // the paper's files keep their shape

  EXPECT_EQ(stwo("plan --uavs 20 --method stwo --handover-cost -1 --out x.json").status, 2);
  json bad = jp.at("scenario");
  bad["cost"]["handover_cost"] = "high";
  expect_refused(bad, "cost.handover_cost");
}

}  // namespace

namespace {

// tools/report.py writes the beyond-the-paper table from the beyond/ sweeps that
// `reproduce` runs (made here by hand, small): one row per variant, each gap
// its PeakLoad minus the bound.
TEST_F(Beyond, ReportAddsTheBeyondTable) {
  ASSERT_EQ(stwo("sweep --vary uavs=10 --methods stwo --out rep/uavs").status, 0);
  ASSERT_EQ(stwo("sweep --vary uavs=10 --methods vanilla,signal,stwo,nc --out rep/beyond/methods").status, 0);
  ASSERT_EQ(stwo("sweep --vary uavs=10 --vary count_own_traffic=1 --methods stwo --out rep/beyond/own").status, 0);
  ASSERT_EQ(stwo("sweep --vary uavs=10 --vary handover_cost=50,200 --methods stwo --out rep/beyond/handover").status,
            0);
  const CliRun b = stwo("bound --uavs 10 --seed 1");
  ASSERT_EQ(b.status, 0) << b.err;
  const double z = json::parse(b.out).at("peak_load_lower_bound").get<double>();
  std::ofstream(dir_ / "rep/beyond/bound.csv") << "seed,peak_load_lower_bound,at_step\n1," << z << ",0\n";
  std::ofstream(dir_ / "rep/methods.json") << stwo("methods --format json").out;
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = "'" + python + "' '" STWO_TOOLS_DIR "/report.py' '" + (dir_ / "rep").string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string report = slurp(dir_ / "rep" / "REPORT.md");
  EXPECT_NE(report.find("## Beyond the paper"), std::string::npos) << report;
  for (const char* row :
       {"| STWO-NC |", "| STWO + own traffic |", "| STWO + handover cost 50 |", "| STWO + handover cost 200 |"})
    EXPECT_NE(report.find(row), std::string::npos) << row;
  // The STWO row's gap is its PeakLoad minus the bound.
  const auto at = report.find("| STWO | ");
  ASSERT_NE(at, std::string::npos);
  double peak = 0, gap = 0;
  ASSERT_EQ(std::sscanf(report.c_str() + at, "| STWO | %lf | %lf |", &peak, &gap), 2);
  EXPECT_NEAR(gap, peak - 100 * z, 0.011);
}

}  // namespace

namespace {

// `stwo import|export|report` run in stwo-geo beside stwo: without it, one
// clear message and exit 1; the other commands do not need it.
TEST_F(Beyond, GeoCommandsNeedStwoGeoBesideStwo) {
  fs::create_directories(dir_ / "lonely");
  fs::copy_file(STWO_BINARY, dir_ / "lonely" / "stwo");
  const CliRun r = shell("lonely/stwo export r.json --format csv --out x.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("stwo-geo, which cannot be started"), std::string::npos) << r.err;
  EXPECT_EQ(shell("lonely/stwo bound --uavs 10").status, 0);
  const CliRun help = shell("lonely/stwo --help");
  EXPECT_NE(help.out.find("import"), std::string::npos) << help.out;  // listed all the same
}

}  // namespace
