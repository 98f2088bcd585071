// `stwo reproduce`: the paper's evaluation (Table II, Figures 2-4, REPORT.md).
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sys/wait.h>
#include "stwo/sweep/sweep.hpp"

#include "common.hpp"

namespace stwo::cli {
namespace {

using nlohmann::json;

// The paper's evaluation: four sweeps, then figures and REPORT.md (tools/report.py).
int cmd_reproduce(int seeds, int threads, const std::string& out, bool no_figures) {
  if (seeds < 1) throw UsageError("--seeds must be >= 1");
  const Scenario base = load_world(ScenarioOptions{})->scenario();  // the paper's default, as REPORT.md says
  struct Part {
    const char* dir;
    const char* vary;
  };
  // The ablation setting is not stated in the paper: Vanilla's 336 % is 168
  // UAVs on a 50 Gbps link, which fits N = 240 at 1000 Mbps (README).
  const Part parts[] = {{"uavs", "uavs=40,80,120,160,200"},
                        {"rate", "rate_mbps=500,750,1000,1250,1500"},
                        {"capacity", "agg_core_gbps=50,60,70,80,90,100"},
                        {"ablation", "uavs=240"}};
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& part : parts) {
    SweepSpec spec;
    spec.vary.push_back(parse_vary(part.vary));
    spec.seeds = seeds;
    spec.methods.assign(std::begin(kAllMethods), std::end(kAllMethods));
    run_one_sweep(base, spec, out + "/" + part.dir, default_threads(threads), Shard{}, part.dir);
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cerr << "stwo: reproduce: sweeps took " << fixed(secs, 1) << " s\n";
  if (no_figures) return 0;
  const char* env = std::getenv("STWO_TOOLS_DIR");
  const std::string tools = env ? env : STWO_TOOLS_DIR;
  // Debian's matplotlib belongs to /usr/bin/python3, which a python3 earlier
  // on PATH (pyenv, conda) may shadow; STWO_PYTHON overrides.
  const char* py_env = std::getenv("STWO_PYTHON");
  const std::string python = py_env                                   ? py_env
                             : std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3"
                                                                          : "python3";
  const std::string cmd = "'" + python + "' '" + tools + "/report.py' '" + out + "'";
  const int raw = std::system(cmd.c_str());
  const int rc = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128;
  if (rc != 0)
    throw InputError("reproduce: " + python + " " + tools + "/report.py failed (status " +
                     std::to_string(rc) + "); the CSVs are in " + out +
                     ". Figures need python3 with matplotlib (Debian: python3-matplotlib)");
  std::cerr << "stwo: reproduce: wrote " << out << "/REPORT.md and the figures\n";
  return 0;
}

}  // namespace

void add_reproduce_command(CLI::App& app, Action& action) {
  struct Args {
    int seeds = 10, threads = 0;
    bool no_figures = false;
    std::string out;
  };
  auto a = std::make_shared<Args>();
  auto* r = app.add_subcommand(
      "reproduce", "Reproduce the paper's evaluation on the default scenario: sweeps, Table II, Figures 2-4, REPORT.md");
  r->add_option("--seeds", a->seeds, "Seeds per point")->capture_default_str();
  r->add_option("--threads", a->threads, "Worker threads (0: all cores)")->capture_default_str()->check(CLI::Range(0, 1024));
  r->add_flag("--no-figures", a->no_figures, "Write the CSVs only");
  r->add_option("--out", a->out, "Output directory")->required();
  r->callback([&action, a] { action = [a] { return cmd_reproduce(a->seeds, a->threads, a->out, a->no_figures); }; });
}

}  // namespace stwo::cli
