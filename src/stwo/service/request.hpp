// The planning service's request checks: a booking body (POST /v1/flights),
// flight ids and Idempotency-Key headers. Each refusal is an InputError whose
// message names the field; the service answers it with 400.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "stwo/model/world.hpp"

namespace stwo::service {

// Latest departure step a booking may ask for: the load arrays span every
// booked step, so one far-off booking must not make them huge.
inline constexpr int kMaxDeparture = 100'000;

struct FlightRequest {
  std::optional<std::string> id;
  UavSpec spec;  // id 0; start, goal, rate, departure
};

// 1-64 characters of [A-Za-z0-9._-].
bool valid_flight_id(const std::string& id);
// 1-128 printable ASCII characters.
bool valid_idempotency_key(const std::string& key);

// Parses a booking body: {"id"?, "start": [x, y], "goal": [x, y],
// "departure"?: t, "rate_mbps"?: r}; the rate defaults to
// uav_generator.rate_mbps, else it is required. Checks what the scenario's own
// rules check for its UAVs (on the grid, not no-fly, not a coverage hole,
// rate > 0, departure >= 0) against `world`. Unknown fields are refused.
FlightRequest parse_flight_request(const nlohmann::json& body, const World& world);
// The same from the body's text (malformed JSON names the position).
FlightRequest parse_flight_request(const std::string& text, const World& world);

}  // namespace stwo::service
