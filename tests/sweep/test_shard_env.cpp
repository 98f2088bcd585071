// `--shard auto`: the shard of a Slurm job-array task from its variables.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "stwo/sweep/shard_env.hpp"

namespace {

using stwo::InputError;
using stwo::Shard;
using stwo::shard_from_environment;

Shard shard_of(const std::map<std::string, std::string>& env) {
  return shard_from_environment([&](const char* name) -> const char* {
    auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  });
}

std::string error_of(const std::map<std::string, std::string>& env) {
  try {
    shard_of(env);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ShardFromEnvironment, IsIdMinusMinPlusOneOfCount) {
  // --array=0-15: tasks 0..15 are shards 1..16 of 16.
  for (int id = 0; id < 16; ++id) {
    const Shard s = shard_of(
        {{"SLURM_ARRAY_TASK_ID", std::to_string(id)}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_COUNT", "16"}});
    EXPECT_EQ(s.index, id + 1);
    EXPECT_EQ(s.count, 16);
  }
  // --array=5-7
  const Shard s =
      shard_of({{"SLURM_ARRAY_TASK_ID", "7"}, {"SLURM_ARRAY_TASK_MIN", "5"}, {"SLURM_ARRAY_TASK_COUNT", "3"}});
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 3);
}

TEST(ShardFromEnvironment, FollowsTheArraysStep) {
  // --array=10-16:3 -> tasks 10, 13, 16.
  const Shard s = shard_of({{"SLURM_ARRAY_TASK_ID", "13"},
                            {"SLURM_ARRAY_TASK_MIN", "10"},
                            {"SLURM_ARRAY_TASK_COUNT", "3"},
                            {"SLURM_ARRAY_TASK_STEP", "3"}});
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 3);
}

TEST(ShardFromEnvironment, NamesTheMissingOrBadVariable) {
  EXPECT_NE(error_of({}).find("SLURM_ARRAY_TASK_ID is not set"), std::string::npos) << error_of({});
  const std::string no_min = error_of({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "2"}});
  EXPECT_NE(no_min.find("SLURM_ARRAY_TASK_MIN is not set"), std::string::npos) << no_min;
  const std::string no_count = error_of({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "1"}});
  EXPECT_NE(no_count.find("SLURM_ARRAY_TASK_COUNT is not set"), std::string::npos) << no_count;
  const std::string bad =
      error_of({{"SLURM_ARRAY_TASK_ID", "x1"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "2"}});
  EXPECT_NE(bad.find("SLURM_ARRAY_TASK_ID=\"x1\" is not a non-negative integer"), std::string::npos) << bad;
}

TEST(ShardFromEnvironment, RefusesATaskOutsideTheArray) {
  // --array=1,5 gives MIN 1, COUNT 2: task 5 maps to no shard of 2.
  const std::string gap =
      error_of({{"SLURM_ARRAY_TASK_ID", "5"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "2"}});
  EXPECT_NE(gap.find("maps to no shard"), std::string::npos) << gap;
  EXPECT_THROW(shard_of({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "2"}}),
               InputError);
  EXPECT_THROW(shard_of({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "0"}}),
               InputError);
}

}  // namespace
