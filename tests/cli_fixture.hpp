// A CLI test fixture: a temporary directory per test, the real `stwo` binary run
// from a command line (sh -c, through testing.hpp's run_process) with captured
// stdout/stderr and exit status. Without a shell: run_process itself.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "temp_dir.hpp"
#include "testing.hpp"

namespace stwo_testing {

namespace fs = std::filesystem;

struct CliRun {
  int status = -1;
  std::string out, err;
  double seconds = 0;
};

using stwo::test::slurp;

class CliFixture : public TempDirTest {
 protected:
  // Runs a shell command line (sh -c, for the word splitting, pipes and
  // redirections some tests need) in the test's directory through the one
  // process runner of testing.hpp: stdin empty, stdout and stderr captured.
  CliRun shell(const std::string& cmd) {
    const auto t0 = std::chrono::steady_clock::now();
    const stwo::test::ProcessResult p = stwo::test::run_process({"/bin/sh", "-c", cmd}, dir_);
    CliRun r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.status = p.status;
    r.out = p.out;
    r.err = p.err;
    return r;
  }
  // The real binary with `args`.
  CliRun stwo(const std::string& args) { return shell(std::string("'") + STWO_BINARY + "' " + args); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
  nlohmann::json default_scenario_json() {
    const CliRun r = stwo("scenario --uavs 4 --out base.json");
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(slurp(path("base.json")));
  }
  // Runs `plan` on a scenario and expects a refusal (exit 1) naming `needle`
  // in one line, with no output file.
  void expect_refused(const nlohmann::json& scenario, const std::string& needle, const std::string& extra = "") {
    write("bad.json", scenario.dump());
    const CliRun r = stwo("plan --scenario bad.json --method stwo --out out.json " + extra);
    EXPECT_EQ(r.status, 1) << "stderr: " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr: " << r.err;
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << "stderr should name the file: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one message: " << r.err;
    EXPECT_FALSE(fs::exists(path("out.json")));
  }
};

}  // namespace stwo_testing
