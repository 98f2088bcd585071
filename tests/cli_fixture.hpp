// A CLI test fixture: a temporary directory per test, the real `stwo` binary run
// through the shell (for the tests that pipe or redirect) with captured
// stdout/stderr and exit status. Without a shell: run_process (testing.hpp).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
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
  // Runs a shell command line in the test's directory, stdin empty, stdout
  // and stderr captured.
  CliRun shell(const std::string& cmd) {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string full =
        "cd '" + dir_.string() + "' && (" + cmd + ") >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
    const auto t0 = std::chrono::steady_clock::now();
    const int raw = std::system(full.c_str());
    CliRun r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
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
