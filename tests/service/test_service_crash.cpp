// Crash loop (ctest label service-crash): SIGKILL `stwo serve` at random
// moments while a client books flights, restart it on the same DB, and check
// that every acknowledged booking is served unchanged, nothing the client
// never had acknowledged is booked, and the loads and costs are those the
// stored paths give (the result's events replayed).
#include <cstdlib>
#include <map>
#include <random>
#include <set>
#include <thread>

#include "service_test.hpp"
#include "stwo/io/result_io.hpp"
#include "stwo/service/replay.hpp"

namespace stwo_testing {
namespace {

class ServiceCrash : public ServiceTest {};

int rounds() {
  const char* env = std::getenv("STWO_CRASH_ROUNDS");
  return env ? std::max(1, std::atoi(env)) : 50;
}

TEST_F(ServiceCrash, CrashLoopKeepsEveryAcknowledgedBookingAndNothingElse) {
  std::mt19937 rng(12345);
  std::map<std::string, json> acked;    // flight id -> its 201 reply
  std::map<std::string, json> pending;  // flight id -> a body sent without a reply (its key: "key-" + id)
  std::set<std::string> cancelled, maybe_cancelled;
  int next = 0, kills = 0;
  const int total = rounds();
  for (int round = 0; round < total; ++round) {
    serve();
    const std::string at = "round " + std::to_string(round) + ": ";
    // Nothing the client never sent is booked, nothing cancelled is listed.
    for (const auto& f : get("/v1/flights").body["flights"]) {
      const std::string id = f["id"];
      ASSERT_TRUE(acked.count(id) || pending.count(id)) << at << "flight " << id << " was never acknowledged";
      ASSERT_FALSE(cancelled.count(id)) << at << "cancelled flight " << id << " is listed";
    }
    // Every acknowledged flight is served unchanged (a cancellation whose
    // reply was lost has happened or not).
    for (const auto& [id, reply] : acked) {
      if (cancelled.count(id)) continue;
      const Got g = get("/v1/flights/" + id);
      if (maybe_cancelled.count(id) && g.status == 404) {
        cancelled.insert(id);
        continue;
      }
      ASSERT_EQ(g.status, 200) << at << "acknowledged flight " << id << " is gone";
      ASSERT_TRUE(g.body == reply) << at << "flight " << id << " changed";
    }
    maybe_cancelled.clear();
    // What was in flight at the kill, retried with its key: the first reply if
    // it was committed, a fresh booking if not.
    for (const auto& [id, body] : pending) {
      const Got r = post(body, "key-" + id);
      ASSERT_EQ(r.status, 201) << at << r.text;
      acked[id] = r.body;
    }
    pending.clear();
    // A stream of bookings, and now and then a cancellation, until the kill.
    const int port = server_->port();
    std::thread client([&, port, seed = rng()] {
      std::mt19937 r(seed);
      httplib::Client c("127.0.0.1", port);
      c.set_read_timeout(10, 0);
      for (;;) {
        std::string id = "c";  // appended: GCC 12 warns -Wrestrict falsely on "c" + temporary
        id += std::to_string(next++);
        const json body = {
            {"id", id},
            {"start", {20 + 10 * static_cast<int>(r() % 50), 20 + 10 * static_cast<int>(r() % 18)}},  // below B1
            {"goal", {900, 900}},
            {"rate_mbps", 5000 + 1000 * static_cast<int>(r() % 10)}};
        pending[id] = body;
        const auto res =
            c.Post("/v1/flights", httplib::Headers{{"Idempotency-Key", "key-" + id}}, body.dump(), "application/json");
        if (!res || res->status != 201) return;  // killed
        acked[id] = json::parse(res->body);
        pending.erase(id);
        if (r() % 5 != 0) continue;
        maybe_cancelled.insert(id);
        const auto d = c.Delete(("/v1/flights/" + id).c_str());
        if (!d || d->status != 200) return;
        maybe_cancelled.erase(id);
        cancelled.insert(id);
      }
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(rng() % 250));
    ::kill(server_->pid(), SIGKILL);
    server_->wait();
    ++kills;
    client.join();
    client_.reset();
    server_.reset();
  }
  EXPECT_GE(kills, std::min(total, 50));
  // Last start: the loads and each booking's cost are what the stored paths give.
  serve();
  const json result = get("/v1/result").body;
  const stwo::LoadedResult r = stwo::result_from_json(result);
  const stwo::World world(r.scenario);
  const stwo::Evaluation ev = stwo::service::evaluate_events(world, r.method, r.uavs, result);
  ASSERT_TRUE(ev.problems.empty()) << ev.problems.front();
  const auto loads = stwo::link_loads_gbps(world, r.uavs);
  ASSERT_EQ(loads.size(), result["links"].size());
  for (std::size_t l = 0; l < loads.size(); ++l) {
    const auto got = result["links"][l]["load_gbps"].get<std::vector<double>>();
    ASSERT_EQ(got.size(), loads[l].size());
    for (std::size_t t = 0; t < got.size(); ++t) EXPECT_NEAR(got[t], loads[l][t], 1e-9 * std::max(1.0, loads[l][t]));
  }
  EXPECT_GT(r.uavs.size(), 10u) << "the stream booked too little to mean anything";
}

}  // namespace
}  // namespace stwo_testing
