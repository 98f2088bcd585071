// libFuzzer harness (b): result files through what `stwo check` does:
// result_from_json, the World of the embedded scenario, evaluate_plans and the
// comparison of reported against recomputed values.
#include <cstddef>
#include <cstdint>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stwo;
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    const LoadedResult r = result_from_json(j);
    if (!fuzz::cheap_to_build(r.scenario) || r.uavs.size() > 16) return 0;
    (void)fuzz::recheck(r);  // any answer is fine; crashes and UB are not
  } catch (const InputError&) {
  }
  return 0;
}
