// Shared by the service tests: a temp directory, a server on it, HTTP helpers.
#pragma once

#include <gtest/gtest.h>
#include <httplib.h>

#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../temp_dir.hpp"
#include "serve_process.hpp"

namespace stwo_testing {

using nlohmann::json;

class ServiceTest : public TempDirTest {
 public:
  using TempDirTest::path;
  // Starts `stwo serve --db DIR/state.sqlite ARGS...`; fails the test when it does not come up.
  void serve(const std::vector<std::string>& args = {}) {
    std::vector<std::string> all = {"--db", db()};
    all.insert(all.end(), args.begin(), args.end());
    server_ = std::make_unique<ServeProcess>();
    ASSERT_TRUE(server_->start(all, path("serve.err").string())) << server_->err();
    client_ = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
    client_->set_read_timeout(120, 0);
  }
  int stop(int sig = SIGTERM) {
    client_.reset();
    const int rc = server_->stop(sig);
    server_.reset();
    return rc;
  }
  std::string db() const { return path("state.sqlite").string(); }
  httplib::Client& http() { return *client_; }

  struct Got {
    int status = 0;
    json body;
    std::string text;
  };
  static Got got(const httplib::Result& r) {
    if (!r) return {0, json(), "no response: " + httplib::to_string(r.error())};
    Got g{r->status, json(), r->body};
    g.body = json::parse(r->body, nullptr, false);
    return g;
  }
  Got get(const std::string& p) { return got(http().Get(p.c_str())); }
  Got del(const std::string& p) { return got(http().Delete(p.c_str())); }
  Got post(const json& body, const std::string& key = "") { return post_text(body.dump(), key); }
  Got post_text(const std::string& text, const std::string& key = "") {
    httplib::Headers h;
    if (!key.empty()) h.emplace("Idempotency-Key", key);
    return got(http().Post("/v1/flights", h, text, "application/json"));
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(path(name)) << text; }

  std::unique_ptr<ServeProcess> server_;
  std::unique_ptr<httplib::Client> client_;
};

}  // namespace stwo_testing
