// The service's parts in process: request checks, --listen, and the replay of
// a result's events that `stwo check` runs.
#include <gtest/gtest.h>

#include "../temp_dir.hpp"
#include "stwo/model/default_scenario.hpp"
#include "stwo/service/http_server.hpp"
#include "stwo/service/replay.hpp"
#include "stwo/service/request.hpp"
#include "stwo/service/service.hpp"
#include "stwo/io/result_io.hpp"

namespace stwo {
namespace {

using nlohmann::json;
using stwo_testing::TempDirTest;

TEST(ServiceUnits, FlightIdsAndKeys) {
  EXPECT_TRUE(service::valid_flight_id("A-z_0.9"));
  EXPECT_TRUE(service::valid_flight_id(std::string(64, 'a')));
  EXPECT_FALSE(service::valid_flight_id(std::string(65, 'a')));
  EXPECT_FALSE(service::valid_flight_id(""));
  EXPECT_FALSE(service::valid_flight_id("a/b"));
  EXPECT_FALSE(service::valid_flight_id("a b"));
  EXPECT_TRUE(service::valid_idempotency_key("any printable ~ key"));
  EXPECT_FALSE(service::valid_idempotency_key(std::string(129, 'k')));
  EXPECT_FALSE(service::valid_idempotency_key("new\nline"));
}

TEST(ServiceUnits, RequestDefaultsAndSnapping) {
  const World world(default_scenario());
  const auto r = service::parse_flight_request(std::string(R"({"start": [104, 96], "goal": [900, 900]})"), world);
  EXPECT_FALSE(r.id);
  EXPECT_EQ(r.spec.departure, 0);
  EXPECT_EQ(r.spec.rate_mbps, 1000.0);
  EXPECT_EQ(world.snap(r.spec.start), world.node(10, 10));
  EXPECT_THROW(service::parse_flight_request(std::string(R"({"start": [1e400, 0], "goal": [0, 0]})"), world),
               InputError);
  EXPECT_THROW(
      service::parse_flight_request(std::string(R"({"start": [0, 0], "goal": [0, 0], "departure": 100001})"), world),
      InputError);
}

TEST(ServiceUnits, ListenAndLoopback) {
  EXPECT_EQ(service::parse_listen("127.0.0.1:8080").port, 8080);
  EXPECT_EQ(service::parse_listen("[::1]:80").host, "::1");
  EXPECT_THROW(service::parse_listen("8080"), InputError);
  EXPECT_THROW(service::parse_listen("h:99999"), InputError);
  EXPECT_TRUE(service::is_loopback("127.4.5.6"));
  EXPECT_TRUE(service::is_loopback("::1"));
  EXPECT_TRUE(service::is_loopback("localhost"));
  EXPECT_FALSE(service::is_loopback("0.0.0.0"));
  EXPECT_FALSE(service::is_loopback("10.0.0.1"));
  EXPECT_FALSE(service::is_loopback("example.org"));
}

class Replay : public TempDirTest {
 protected:
  // Four flights over the same corridor (each sees the others' load), one cancelled.
  json service_result() {
    service::ServiceConfig c;
    c.db_path = path("db.sqlite").string();
    service::Service s(c);
    for (int k = 0; k < 4; ++k) {
      const auto r = s.book(
          json{{"id", "f" + std::to_string(k)}, {"start", {100, 100}}, {"goal", {900, 900}}, {"rate_mbps", 20000}}
              .dump(),
          "");
      EXPECT_EQ(r.status, 201) << r.body.dump();
    }
    EXPECT_EQ(s.cancel("f1").status, 200);
    EXPECT_EQ(
        s.book(json{{"id", "f4"}, {"start", {100, 100}}, {"goal", {900, 900}}, {"rate_mbps", 20000}}.dump(), "").status,
        201);
    return s.result().body;
  }
  std::vector<std::string> problems(const json& j) {
    const LoadedResult r = result_from_json(j);
    const World world(r.scenario);
    return service::evaluate_events(world, r.method, r.uavs, j).problems;
  }
};

TEST_F(Replay, AcceptsTheServicesResultWithItsCosts) {
  const json j = service_result();
  ASSERT_EQ(j["events"].size(), 6u);
  const LoadedResult r = result_from_json(j);
  const World world(r.scenario);
  const Evaluation ev = service::evaluate_events(world, r.method, r.uavs, j);
  ASSERT_TRUE(ev.problems.empty()) << ev.problems.front();
  for (std::size_t k = 0; k < r.uavs.size(); ++k) EXPECT_EQ(ev.costs[k], r.uavs[k].cost) << k;
  // The loads matter: later flights on the corridor cost more.
  EXPECT_GT(r.uavs[1].cost, r.uavs[0].cost);
  // Without the events (the plain sequential check) the flight booked after
  // the cancelled one would be judged under the wrong load.
  const Evaluation plain = evaluate_plans(world, r.method, r.uavs);
  bool all_same = true;
  for (std::size_t k = 0; k < r.uavs.size(); ++k) all_same = all_same && plain.costs[k] == r.uavs[k].cost;
  EXPECT_FALSE(all_same);
}

TEST_F(Replay, RemovingAnEventFails) {
  const json j = service_result();
  for (std::size_t i = 0; i < j["events"].size(); ++i) {
    json m = j;
    m["events"].erase(i);
    EXPECT_FALSE(problems(m).empty()) << "without events[" << i << "]";
  }
}

TEST_F(Replay, ReorderingEventsFails) {
  const json j = service_result();
  for (std::size_t i = 0; i + 1 < j["events"].size(); ++i) {
    json m = j;
    std::swap(m["events"][i], m["events"][i + 1]);
    EXPECT_FALSE(problems(m).empty()) << "events " << i << " and " << i + 1 << " swapped";
  }
}

TEST_F(Replay, AChangedCostOrAnUnknownFlightFails) {
  const json j = service_result();
  json cost = j;
  cost["uavs"][2]["cost"] = cost["uavs"][2]["cost"].get<double>() + 1.0;
  EXPECT_FALSE(problems(cost).empty());
  json unknown = j;
  unknown["events"].push_back({{"cancel", "zz"}});
  EXPECT_FALSE(problems(unknown).empty());
  json cancelled_cost = j;
  cancelled_cost["cancelled"][0]["cost"] = 1.0;
  EXPECT_FALSE(problems(cancelled_cost).empty());
}

}  // namespace
}  // namespace stwo

