// Sweeps: results independent of the thread count, shards + merge equal to
// one run, resumption after an interrupted run, and the statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "csv_testing.hpp"
#include "temp_dir.hpp"
#include "stwo/model/default_scenario.hpp"
#include "stwo/io/files.hpp"
#include "stwo/sweep/sweep.hpp"

using namespace stwo;
namespace fs = std::filesystem;

namespace {

using stwo::test::without_timing;

class Sweep : public stwo_testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    base_ = default_scenario();
    spec_.vary = {parse_vary("uavs=5,9"), parse_vary("rate_mbps=800,1500")};
    spec_.seeds = 2;
    spec_.methods = {Method::Vanilla, Method::Optical, Method::Stwo};
  }
  std::string dir(const std::string& name) const { return path(name).string(); }
  std::string table(const std::string& d, const char* file) const {
    return read_text_file((fs::path(d) / file).string());
  }
  void expect_same_tables(const std::string& a, const std::string& b) const {
    EXPECT_EQ(without_timing(table(a, "runs.csv")), without_timing(table(b, "runs.csv")));
    EXPECT_EQ(without_timing(table(a, "summary.csv")), without_timing(table(b, "summary.csv")));
  }

  Scenario base_;
  SweepSpec spec_;
};

TEST_F(Sweep, JobsEnumerateThePointsTimesSeeds) {
  const auto jobs = sweep_jobs(spec_);
  ASSERT_EQ(jobs.size(), 8u);
  EXPECT_EQ(jobs[0].point, (std::vector<double>{5, 800}));
  EXPECT_EQ(jobs[1].seed, 2);
  EXPECT_EQ(jobs[2].point, (std::vector<double>{5, 1500}));
  EXPECT_EQ(jobs[7].point, (std::vector<double>{9, 1500}));
  const Scenario s = job_scenario(base_, spec_, jobs[7]);
  EXPECT_EQ(s.uavs.size(), 9u);
  for (const auto& u : s.uavs) EXPECT_EQ(u.rate_mbps, 1500.0);
  EXPECT_EQ(s.uav_generator->seed, 2u);
}

TEST_F(Sweep, ResultsDoNotDependOnTheThreadCount) {
  SweepOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const SweepOutcome a = run_sweep(base_, spec_, dir("t1"), one);
  run_sweep(base_, spec_, dir("t2"), two);
  EXPECT_EQ(a.jobs_run, 8);
  expect_same_tables(dir("t1"), dir("t2"));
  // 8 jobs x 3 methods rows plus the header.
  const std::string runs = table(dir("t1"), "runs.csv");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 25);
}

TEST_F(Sweep, ShardsMergedEqualOneRun) {
  SweepOptions whole;
  run_sweep(base_, spec_, dir("whole"), whole);
  std::vector<std::string> shards;
  for (int i = 1; i <= 3; ++i) {
    SweepOptions o;
    o.shard = {i, 3};
    const SweepOutcome out = run_sweep(base_, spec_, dir("shard" + std::to_string(i)), o);
    EXPECT_EQ(out.jobs_total, i == 3 ? 2 : 3);
    shards.push_back(dir("shard" + std::to_string(i)));
  }
  merge_sweeps(shards, dir("merged"));
  expect_same_tables(dir("whole"), dir("merged"));
  // A directory of another sweep is refused.
  SweepSpec other = spec_;
  other.seeds = 1;
  run_sweep(base_, other, dir("other"), whole);
  EXPECT_THROW(merge_sweeps({dir("whole"), dir("other")}, dir("bad")), InputError);
  EXPECT_THROW(run_sweep(base_, other, dir("whole"), whole), InputError);
}

