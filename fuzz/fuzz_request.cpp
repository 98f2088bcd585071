// libFuzzer harness (d): the planning service's booking bodies (POST
// /v1/flights) through parse_flight_request against the embedded scenario.
// A refusal must be an InputError naming a field; an accepted request must
// name a passable start and goal on the grid, a rate > 0 and a departure in range.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "stwo/model/default_scenario.hpp"
#include "stwo/service/request.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stwo;
  static const World world(default_scenario());
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const service::FlightRequest r = service::parse_flight_request(text, world);
    const int start = world.snap(r.spec.start), goal = world.snap(r.spec.goal);
    if (start < 0 || goal < 0 || !world.passable(start) || !world.passable(goal))
      fuzz::violated("accepted a start or goal off the grid or not passable");
    if (!(r.spec.rate_mbps > 0) || !std::isfinite(r.spec.rate_mbps)) fuzz::violated("accepted a bad rate");
    if (r.spec.departure < 0 || r.spec.departure > service::kMaxDeparture) fuzz::violated("accepted a bad departure");
    if (r.id && !service::valid_flight_id(*r.id)) fuzz::violated("accepted a bad id");
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.find(": ") == std::string::npos) fuzz::violated("a refusal that names no field: " + what);
  }
  return 0;
}
