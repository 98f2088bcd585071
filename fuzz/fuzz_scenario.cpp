// libFuzzer harness (a): scenario files. Parse, resolve the UAVs, compile the
// World, validate the UAVs; small accepted scenarios are then planned with
// Vanilla and STWO and their results re-evaluated as `stwo check` does.
#include <cstddef>
#include <cstdint>

#include "fuzz_common.hpp"
#include "stwo/io/scenario_io.hpp"
#include "stwo/model/generator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stwo;
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    Scenario s = scenario_from_json(j);
    if (!fuzz::cheap_to_build(s)) return 0;
    if (s.uavs.empty() && s.uav_generator && s.uav_generator->count > 16) return 0;
    resolve_uavs(s);
    const World world(s);
    validate_uavs(world);
    check_plannable(world);
    if (!fuzz::cheap_to_plan(world)) return 0;
    fuzz::plan_and_check(world, Method::Vanilla);
    fuzz::plan_and_check(world, Method::Stwo);
  } catch (const InputError&) {
    // A clean refusal: what bad input should get.
  }
  return 0;
}