namespace stwo {
namespace {

// The kept tables, updated after added and released traffic, give the path
// and cost a fresh search under the same load gives.
TEST(ServiceUnits, KeptTablesAgreeWithAFreshSearchAfterReleases) {
  Scenario s = default_scenario();
  const World world(s);
  LoadState load(world, 40 + s.horizon() + 1);
  SpecPlanner kept(world, Method::Stwo);
  std::vector<UavPlan> booked;
  const double rate = 20000;
  for (int k = 0; k < 12; ++k) {
    // Departures alternate: an update from a late departure leaves the early
    // layers as they were, which after a release would be too high.
    const int departure = (k % 2) * 40;
    const UavSpec spec{k, {100.0 + 20 * (k % 4), 100.0}, {900, 900}, rate, departure};
    const SearchResult r = kept.plan(load, spec);
    const SearchResult fresh = plan_spec(world, Method::Stwo, load, spec);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.cost, fresh.cost) << k;
    EXPECT_EQ(r.nodes, fresh.nodes) << k;
    EXPECT_EQ(r.serving, fresh.serving) << k;
    const int arrival = departure + static_cast<int>(r.nodes.size()) - 1;
    load.add_traffic(departure, r.serving, rate);
    kept.load_changed(arrival + 1);
    if (k % 3 == 2) {  // release the one before
      const UavPlan& p = booked.back();
      load.add_traffic(p.departure, p.serving, -rate);
      kept.load_changed(p.arrival + 1);
      booked.pop_back();
    }
    UavPlan p;
    p.departure = departure;
    p.arrival = arrival;
    p.serving = r.serving;
    booked.push_back(p);
  }
}

// More goals than the kept tables: the least recently used goal's bound and
// table go, and a later booking to it rebuilds them; every booking still
// matches a fresh search under the same load.
TEST(ServiceUnits, KeptBoundsOfMoreGoalsThanTablesAgreeWithAFreshSearch) {
  Scenario s = default_scenario();
  const World world(s);
  LoadState load(world, 20 + s.horizon() + 1);
  SpecPlanner kept(world, Method::Stwo);
  const double rate = 20000;
  for (int k = 0; k < 30; ++k) {
    const int g = k % 10;  // ten goals, two more than the tables kept
    const UavSpec spec{k, {100.0 + 10 * (k % 7), 100.0}, {300.0 + 60 * g, 900.0 - 40 * g}, rate, (k % 3) * 10};
    const SearchResult r = kept.plan(load, spec);
    const SearchResult fresh = plan_spec(world, Method::Stwo, load, spec);
    ASSERT_TRUE(r.found) << k;
    EXPECT_EQ(r.cost, fresh.cost) << k;
    EXPECT_EQ(r.nodes, fresh.nodes) << k;
    load.add_traffic(spec.departure, r.serving, rate);
    kept.load_changed(spec.departure + static_cast<int>(r.nodes.size()));
  }
}

// The caller may replace its LoadState (a longer one) and report a change
// before the next search: the kept bounds must not touch the old one (the
// sanitized suite catches a read of it) and serve the new one exactly.
TEST(ServiceUnits, KeptBoundsFollowAReplacedLoadState) {
  Scenario s = default_scenario();
  const World world(s);
  SpecPlanner kept(world, Method::Stwo);
  const UavSpec first{0, {100.0, 100.0}, {900, 900}, 20000, 0};
  auto load = std::make_unique<LoadState>(world, s.horizon() + 1);
  const SearchResult r = kept.plan(*load, first);
  ASSERT_TRUE(r.found);
  load = std::make_unique<LoadState>(world, 30 + s.horizon() + 1);  // the old one is gone
  load->add_traffic(first.departure, r.serving, first.rate_mbps);
  kept.load_changed(static_cast<int>(r.nodes.size()));
  const UavSpec second{1, {120.0, 100.0}, {900, 900}, 20000, 30};
  const SearchResult again = kept.plan(*load, second);
  const SearchResult fresh = plan_spec(world, Method::Stwo, *load, second);
  ASSERT_TRUE(again.found);
  EXPECT_EQ(again.cost, fresh.cost);
  EXPECT_EQ(again.nodes, fresh.nodes);
}

}  // namespace
}  // namespace stwo
