// The beyond-the-paper commands and options (issue 11) through the real binary.
#include <gtest/gtest.h>

#include <filesystem>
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
  const CliRun r = stwo("plan --uavs 8 --method nc --rounds 2 --out nc.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(slurp(dir_ / "nc.json"));
  EXPECT_EQ(j.at("method"), "nc");
  const auto& rounds = j.at("stats").at("rounds");
  ASSERT_GE(rounds.size(), 2u);
  EXPECT_LE(rounds.size(), 3u);
  EXPECT_EQ(rounds[0].at("round"), 0);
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
  const CliRun g = stwo("generate --width 60 --height 60 --bs 8 --aggs 3 --uavs 24 --goals 3 "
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