TEST_F(Sweep, ResumingAnInterruptedRunGivesTheSameFiles) {
  SweepOptions o;
  run_sweep(base_, spec_, dir("full"), o);
  // An interrupted run: some jobs finished, one temporary file half-written,
  // no tables yet.
  fs::copy(dir("full"), dir("cut"), fs::copy_options::recursive);
  fs::remove(fs::path(dir("cut")) / "runs.csv");
  fs::remove(fs::path(dir("cut")) / "summary.csv");
  int removed = 0;
  for (const auto& e : fs::directory_iterator(fs::path(dir("cut")) / "jobs"))
    if (removed < 5 && e.path().filename().string() != "job-000000.csv") fs::remove(e.path()), ++removed;
  write_file_atomic((fs::path(dir("cut")) / "jobs" / "job-000003.csv.tmp-999").string(), "3,garbage");
  const SweepOutcome again = run_sweep(base_, spec_, dir("cut"), o);
  EXPECT_EQ(again.jobs_skipped, 8 - removed);
  EXPECT_EQ(again.jobs_run, removed);
  expect_same_tables(dir("full"), dir("cut"));
  EXPECT_FALSE(fs::exists(fs::path(dir("cut")) / "jobs" / "job-000003.csv.tmp-999"));  // leftovers go
}

TEST(SweepStats, HandComputed) {
  const SampleStats s = sample_stats({1, 2, 3, 4});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.sd, std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_NEAR(s.ci95, 3.182 * std::sqrt(5.0 / 3.0) / 2.0, 1e-12);
  const SampleStats one = sample_stats({7});
  EXPECT_EQ(one.mean, 7);
  EXPECT_EQ(one.sd, 0);
  EXPECT_EQ(one.ci95, 0);
  EXPECT_NEAR(student_t975(9), 2.262, 1e-12);
  EXPECT_NEAR(student_t975(40), 2.021, 1e-3);
  EXPECT_NEAR(student_t975(1000), 1.962, 1e-3);
}

TEST_F(Sweep, SummaryRowsAreTheStatisticsOfTheRuns) {
  SweepSpec spec;
  spec.vary = {parse_vary("uavs=6")};
  spec.seeds = 3;
  spec.methods = {Method::Vanilla};
  run_sweep(base_, spec, dir("s"), SweepOptions{});
  std::istringstream runs(table(dir("s"), "runs.csv"));
  std::string line;
  std::getline(runs, line);  // header: job,uavs,seed,method,peak_load,...,avg_length_m is column 10
  std::vector<double> lengths;
  while (std::getline(runs, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (int c = 0; c <= 10; ++c) std::getline(ss, cell, ',');
    lengths.push_back(std::stod(cell));
  }
  ASSERT_EQ(lengths.size(), 3u);
  const double mean = (lengths[0] + lengths[1] + lengths[2]) / 3;
  double ss = 0;
  for (double x : lengths) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / 2);
  const std::string summary = table(dir("s"), "summary.csv");
  std::istringstream in(summary);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::vector<std::string> h, r;
  for (std::stringstream a(header); std::getline(a, line, ',');) h.push_back(line);
  for (std::stringstream b(row); std::getline(b, line, ',');) r.push_back(line);
  ASSERT_EQ(h.size(), r.size());
  auto col = [&](const std::string& name) { return std::stod(r[std::find(h.begin(), h.end(), name) - h.begin()]); };
  EXPECT_EQ(col("n"), 3);
  EXPECT_NEAR(col("avg_length_m_mean"), mean, 1e-9);
  EXPECT_NEAR(col("avg_length_m_sd"), sd, 1e-9);
  EXPECT_NEAR(col("avg_length_m_ci95"), 4.303 * sd / std::sqrt(3.0), 1e-9);
}

TEST(SweepParse, BadVaryAndShard) {
  EXPECT_THROW(parse_vary("speed=1,2"), InputError);
  EXPECT_THROW(parse_vary("uavs="), InputError);
  EXPECT_THROW(parse_vary("uavs"), InputError);
  EXPECT_THROW(parse_vary("uavs=40,x"), InputError);
  EXPECT_THROW(parse_vary("uavs=40.5"), InputError);
  EXPECT_THROW(parse_vary("rate_mbps=0"), InputError);
  EXPECT_THROW(parse_vary("gamma=-1"), InputError);
  EXPECT_EQ(parse_vary("theta=0.5,0.9").values, (std::vector<double>{0.5, 0.9}));
  EXPECT_EQ(parse_shard("2/8").index, 2);
  EXPECT_EQ(parse_shard("2/8").count, 8);
  EXPECT_THROW(parse_shard("0/8"), InputError);
  EXPECT_THROW(parse_shard("9/8"), InputError);
  EXPECT_THROW(parse_shard("2-8"), InputError);
}

}  // namespace
