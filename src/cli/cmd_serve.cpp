// `stwo serve`: the planning service (src/stwo/service, docs/SERVICE.md).
#include <fstream>
#include <iostream>
#include <sstream>

#include "stwo/io/scenario_io.hpp"
#include "stwo/model/generator.hpp"
#include "stwo/service/http_server.hpp"
#include "stwo/service/service.hpp"

#include "commands.hpp"
#include "common.hpp"

namespace stwo::cli {
namespace {

struct ServeArgs {
  std::string scenario, method, db = "stwo-state.sqlite", listen = "127.0.0.1:8080", token_file;
  int max_body_kb = 64;
};

std::string read_token(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("--token-file " + path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  const auto first = t.find_first_not_of(" \t\r\n\f\v");
  if (first == std::string::npos) throw InputError("--token-file " + path + ": the file is empty");
  t = t.substr(first, t.find_last_not_of(" \t\r\n\f\v") - first + 1);
  for (const char c : t)
    if (c < 0x21 || c > 0x7e)
      throw InputError("--token-file " + path + ": the token must be printable ASCII without spaces");
  return t;
}

int cmd_serve(const ServeArgs& a) {
  if (a.max_body_kb < 1 || a.max_body_kb > 1024 * 1024) throw UsageError("--max-body-kb must be in 1..1048576");
  service::ServiceConfig config;
  config.db_path = a.db;
  if (!a.method.empty()) {
    const auto m = parse_method(a.method);
    if (!m || !method_info(*m).bookable)
      throw UsageError("--method: the service cannot book \"" + a.method + "\" (expected " +
                       method_names(", ", [](const MethodInfo& i) { return i.bookable; }) + ")");
    config.method = m;
  }
  service::ServerOptions options;
  options.listen = service::parse_listen(a.listen);
  if (!a.token_file.empty()) options.token = read_token(a.token_file);
  if (options.token.empty() && !service::is_loopback(options.listen.host))
    throw UsageError("--listen " + a.listen + ": outside loopback needs --token-file (bearer authentication)");
  options.max_body_bytes = static_cast<std::size_t>(a.max_body_kb) * 1024;
  if (!a.scenario.empty()) {
    config.scenario_label = "--scenario " + a.scenario;
    Scenario s = load_scenario_file(a.scenario);
    try {
      resolve_uavs(s);
    } catch (const InputError& e) {
      throw InputError(a.scenario + ": " + e.what());
    }
    config.scenario = std::move(s);
  }
  service::Service svc(config);
  const std::string db = a.db;
  options.on_listening = [&](int port) {
    std::cout << "stwo serve: listening on http://" << options.listen.host << ":" << port << " (method "
              << method_name(svc.method()) << ", " << svc.health().body["flights"].get<long long>()
              << " flights booked, db " << db << ")" << std::endl;
  };
  const int rc = service::serve_http(svc, options);
  std::cout << "stwo serve: stopped" << std::endl;
  return rc;
}

}  // namespace

void add_serve_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<ServeArgs>();
  auto* cmd = app.add_subcommand("serve", "Run the planning service: book flights one at a time over HTTP");
  cmd->add_option("--scenario", a->scenario,
                  "Scenario JSON (default: the embedded paper scenario; its uavs are not booked)");
  cmd->add_option("--method", a->method, "stwo | vanilla | signal | optical (default: the DB's, else stwo)");
  cmd->add_option("--db", a->db, "SQLite state file (default stwo-state.sqlite)");
  cmd->add_option("--listen", a->listen, "HOST:PORT (default 127.0.0.1:8080; port 0 picks a free one)");
  cmd->add_option("--token-file", a->token_file,
                  "File holding the bearer token every request but GET /v1/health needs");
  cmd->add_option("--max-body-kb", a->max_body_kb, "Largest request body in KiB (default 64; larger: 413)");
  cmd->callback([&action, a] { action = [a] { return cmd_serve(*a); }; });
}

}  // namespace stwo::cli
