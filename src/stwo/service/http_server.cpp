#include "stwo/service/http_server.hpp"

#include <arpa/inet.h>
#include <httplib.h>
#include <signal.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <thread>

namespace stwo::service {

using nlohmann::json;

ListenAddress parse_listen(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
    throw InputError("--listen " + text + ": expected HOST:PORT, e.g. 127.0.0.1:8080");
  ListenAddress a;
  a.host = text.substr(0, colon);
  if (a.host.front() == '[' && a.host.back() == ']') a.host = a.host.substr(1, a.host.size() - 2);
  const std::string port = text.substr(colon + 1);
  if (port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos || std::stoi(port) > 65535)
    throw InputError("--listen " + text + ": the port must be a number in 0..65535");
  a.port = std::stoi(port);
  return a;
}

bool is_loopback(const std::string& host) {
  if (host == "localhost" || host == "::1") return true;
  in_addr v4{};
  if (inet_pton(AF_INET, host.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  if (inet_pton(AF_INET6, host.c_str(), &v6) == 1) return IN6_IS_ADDR_LOOPBACK(&v6);
  return false;
}

namespace {

void send(httplib::Response& res, const Reply& r) {
  res.status = r.status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(r.body.dump(), "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& what) { send(res, {status, {{"error", what}}}); }

// Equal-time comparison, so that the token cannot be guessed byte by byte.
bool same_secret(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size(); ++i)
    diff |= static_cast<unsigned char>(a[i] ^ b[i % (b.empty() ? 1 : b.size())]);
  return diff == 0 && !b.empty();
}

// A step of ?from= / ?to=: -1 when absent.
long long step_param(const httplib::Request& req, const char* name) {
  if (!req.has_param(name)) return -1;
  const std::string v = req.get_param_value(name);
  if (v.empty() || v.size() > 9 || v.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(std::string(name) + ": expected an integer step >= 0, got \"" + v + "\"");
  return std::stoll(v);
}

// Every handler: InputError -> 400, anything else (e.g. the DB cannot write) -> 500.
template <class F>
httplib::Server::Handler guarded(F f) {
  return [f](const httplib::Request& req, httplib::Response& res) {
    try {
      f(req, res);
    } catch (const InputError& e) {
      send_error(res, 400, e.what());
    } catch (const std::exception& e) {
      send_error(res, 500, std::string("internal error: ") + e.what());
    }
  };
}

}  // namespace

int serve_http(Service& service, const ServerOptions& options) {
  // SIGTERM and SIGINT go to the waiting thread below only (the server's
  // threads inherit the blocked mask).
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  httplib::Server svr;
  svr.new_task_queue = [] { return new httplib::ThreadPool(32); };
  svr.set_payload_max_length(options.max_body_bytes);
  svr.set_keep_alive_timeout(2);
  svr.set_keep_alive_max_count(1000);  // httplib's 5 makes busy clients reconnect often
  const std::string token = options.token;
  svr.set_pre_routing_handler([token](const httplib::Request& req, httplib::Response& res) {
    if (token.empty() || (req.method == "GET" && req.path == "/v1/health"))
      return httplib::Server::HandlerResponse::Unhandled;
    const std::string auth = req.get_header_value("Authorization");
    const std::string prefix = "Bearer ";
    if (auth.compare(0, prefix.size(), prefix) == 0 && same_secret(auth.substr(prefix.size()), token))
      return httplib::Server::HandlerResponse::Unhandled;
    res.set_header("WWW-Authenticate", "Bearer");
    send_error(res, 401, "Authorization: expected \"Bearer <token>\" with the service's token");
    return httplib::Server::HandlerResponse::Handled;
  });
  // Statuses httplib sets itself (404 of an unknown path, 413, 400 of a bad request line).
  svr.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return;
    const std::string what = res.status == 413   ? "(body): larger than --max-body-kb"
                             : res.status == 404 ? "no such endpoint"
                                                 : std::string("HTTP ") + std::to_string(res.status);
    send_error(res, res.status, what);
  });

  svr.Get("/v1/health", guarded([&](const httplib::Request&, httplib::Response& res) { send(res, service.health()); }));
  svr.Post("/v1/flights", guarded([&](const httplib::Request& req, httplib::Response& res) {
             if (req.has_header("Idempotency-Key") && req.get_header_value("Idempotency-Key").empty())
               return send_error(res, 400, "Idempotency-Key: expected 1-128 printable ASCII characters");
             send(res, service.book(req.body, req.get_header_value("Idempotency-Key")));
           }));
  svr.Get("/v1/flights", guarded([&](const httplib::Request&, httplib::Response& res) { send(res, service.list()); }));
  svr.Get(R"(/v1/flights/([^/]+))", guarded([&](const httplib::Request& req, httplib::Response& res) {
            send(res, service.get(req.matches[1]));
          }));
  svr.Delete(R"(/v1/flights/([^/]+))", guarded([&](const httplib::Request& req, httplib::Response& res) {
               send(res, service.cancel(req.matches[1]));
             }));
  svr.Get("/v1/result", guarded([&](const httplib::Request&, httplib::Response& res) { send(res, service.result()); }));
  svr.Get("/v1/metrics",
          guarded([&](const httplib::Request&, httplib::Response& res) { send(res, service.metrics()); }));
  svr.Get(R"(/v1/links/([^/]+))", guarded([&](const httplib::Request& req, httplib::Response& res) {
            send(res, service.link(req.matches[1], step_param(req, "from"), step_param(req, "to")));
          }));
  svr.Get("/", guarded([&](const httplib::Request&, httplib::Response& res) {
            res.set_header("Cache-Control", "no-store");
            res.set_content(service.report_page(), "text/html; charset=utf-8");
          }));

  // cpp-httplib listens with a backlog of 5: with more clients connecting at
  // once, the kernel drops their SYNs and they retry a second later. The
  // socket is kept here and listened on again with the system's backlog.
  int listen_fd = -1;
  svr.set_socket_options([&listen_fd](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
    listen_fd = sock;
  });
  const std::string where = "--listen " + options.listen.host + ":" + std::to_string(options.listen.port);
  int port = options.listen.port;
  if (port == 0) {
    port = svr.bind_to_any_port(options.listen.host);
    if (port < 0) throw InputError(where + ": cannot bind");
  } else if (!svr.bind_to_port(options.listen.host, port)) {
    throw InputError(where + ": cannot bind (in use, or not an address of this machine)");
  }
  if (listen_fd >= 0) ::listen(listen_fd, SOMAXCONN);
  if (options.on_listening) options.on_listening(port);

  std::atomic<bool> done{false};
  std::thread waiter([&] {
    const timespec tick{0, 200'000'000};
    while (!done) {
      if (sigtimedwait(&stop_signals, nullptr, &tick) > 0) {
        // Stops accepting; the pool finishes the requests in flight. Again
        // until listen returns, in case it had not started yet.
        while (!done) {
          svr.stop();
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        return;
      }
    }
  });
  svr.listen_after_bind();
  done = true;
  waiter.join();
  return 0;
}

}  // namespace stwo::service
