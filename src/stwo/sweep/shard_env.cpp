#include "stwo/sweep/shard_env.hpp"

#include <cerrno>
#include <cstdlib>
#include <string>

namespace stwo {
namespace {

long long integer_variable(const EnvLookup& lookup, const char* name, bool required, long long fallback) {
  const char* text = lookup(name);
  if (text == nullptr || *text == '\0') {
    if (!required) return fallback;
    throw InputError(std::string("--shard auto: ") + name +
                     " is not set (run inside a Slurm job array, or give --shard i/n)");
  }
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text, &end, 10);
  if (errno != 0 || *end != '\0' || v < 0)
    throw InputError(std::string("--shard auto: ") + name + "=\"" + text + "\" is not a non-negative integer");
  return v;
}

}  // namespace

Shard shard_from_environment(const EnvLookup& lookup) {
  const long long id = integer_variable(lookup, "SLURM_ARRAY_TASK_ID", true, 0);
  const long long min = integer_variable(lookup, "SLURM_ARRAY_TASK_MIN", true, 0);
  const long long count = integer_variable(lookup, "SLURM_ARRAY_TASK_COUNT", true, 0);
  const long long step = integer_variable(lookup, "SLURM_ARRAY_TASK_STEP", false, 1);
  const std::string where = "--shard auto: SLURM_ARRAY_TASK_ID=" + std::to_string(id) +
                            ", SLURM_ARRAY_TASK_MIN=" + std::to_string(min) +
                            ", SLURM_ARRAY_TASK_COUNT=" + std::to_string(count);
  if (count < 1 || count > 1'000'000) throw InputError(where + ": the task count must be 1 to 1000000");
  if (step < 1) throw InputError(where + ": SLURM_ARRAY_TASK_STEP must be positive");
  if (id < min || (id - min) % step != 0 || (id - min) / step >= count)
    throw InputError(where +
                     ": the task is not one of MIN, MIN+STEP, ..., so it maps to no shard "
                     "(use an array without gaps, e.g. --array=0-7)");
  return {static_cast<int>((id - min) / step + 1), static_cast<int>(count)};
}

Shard shard_from_environment() {
  return shard_from_environment([](const char* name) -> const char* { return std::getenv(name); });
}

}  // namespace stwo
