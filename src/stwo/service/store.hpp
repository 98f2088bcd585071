// The planning service's durable state in one SQLite file (WAL, synchronous
// FULL): the scenario and method it serves, every booking and cancellation in
// order, and the idempotency keys with their replies. Every change is one
// transaction, committed before the service replies.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace stwo::service {

class Store {
 public:
  // Opens (or creates) the file and takes it for this process alone: a second
  // `stwo serve` on the same file is refused. Throws InputError naming the file.
  explicit Store(const std::string& path);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  struct Meta {
    std::string scenario_json;
    std::string method;
  };
  // The scenario and method of an initialised file; nullopt for a new one.
  std::optional<Meta> meta() const;
  void init(const Meta& meta);

  struct Event {
    std::int64_t seq = 0;
    bool booking = true;  // false: a cancellation
    std::string flight_id;
    std::string flight_json;  // bookings: the flight as replied (rate included)
  };
  std::vector<Event> events() const;

  struct Idempotent {
    std::string body;  // the request body, canonical JSON
    int status = 0;
    std::string reply;
  };
  std::optional<Idempotent> idempotent(const std::string& key) const;

  // Bookings committed together in one transaction (group commit), in order.
  struct Booking {
    std::string flight_id;
    std::string flight_json;
    std::string key;  // empty: no idempotency key
    Idempotent reply;
  };
  void book(const std::vector<Booking>& bookings);
  // One transaction.
  void cancel(const std::string& flight_id);

  const std::string& path() const { return path_; }

 private:
  void exec(const char* sql) const;
  std::string path_;
  sqlite3* db_ = nullptr;
};

}  // namespace stwo::service
