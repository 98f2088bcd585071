// `stwo sweep --shard auto` through the real binary: the Slurm variables pick
// the same jobs as the explicit shard, and their absence is one clear error.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_fixture.hpp"
#include "csv_testing.hpp"

namespace fs = std::filesystem;

namespace {

using stwo_testing::slurp;

class CliShardAuto : public stwo_testing::CliFixture {
 protected:
  // Runs the binary with `env` ("NAME=value ...", passed through env(1)) and
  // every SLURM_ARRAY_* variable of the test's own environment removed.
  int stwo(const std::string& env, const std::string& args, std::string* err = nullptr) {
    const stwo_testing::CliRun r = shell(
        "env -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_MIN -u SLURM_ARRAY_TASK_COUNT "
        "-u SLURM_ARRAY_TASK_STEP " +
        env + " '" + STWO_BINARY + "' " + args);
    if (err) *err = r.err;
    return r.status;
  }
};

const char* kSweep = "sweep --vary uavs=3,4,5 --methods vanilla,signal --threads 1";

TEST_F(CliShardAuto, PicksTheSameJobsAsTheExplicitShard) {
  // Task 8 of --array=6-8 is shard 3/3.
  ASSERT_EQ(stwo("SLURM_ARRAY_TASK_ID=8 SLURM_ARRAY_TASK_MIN=6 SLURM_ARRAY_TASK_COUNT=3",
                 std::string(kSweep) + " --shard auto --out auto"),
            0);
  ASSERT_EQ(stwo("", std::string(kSweep) + " --shard 3/3 --out explicit"), 0);
  const std::string a = slurp(dir_ / "auto" / "runs.csv"), b = slurp(dir_ / "explicit" / "runs.csv");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(stwo::test::without_timing(a), stwo::test::without_timing(b));
  EXPECT_TRUE(fs::exists(dir_ / "auto" / "jobs" / "job-000002.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "auto" / "jobs" / "job-000000.csv"));
}

TEST_F(CliShardAuto, NamesTheMissingVariableAndWritesNothing) {
  std::string err;
  EXPECT_EQ(stwo("", std::string(kSweep) + " --shard auto --out none", &err), 2);
  EXPECT_NE(err.find("--shard auto: SLURM_ARRAY_TASK_ID is not set"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "none"));
  EXPECT_EQ(
      stwo("SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_MIN=1", std::string(kSweep) + " --shard auto --out none", &err), 2);
  EXPECT_NE(err.find("SLURM_ARRAY_TASK_COUNT is not set"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "none"));
}

}  // namespace
