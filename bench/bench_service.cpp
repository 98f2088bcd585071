// Load test of `stwo serve`: C concurrent clients book N flights (the default
// scenario's generator drawing N UAVs) on a fresh server and DB; prints
// bookings/s and the p50/p99 latency of POST /v1/flights. With --preload P the
// server first books P other flights (one client, not timed), so the measured
// bookings see the load of P flights already booked.
//   build/bench/stwo_bench_service [--method stwo|vanilla] [--flights 200] [--clients 16] [--preload 0]
#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "stwo/model/default_scenario.hpp"
#include "stwo/model/generator.hpp"

namespace {

// Starts `stwo serve` on a free port; returns its PID and port (0 when it failed).
std::pair<pid_t, int> start_server(const std::string& binary, const std::string& method, const std::string& db) {
  int fds[2];
  if (::pipe(fds) != 0) return {-1, 0};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::close(fds[0]);
    ::execl(binary.c_str(), binary.c_str(), "serve", "--method", method.c_str(), "--db", db.c_str(), "--listen",
            "127.0.0.1:0", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  std::string line;
  char c;
  while (::read(fds[0], &c, 1) == 1 && c != '\n') line += c;
  ::close(fds[0]);
  const auto at = line.find("127.0.0.1:");
  return {pid, at == std::string::npos ? 0 : std::stoi(line.substr(at + 10))};
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  std::string method = "stwo", binary = STWO_BINARY;
  int flights = 200, clients = 16, preload = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--method"))
      method = argv[i + 1];
    else if (!std::strcmp(argv[i], "--flights"))
      flights = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--clients"))
      clients = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--preload"))
      preload = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--stwo"))
      binary = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: %s [--method M] [--flights N] [--clients C] [--preload P] [--stwo BINARY]\n",
                   argv[0]);
      return 2;
    }
  }
  stwo::Scenario s = stwo::default_scenario();
  s.uav_generator->count = preload + flights;
  stwo::regenerate_uavs(s);
  char tmpl[] = "/tmp/stwo-bench-service-XXXXXX";
  if (!::mkdtemp(tmpl)) return 1;
  const std::filesystem::path dir = tmpl;
  const auto [pid, port] = start_server(binary, method, (dir / "state.sqlite").string());
  if (port == 0) {
    std::fprintf(stderr, "stwo_bench_service: %s serve did not start\n", binary.c_str());
    return 1;
  }
  std::atomic<int> failed{0};
  const auto body_of = [&](int k) {
    const auto& u = s.uavs[static_cast<std::size_t>(k)];
    return nlohmann::json{{"start", {u.start.x, u.start.y}}, {"goal", {u.goal.x, u.goal.y}}}.dump();
  };
  {
    httplib::Client client("127.0.0.1", port);
    client.set_read_timeout(600, 0);
    for (int k = 0; k < preload; ++k) {
      const auto r = client.Post("/v1/flights", body_of(k), "application/json");
      if (!r || r->status != 201) ++failed;
    }
  }
  std::atomic<int> next{preload};
  std::mutex m;
  std::vector<double> latency_ms;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c)
    threads.emplace_back([&, port = port] {
      httplib::Client client("127.0.0.1", port);
      client.set_read_timeout(600, 0);
      for (int k; (k = next++) < preload + flights;) {
        const std::string body = body_of(k);
        const auto a = std::chrono::steady_clock::now();
        const auto r = client.Post("/v1/flights", body, "application/json");
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
        if (!r || r->status != 201) ++failed;
        std::lock_guard lock(m);
        latency_ms.push_back(ms);
      }
    });
  for (auto& t : threads) t.join();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  std::filesystem::remove_all(dir);
  std::printf(
      "method %s: %d flights after %d booked, %d clients: %.1f bookings/s, p50 %.1f ms, p99 %.1f ms, %d failed, "
      "server exit %d\n",
      method.c_str(), flights, preload, clients, flights / wall_s, percentile(latency_ms, 0.50),
      percentile(latency_ms, 0.99), failed.load(), WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  return failed == 0 ? 0 : 1;
}
