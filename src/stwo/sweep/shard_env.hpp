// `--shard auto`: the shard of a Slurm job-array task (docs/CLI.md).
#pragma once

#include <functional>

#include "stwo/sweep/sweep.hpp"

namespace stwo {

// Reads the environment variable NAME; nullptr when it is unset.
using EnvLookup = std::function<const char*(const char* name)>;

// Shard (ID - MIN) / STEP + 1 of COUNT from SLURM_ARRAY_TASK_ID,
// SLURM_ARRAY_TASK_MIN, SLURM_ARRAY_TASK_COUNT and the optional
// SLURM_ARRAY_TASK_STEP (1 when unset, which gives ID - MIN + 1, docs/CLUSTER.md).
// Throws InputError naming the variable that is missing or malformed, or the
// task that falls outside 1..COUNT (e.g. an array with gaps like --array=1,5).
Shard shard_from_environment(const EnvLookup& lookup);
Shard shard_from_environment();  // the process environment

}  // namespace stwo
