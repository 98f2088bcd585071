// `stwo check` of a planning-service result (GET /v1/result): its "events"
// replayed in order, each booking checked against the load of the flights
// booked and not cancelled at that moment, each cancellation releasing it.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "stwo/eval/evaluate.hpp"

namespace stwo::service {

// `uavs`: the result's booked flights as result_from_json parsed them;
// `result`: the whole file (for flight_id, cancelled and events). Costs and
// lengths are those of `uavs`, each recomputed under the load its booking saw;
// metrics are the booked flights'. Problems name the event or flight: an
// event of an unknown flight, a booking twice, a cancellation of a flight not
// booked, a flight never booked, a reported cost that is not the path's cost
// at its booking, a serving BS that is not the method's choice, an illegal path.
Evaluation evaluate_events(const World& world, Method method, const std::vector<UavPlan>& uavs,
                           const nlohmann::json& result);

}  // namespace stwo::service
