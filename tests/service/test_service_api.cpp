// `stwo serve` through HTTP: statuses, idempotency, restarts, durability and
// equality with `stwo plan` (each test runs its own server on a free port).
#include <fstream>
#include <thread>

#include "stwo/io/result_io.hpp"
#include "stwo/service/replay.hpp"

#include "service_test.hpp"

namespace stwo_testing {
namespace {

class ServiceApi : public ServiceTest {};

const json kFlight = {{"start", {100, 100}}, {"goal", {900, 900}}};

json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

TEST_F(ServiceApi, HealthNamesSchemaMethodAndFlights) {
  serve();
  const Got h = get("/v1/health");
  ASSERT_EQ(h.status, 200) << h.text;
  EXPECT_EQ(h.body["schema"], "stwo.service/1");
  EXPECT_EQ(h.body["status"], "ok");
  EXPECT_EQ(h.body["flights"], 0);  // a scenario's own uavs are not booked
  EXPECT_EQ(h.body["method"], "stwo");
}

TEST_F(ServiceApi, BookGetListCancel) {
  serve();
  const Got b = post(json{{"id", "alpha.1"}, {"start", {100, 100}}, {"goal", {900, 900}}, {"departure", 3}});
  ASSERT_EQ(b.status, 201) << b.text;
  for (const char* k : {"id", "departure", "arrival", "path", "serving_bs", "rsrp_dbm", "length_m", "cost"})
    EXPECT_TRUE(b.body.contains(k)) << k;
  EXPECT_EQ(b.body["id"], "alpha.1");
  EXPECT_EQ(b.body["departure"], 3);
  EXPECT_EQ(b.body["rate_mbps"], 1000.0);  // uav_generator.rate_mbps
  EXPECT_EQ(b.body["path"].front(), json({10, 10}));
  EXPECT_EQ(b.body["path"].back(), json({90, 90}));
  EXPECT_EQ(b.body["arrival"].get<int>() - 3 + 1, static_cast<int>(b.body["path"].size()));
  const Got assigned = post(kFlight);
  ASSERT_EQ(assigned.status, 201) << assigned.text;
  const std::string id2 = assigned.body["id"];
  EXPECT_FALSE(id2.empty());
  EXPECT_TRUE(get("/v1/flights/alpha.1").body == b.body);
  const Got list = get("/v1/flights");
  ASSERT_EQ(list.body["flights"].size(), 2u);
  EXPECT_EQ(list.body["flights"][0], json({{"id", "alpha.1"}, {"departure", 3}, {"arrival", b.body["arrival"]}}));
  EXPECT_EQ(list.body["flights"][1]["id"], id2);
  EXPECT_EQ(del("/v1/flights/alpha.1").status, 200);
  EXPECT_EQ(get("/v1/flights/alpha.1").status, 404);
  EXPECT_EQ(del("/v1/flights/alpha.1").status, 404);
  EXPECT_EQ(get("/v1/flights/nope").status, 404);
  EXPECT_EQ(get("/v1/flights").body["flights"].size(), 1u);
  // A cancelled id stays in use.
  const Got again = post(json{{"id", "alpha.1"}, {"start", {100, 100}}, {"goal", {900, 900}}});
  EXPECT_EQ(again.status, 409) << again.text;
  EXPECT_NE(again.body["error"].get<std::string>().find("id"), std::string::npos);
  EXPECT_EQ(get("/v1/health").body["flights"], 1);
  EXPECT_EQ(get("/v1/nothing").status, 404);
}

TEST_F(ServiceApi, BadBodiesAre400NamingTheField) {
  serve();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{not json", "(body)"},
      {"[1, 2]", "(body)"},
      {R"({"goal": [900, 900]})", "start"},
      {R"({"start": [100, 100]})", "goal"},
      {R"({"start": [100], "goal": [900, 900]})", "start"},
      {R"({"start": [5000, 100], "goal": [900, 900]})", "start"},
      {R"({"start": [-20, 100], "goal": [900, 900]})", "start"},
      {R"({"start": [350, 250], "goal": [900, 900]})", "start"},  // inside building B1 (150 m tall)
      {R"({"start": [100, 100], "goal": [350, 250]})", "goal"},
      {R"({"start": [100, 100], "goal": [900, 900], "rate_mbps": 0})", "rate_mbps"},
      {R"({"start": [100, 100], "goal": [900, 900], "rate_mbps": "fast"})", "rate_mbps"},
      {R"({"start": [100, 100], "goal": [900, 900], "departure": -1})", "departure"},
      {R"({"start": [100, 100], "goal": [900, 900], "departure": 1.5})", "departure"},
      {R"({"start": [100, 100], "goal": [900, 900], "id": "a b"})", "id"},
      {R"({"start": [100, 100], "goal": [900, 900], "id": ""})", "id"},
      {R"({"start": [100, 100], "goal": [900, 900], "id": 7})", "id"},
      {R"({"start": [100, 100], "goal": [900, 900], "rate": 5})", "rate_mbps"},  // typo hint
  };
  for (const auto& [body, field] : cases) {
    const Got r = post_text(body);
    EXPECT_EQ(r.status, 400) << body << " -> " << r.text;
    ASSERT_TRUE(r.body.contains("error")) << body;
    EXPECT_NE(r.body["error"].get<std::string>().find(field), std::string::npos) << body << " -> " << r.text;
  }
  const std::string long_id(65, 'x');
  EXPECT_EQ(post(json{{"id", long_id}, {"start", {100, 100}}, {"goal", {900, 900}}}).status, 400);
  EXPECT_EQ(post(json{{"id", std::string(64, 'x')}, {"start", {100, 100}}, {"goal", {900, 900}}}).status, 201);
  EXPECT_EQ(get("/v1/health").body["flights"], 1);  // nothing booked on a 4xx
}

TEST_F(ServiceApi, IdempotencyKeys) {
  serve();
  const Got first = post(kFlight, "key-1");
  ASSERT_EQ(first.status, 201) << first.text;
  const Got retry = post(kFlight, "key-1");
  EXPECT_EQ(retry.status, 201);
  EXPECT_TRUE(retry.body == first.body);  // the first reply, not a second booking
  EXPECT_EQ(get("/v1/health").body["flights"], 1);
  const Got other = post(json{{"start", {120, 100}}, {"goal", {900, 900}}}, "key-1");
  EXPECT_EQ(other.status, 409) << other.text;
  EXPECT_NE(other.body["error"].get<std::string>().find("Idempotency-Key"), std::string::npos);
  EXPECT_EQ(post(kFlight, std::string(129, 'k')).status, 400);
  EXPECT_EQ(post(kFlight, "tab\there").status, 400);
  // A refused request stores no key.
  EXPECT_EQ(post(json{{"start", {100, 100}}}, "key-2").status, 400);
  EXPECT_EQ(post(kFlight, "key-2").status, 201);
  EXPECT_EQ(get("/v1/health").body["flights"], 2);
}

TEST_F(ServiceApi, NoPathWithinTheHorizonIs422) {
  ASSERT_EQ(run_stwo({"scenario", "--out", path("default.json").string()}, path("e").string()).first, 0);
  json s = read_json(path("default.json"));
  s["motion"]["horizon"] = 5;  // too short for the scenario's own uavs too, which are not booked
  write("short.json", s.dump());
  serve({"--scenario", path("short.json").string()});
  const Got r = post(kFlight);
  EXPECT_EQ(r.status, 422) << r.text;
  EXPECT_TRUE(r.body.contains("error"));
  EXPECT_EQ(post(json{{"start", {880, 880}}, {"goal", {900, 900}}}).status, 201);  // 2 steps fit
  EXPECT_EQ(get("/v1/health").body["flights"], 1);
}

TEST_F(ServiceApi, BodyOverTheLimitIs413) {
  serve({"--max-body-kb", "1"});
  json big = kFlight;
  big["id"] = "x";
  const std::string text =
      big.dump().substr(0, big.dump().size() - 1) + ", \"pad\": \"" + std::string(2000, 'p') + "\"}";
  EXPECT_EQ(post_text(text).status, 413);
  EXPECT_EQ(post(kFlight).status, 201);
}

TEST_F(ServiceApi, TokenGuardsEverythingButHealth) {
  const auto refused = run_stwo({"serve", "--db", db(), "--listen", "0.0.0.0:0"}, path("e1").string());
  EXPECT_EQ(refused.first, 2);
  EXPECT_NE(refused.second.find("--token-file"), std::string::npos) << refused.second;
  write("token", "  s3cret-token\n");
  serve({"--token-file", path("token").string()});
  EXPECT_EQ(get("/v1/health").status, 200);
  EXPECT_EQ(get("/v1/flights").status, 401);
  EXPECT_EQ(post(kFlight).status, 401);
  http().set_bearer_token_auth("wrong");
  EXPECT_EQ(get("/v1/flights").status, 401);
  http().set_bearer_token_auth("s3cret-token");
  EXPECT_EQ(get("/v1/flights").status, 200);
  EXPECT_EQ(post(kFlight).status, 201);
}

TEST_F(ServiceApi, SigtermExitsZeroAndStateSurvivesARestart) {
  serve();
  std::vector<json> booked;
  for (int k = 0; k < 4; ++k) {
    std::string key = "k";  // appended: GCC 12 warns -Wrestrict falsely on "k" + temporary
    key += std::to_string(k);
    const Got b = post(json{{"start", {100 + 40 * k, 100}}, {"goal", {900, 900}}, {"rate_mbps", 2500}}, key);
    ASSERT_EQ(b.status, 201) << b.text;
    booked.push_back(b.body);
  }
  ASSERT_EQ(del("/v1/flights/" + booked[1]["id"].get<std::string>()).status, 200);
  const json result = get("/v1/result").body;
  EXPECT_EQ(stop(SIGTERM), 0);
  serve();
  EXPECT_EQ(get("/v1/health").body["flights"], 3);
  for (int k : {0, 2, 3}) EXPECT_TRUE(get("/v1/flights/" + booked[k]["id"].get<std::string>()).body == booked[k]) << k;
  EXPECT_EQ(get("/v1/flights/" + booked[1]["id"].get<std::string>()).status, 404);
  EXPECT_TRUE(get("/v1/result").body == result) << "the result changed across the restart";
  // The retry after the restart answers the first reply without planning again.
  const Got retry = post(json{{"start", {100, 100}}, {"goal", {900, 900}}, {"rate_mbps", 2500}}, "k0");
  EXPECT_EQ(retry.status, 201);
  EXPECT_TRUE(retry.body == booked[0]);
  EXPECT_EQ(get("/v1/health").body["flights"], 3);
  EXPECT_EQ(stop(SIGINT), 0);
}

TEST_F(ServiceApi, RestartWithAnotherWorldOrMethodIsRefused) {
  serve();
  ASSERT_EQ(post(kFlight).status, 201);
  stop();
  auto one_line = [](const std::string& e) { return std::count(e.begin(), e.end(), '\n') == 1; };
  const auto method =
      run_stwo({"serve", "--db", db(), "--method", "vanilla", "--listen", "127.0.0.1:0"}, path("e1").string());
  EXPECT_EQ(method.first, 1);
  EXPECT_NE(method.second.find("--method"), std::string::npos) << method.second;
  EXPECT_TRUE(one_line(method.second)) << method.second;
  ASSERT_EQ(
      run_stwo({"scenario", "--bs-agg-gbps", "40", "--out", path("other.json").string()}, path("e2").string()).first,
      0);
  const auto world =
      run_stwo({"serve", "--db", db(), "--scenario", path("other.json").string(), "--listen", "127.0.0.1:0"},
               path("e3").string());
  EXPECT_EQ(world.first, 1);
  EXPECT_NE(world.second.find("--scenario"), std::string::npos) << world.second;
  EXPECT_NE(world.second.find("links"), std::string::npos) << world.second;
  EXPECT_TRUE(one_line(world.second)) << world.second;
  // Other UAVs, same world: served (the scenario's uavs are never booked).
  ASSERT_EQ(run_stwo({"scenario", "--uavs", "7", "--out", path("same.json").string()}, path("e4").string()).first, 0);
  serve({"--scenario", path("same.json").string(), "--method", "stwo"});
  EXPECT_EQ(get("/v1/health").body["flights"], 1);
}

TEST_F(ServiceApi, ResultMetricsLinksAndReportPage) {
  serve();
  for (int k = 0; k < 3; ++k) ASSERT_EQ(post(json{{"start", {100 + 30 * k, 60}}, {"goal", {900, 900}}}).status, 201);
  const Got r = get("/v1/result");
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(r.body["schema"], "stwo.result/1");
  ASSERT_EQ(r.body["uavs"].size(), 3u);
  EXPECT_EQ(r.body["uavs"][2]["id"], 2);
  EXPECT_EQ(r.body["uavs"][2]["flight_id"], get("/v1/flights").body["flights"][2]["id"]);
  EXPECT_EQ(r.body["events"].size(), 3u);
  EXPECT_EQ(get("/v1/metrics").body, r.body["metrics"]);
  const std::string link = r.body["links"][0]["name"];
  const Got l = get("/v1/links/" + link + "?from=2&to=7");
  ASSERT_EQ(l.status, 200) << l.text;
  EXPECT_EQ(l.body["link"], link);
  ASSERT_EQ(l.body["load_gbps"].size(), 5u);
  for (int t = 0; t < 5; ++t) EXPECT_EQ(l.body["load_gbps"][t], r.body["links"][0]["load_gbps"][t + 2]);
  EXPECT_TRUE(get("/v1/links/" + link).body["load_gbps"] == r.body["links"][0]["load_gbps"]);
  EXPECT_EQ(get("/v1/links/NO-SUCH-LINK").status, 404);
  EXPECT_EQ(get("/v1/links/" + link + "?from=x").status, 400);
  EXPECT_EQ(get("/v1/links/" + link + "?from=5&to=2").status, 400);
  const auto page = http().Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("stwoReport"), std::string::npos);
  // No cancellation: `stwo check` accepts the result as a plan in booking order.
  write("result.json", r.text);
  const auto check = run_stwo({"check", path("result.json").string()}, path("check.err").string());
  EXPECT_EQ(check.first, 0) << check.second;
}

// Concurrent clients: bookings are committed in groups, yet each is planned
// against those before it (the replay of the events agrees) and each client
// got what the service now serves.
TEST_F(ServiceApi, ConcurrentBookingsReplayAndSurviveARestart) {
  serve();
  std::vector<std::vector<json>> got(8);
  std::vector<std::thread> clients;
  const int port = server_->port();
  for (int c = 0; c < 8; ++c)
    clients.emplace_back([&, c] {
      httplib::Client client("127.0.0.1", port);
      for (int k = 0; k < 5; ++k) {
        const json body = {{"start", {40 + 60 * c, 40 + 30 * k}}, {"goal", {900, 900}}, {"rate_mbps", 8000}};
        const auto r = client.Post("/v1/flights", body.dump(), "application/json");
        if (r && r->status == 201) got[c].push_back(json::parse(r->body));
      }
    });
  for (auto& t : clients) t.join();
  const json result = get("/v1/result").body;
  ASSERT_EQ(result["uavs"].size(), 40u);
  const stwo::LoadedResult r = stwo::result_from_json(result);
  const stwo::World world(r.scenario);
  const auto ev = stwo::service::evaluate_events(world, r.method, r.uavs, result);
  ASSERT_TRUE(ev.problems.empty()) << ev.problems.front();
  stop();
  serve();
  for (const auto& replies : got)
    for (const auto& reply : replies)
      EXPECT_TRUE(get("/v1/flights/" + reply["id"].get<std::string>()).body == reply) << reply["id"];
}

// Booking a scenario's UAVs in list order gives `stwo plan`'s paths, serving BSs and costs.
void expect_same_as_plan(ServiceTest& t, const std::string& method) {
  ASSERT_EQ(run_stwo({"plan", "--method", method, "--no-timing", "--out", t.path("plan.json").string()},
                     t.path("plan.err").string())
                .first,
            0);
  const json plan = read_json(t.path("plan.json"));
  t.serve({"--method", method});
  const json& uavs = plan["scenario"]["uavs"];
  ASSERT_EQ(uavs.size(), plan["uavs"].size());
  for (std::size_t k = 0; k < uavs.size(); ++k) {
    const auto b = t.post(json{{"start", uavs[k]["start"]},
                               {"goal", uavs[k]["goal"]},
                               {"departure", uavs[k]["departure"]},
                               {"rate_mbps", uavs[k]["rate_mbps"]}});
    ASSERT_EQ(b.status, 201) << b.text;
    const json& want = plan["uavs"][k];
    EXPECT_EQ(b.body["path"], want["path"]) << method << " uav " << k;
    EXPECT_EQ(b.body["serving_bs"], want["serving_bs"]) << method << " uav " << k;
    EXPECT_EQ(b.body["cost"].get<double>(), want["cost"].get<double>()) << method << " uav " << k;  // bit for bit
    EXPECT_EQ(b.body["arrival"], want["arrival"]);
  }
  EXPECT_EQ(t.get("/v1/metrics").body, plan["metrics"]);
}

TEST_F(ServiceApi, SameAsPlanForStwo) { expect_same_as_plan(*this, "stwo"); }
TEST_F(ServiceApi, SameAsPlanForVanilla) { expect_same_as_plan(*this, "vanilla"); }

}  // namespace
}  // namespace stwo_testing
