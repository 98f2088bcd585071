// Sweeps through the real binary: bad --vary refused before any run, an
// unplannable point writes nothing, a killed sweep resumes to the same files,
// a scenario's own UAVs are kept, and the figure script draws every panel.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"
#include "csv_testing.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using stwo_testing::CliRun;
using stwo_testing::slurp;

class CliSweep : public stwo_testing::CliFixture {};

TEST_F(CliSweep, BadVaryIsRefusedBeforeAnyRun) {
  const std::pair<const char*, const char*> cases[] = {
      {"--vary speed=1,2", "unknown parameter \"speed\""},
      {"--vary uavs=", "the list of values is empty"},
      {"--vary rate_mbps=fast", "\"fast\" is not a number"},
      {"--vary uavs=10,12.5", "uavs takes positive integers"},
      {"--vary uavs=10 --shard 3/2", "--shard 3/2"},
      {"--vary uavs=10 --methods stwo,astar", "unknown method \"astar\""},
      {"--vary uavs=10 --vary uavs=20", "--vary uavs is given twice"}};
  for (const auto& [args, needle] : cases) {
    const CliRun r = stwo(std::string("sweep ") + args + " --out sw");
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(path("sw"))) << args;
  }
}

TEST_F(CliSweep, SweepWithAnUnplannablePointWritesNothing) {
  const CliRun r = stwo("sweep --vary horizon=400,5 --out sw");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("job 1 (horizon=5, seed 1): uavs[0] (id 0): its goal needs at least"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(path("sw")));
}

TEST_F(CliSweep, KilledSweepResumesToTheSameFiles) {
  const std::string sweep = "sweep --vary uavs=30,60 --seeds 4 --methods vanilla,stwo --threads 2";
  ASSERT_EQ(stwo(sweep + " --out clean").status, 0);
  // Killed part-way (or, on a fast machine, finished): a rerun completes it.
  stwo("--version");  // warm the binary
  const std::string kill = std::string("cd '") + dir_.string() + "' && timeout -s KILL 0.4 '" + STWO_BINARY + "' " +
                           sweep + " --out cut >/dev/null 2>&1";
  (void)std::system(kill.c_str());
  const CliRun again = stwo(sweep + " --out cut");
  ASSERT_EQ(again.status, 0) << again.err;
  auto strip = [&](const fs::path& p) { return stwo::test::without_timing(slurp(p)); };
  EXPECT_EQ(strip(path("clean") / "runs.csv"), strip(path("cut") / "runs.csv"));
  EXPECT_EQ(strip(path("clean") / "summary.csv"), strip(path("cut") / "summary.csv"));
  // merge of the one directory reproduces it too.
  const CliRun merged = stwo("merge cut --out merged");
  ASSERT_EQ(merged.status, 0);
  EXPECT_EQ(merged.err.find("warning"), std::string::npos) << merged.err;
  EXPECT_EQ(strip(path("clean") / "summary.csv"), strip(path("merged") / "summary.csv"));
}

TEST_F(CliSweep, SweepKeepsAScenariosOwnUavsUnlessSeedsVary) {
  // A hand-made scenario: 3 UAVs, one at 5000 Mbps.
  ASSERT_EQ(stwo("scenario --uavs 3 --out s.json").status, 0);
  json s = json::parse(slurp(path("s.json")));
  s["uavs"][1]["rate_mbps"] = 5000;
  write("s.json", s.dump());
  ASSERT_EQ(stwo("sweep --scenario s.json --vary gamma=900,1800 --methods vanilla --out own").status, 0);
  const CliRun c = stwo("compare --scenario s.json --methods vanilla --format json");
  const json j = json::parse(c.out);
  const std::string runs = slurp(path("own") / "runs.csv");
  EXPECT_NE(runs.find(json(j["results"][0]["metrics"]["peak_load"].get<double>()).dump()), std::string::npos)
      << "the sweep should plan the file's own 3 UAVs: " << runs;
  // --seed S with --seeds K draws seeds S..S+K-1.
  ASSERT_EQ(stwo("sweep --vary uavs=5 --seed 7 --seeds 2 --methods vanilla --out seeded").status, 0);
  const std::string seeded = slurp(path("seeded") / "runs.csv");
  EXPECT_NE(seeded.find(",5,7,vanilla,"), std::string::npos) << seeded;
  EXPECT_NE(seeded.find(",5,8,vanilla,"), std::string::npos) << seeded;
  // Merging an incomplete set of shards warns.
  ASSERT_EQ(stwo("sweep --vary uavs=5,6 --methods vanilla --shard 1/2 --out sh1").status, 0);
  const CliRun m = stwo("merge sh1 --out part --allow-missing");
  EXPECT_EQ(m.status, 0);
  EXPECT_NE(m.err.find("warning: the merged sweep lacks 1 job (1)"), std::string::npos) << m.err;
}

TEST_F(CliSweep, FigureScriptDrawsEveryPanelFromASmallSweep) {
  ASSERT_EQ(stwo("sweep --vary uavs=4,8 --seeds 2 --out rep/uavs").status, 0);
  ASSERT_EQ(stwo("sweep --vary rate_mbps=500,1500 --uavs 6 --seeds 2 --out rep/rate").status, 0);
  ASSERT_EQ(stwo("sweep --vary agg_core_gbps=50,100 --uavs 6 --seeds 2 --out rep/capacity").status, 0);
  ASSERT_EQ(stwo("sweep --vary uavs=10 --seeds 2 --out rep/ablation").status, 0);
  const CliRun methods = stwo("methods --format json");
  ASSERT_EQ(methods.status, 0) << methods.err;
  std::ofstream(path("rep") / "methods.json") << methods.out;
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = "'" + python + "' '" STWO_TOOLS_DIR "/report.py' '" + path("rep").string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* fig : {"fig2a", "fig2b", "fig2c", "fig2d", "fig3a", "fig3b", "fig4a", "fig4b"}) {
    const std::string png = slurp(path("rep") / (std::string(fig) + ".png"));
    ASSERT_GT(png.size(), 1000u) << fig;
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << fig;
    const std::string svg = slurp(path("rep") / (std::string(fig) + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << fig;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << fig;
  }
  const std::string report = slurp(path("rep") / "REPORT.md");
  EXPECT_NE(report.find("## Table II: ours beside the paper"), std::string::npos);
  EXPECT_NE(report.find("`fig4b.png` / `fig4b.svg`"), std::string::npos);
}

}  // namespace
