// The planning service (`stwo serve`) without its HTTP layer: bookings planned
// one at a time against the load of every flight still booked (the paper's
// sequential update), cancellations that release it, and durable state in a
// Store. Every method is safe to call from several threads: one mutex orders
// them, so planning is strictly sequential.
#pragma once

#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "stwo/model/optical.hpp"
#include "stwo/model/world.hpp"
#include "stwo/search/spec_planner.hpp"
#include "stwo/service/store.hpp"

namespace stwo::service {

inline constexpr const char* kServiceSchema = "stwo.service/1";

struct Reply {
  int status = 200;
  nlohmann::json body;
};

// What `stwo serve` asks for; unset scenario/method: the DB's (or, for a new
// DB, the embedded scenario and stwo).
struct ServiceConfig {
  std::string db_path = "stwo-state.sqlite";
  std::optional<Scenario> scenario;
  std::optional<Method> method;
  std::string scenario_label = "--scenario";  // how refusals name the given scenario
};

class Service {
 public:
  // Opens the DB and rebuilds the load from its events. Throws InputError (one
  // line) when the DB's world or method differs from the given one.
  explicit Service(const ServiceConfig& config);

  Method method() const { return method_; }
  const World& world() const { return *world_; }

  Reply health();
  // POST /v1/flights; `key` empty when no Idempotency-Key header was sent.
  Reply book(const std::string& body_text, const std::string& key);
  Reply list();
  Reply get(const std::string& id);
  Reply cancel(const std::string& id);
  Reply result();  // stwo.result/1 with flight_id, cancelled and events
  Reply metrics();
  // Steps from <= t < to; -1: unbounded.
  Reply link(const std::string& name, long long from, long long to);
  // The `stwo report` page of the booked flights.
  std::string report_page();

 private:
  struct Flight {
    std::string id;
    UavPlan plan;
    nlohmann::json reply;  // what POST answered, and GET answers
    bool cancelled = false;
  };
  // A booking request waiting for the thread that plans and commits the
  // queue (group commit: one transaction for every booking queued meanwhile).
  struct Request {
    const std::string* body;
    const std::string* key;
    Reply reply;
    bool staged = false;  // its 201 awaits the batch's commit
    bool done = false;
  };
  // Under the mutex (or in the constructor):
  void run_batch();
  Reply book_one(Request& q, std::vector<Store::Booking>& staged);
  void replay_store();
  void add_flight(const std::string& id, UavPlan plan, nlohmann::json reply);
  void release(const std::string& id);
  // Load arrays for every step of every booking so far and of `departure`.
  void ensure_steps(int departure);
  nlohmann::json flight_json(const std::string& id, const UavPlan& p) const;
  nlohmann::json result_locked() const;
  nlohmann::json compute_metrics_json() const;
  // The booked (or the cancelled) flights in booking order, id = position.
  std::vector<UavPlan> plans(bool cancelled) const;
  std::size_t booked_count() const;
  std::string fresh_id();

  std::mutex mutex_;
  std::mutex queue_mutex_;
  std::vector<Request*> queue_;
  std::unique_ptr<Store> store_;
  std::unique_ptr<World> world_;
  Method method_ = Method::Stwo;
  std::unique_ptr<LoadState> load_;
  std::unique_ptr<SpecPlanner> planner_;  // each goal's bound and table, kept up to date
  int latest_departure_ = 0;              // of every booking so far, cancelled ones too
  std::vector<Flight> flights_;           // booking order
  std::unordered_map<std::string, std::size_t> by_id_;
  std::vector<std::pair<bool, std::string>> events_;  // (booking?, flight id)
  long long next_id_ = 1;
};

// The world part of a scenario (everything but uavs and uav_generator), as JSON.
nlohmann::json world_json(const Scenario& s);

}  // namespace stwo::service
