// The planning service's HTTP layer (cpp-httplib): routes, bearer-token
// authentication, the body limit, and a clean stop on SIGTERM/SIGINT.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "stwo/service/service.hpp"

namespace stwo::service {

struct ListenAddress {
  std::string host;  // brackets of [::1] removed
  int port = 0;      // 0: any free port
};
// "HOST:PORT" or "[V6]:PORT"; throws InputError naming --listen.
ListenAddress parse_listen(const std::string& text);
// 127.0.0.0/8, ::1 and localhost.
bool is_loopback(const std::string& host);

struct ServerOptions {
  ListenAddress listen;
  std::string token;  // empty: no authentication
  std::size_t max_body_bytes = 64 * 1024;
  // Called once the socket is bound, with the port (before requests are served).
  std::function<void(int port)> on_listening;
};

// Serves until SIGTERM or SIGINT: then stops accepting, lets the requests in
// flight finish and returns 0. Throws InputError when it cannot bind.
int serve_http(Service& service, const ServerOptions& options);

}  // namespace stwo::service
