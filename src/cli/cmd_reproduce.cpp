// `stwo reproduce`: the paper's evaluation (Table II, Figures 2-4, REPORT.md).
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include "stwo/io/files.hpp"
#include "stwo/search/bound.hpp"
#include "stwo/sweep/sweep.hpp"

#include "common.hpp"

namespace stwo::cli {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Where tools/report.py is, by the rule the README states: $STWO_TOOLS_DIR;
// else <binary's dir>/../share/stwo/tools (an installed stwo); else the
// source tree this binary was built from.
std::string find_tools_dir() {
  if (const char* env = std::getenv("STWO_TOOLS_DIR"); env && *env) {
    if (!fs::exists(fs::path(env) / "report.py"))
      throw InputError(std::string("reproduce: STWO_TOOLS_DIR=") + env + " has no report.py");
    return env;
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> candidates;
  if (!ec) candidates.push_back(self.parent_path() / ".." / "share" / "stwo" / "tools");
  candidates.push_back(STWO_TOOLS_DIR);
  std::string tried;
  for (const auto& dir : candidates) {
    if (fs::exists(dir / "report.py", ec)) return fs::weakly_canonical(dir, ec).string();
    tried += (tried.empty() ? "" : ", ") + dir.string();
  }
  throw InputError("reproduce: cannot find tools/report.py (looked in " + tried +
                   "); set STWO_TOOLS_DIR to the directory that holds it");
}

// Runs PYTHON TOOLS/report.py OUT without a shell (paths pass as they are)
// and turns anything but exit status 0 into an InputError saying why.
void run_report_builder(const std::string& tools, const std::string& out) {
  // Debian's matplotlib belongs to /usr/bin/python3, which a python3 earlier
  // on PATH (pyenv, conda) may shadow; STWO_PYTHON overrides.
  const char* py_env = std::getenv("STWO_PYTHON");
  const std::string python = py_env && *py_env                ? py_env
                             : fs::exists("/usr/bin/python3") ? "/usr/bin/python3"
                                                              : "python3";
  const std::string script = (fs::path(tools) / "report.py").string();
  std::vector<std::string> args = {python, script, out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string what = "reproduce: " + python + " " + script;
  const std::string csvs = "; the CSVs are in " + out + " (--no-figures skips this step)";
  pid_t pid = 0;
  const int spawn_error = ::posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  if (spawn_error != 0)
    throw InputError(what + ": cannot run " + python + " (" +
                     (spawn_error == ENOENT ? std::string("not found; set STWO_PYTHON") : std::strerror(spawn_error)) +
                     ")" + csvs);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw InputError(what + ": lost the process (" + std::strerror(errno) + ")" + csvs);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  if (WIFSIGNALED(status))
    throw InputError(what + ": killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
                     ::strsignal(WTERMSIG(status)) + ")" + csvs);
  throw InputError(what + ": exited with status " + std::to_string(WEXITSTATUS(status)) +
                   " (its own messages are above)" + csvs);
}

// The beyond-the-paper table (REPORT.md, "Beyond the paper") at N = `uavs`: the four
// methods but Optical-only plus NC, STWO with own traffic and with handover
// costs 50 and 200, and the PeakLoad bound of each seed (beyond/bound.csv).
void run_beyond(const Scenario& base, int uavs, int seeds, int threads, const std::string& out) {
  const std::string n = "uavs=" + std::to_string(uavs);
  struct Part {
    const char* dir;
    std::vector<std::string> vary;
    std::vector<Method> methods;
  };
  const Part parts[] = {{"beyond/methods", {n}, {Method::Vanilla, Method::Signal, Method::Stwo, Method::Nc}},
                        {"beyond/own", {n, "count_own_traffic=1"}, {Method::Stwo}},
                        {"beyond/handover", {n, "handover_cost=50,200"}, {Method::Stwo}}};
  for (const auto& part : parts) {
    SweepSpec spec;
    for (const auto& v : part.vary) spec.vary.push_back(parse_vary(v));
    spec.seeds = seeds;
    spec.methods = part.methods;
    run_one_sweep(base, spec, out + "/" + part.dir, default_threads(threads), Shard{}, part.dir);
  }
  SweepSpec one;
  one.vary.push_back(parse_vary(n));
  one.seeds = seeds;
  std::string csv = "seed,peak_load_lower_bound,at_step\n";
  for (const SweepJob& job : sweep_jobs(one)) {
    const PeakLoadBound b = peak_load_lower_bound(World(job_scenario(base, one, job)));
    csv +=
        std::to_string(job.seed) + "," + json(b.peak_load_lower_bound).dump() + "," + std::to_string(b.at_step) + "\n";
  }
  write_file_atomic(out + "/beyond/bound.csv", csv);
}

constexpr const char* kParts[] = {"uavs", "rate", "capacity", "ablation", "beyond/methods"};

// The rule of a sweep's --out, for the whole directory: a new or empty one,
// or one that reproduce wrote before (a part of it holds a sweep.json), so
// that a rerun resumes and no foreign files are ever written over.
void refuse_foreign_output(const std::string& out) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (!fs::is_directory(out, ec)) throw InputError("--out " + out + ": exists and is not a directory");
  if (fs::is_empty(out, ec)) return;
  for (const char* part : kParts)
    if (fs::exists(fs::path(out) / part / "sweep.json", ec)) return;
  throw InputError("--out " + out + ": a non-empty directory that is not a reproduce output (it has no " +
                   "uavs/sweep.json); use a new or empty directory");
}

// OUT/methods.json (`stwo methods --format json`): the report builder takes the
// methods' names, labels and order from it, and copies no list of its own.
void write_method_table(const std::string& out) {
  write_file_atomic(out + "/methods.json", method_table_json().dump(2) + "\n");
}

// The paper's evaluation: four sweeps, then figures and REPORT.md (tools/report.py).
int cmd_reproduce(int seeds, int threads, const std::string& out, bool no_figures, int beyond_uavs) {
  if (seeds < 1) throw UsageError("--seeds must be >= 1");
  refuse_foreign_output(out);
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
    spec.methods.assign(std::begin(kPaperMethods), std::end(kPaperMethods));
    run_one_sweep(base, spec, out + "/" + part.dir, default_threads(threads), Shard{}, part.dir);
  }
  if (beyond_uavs > 0) run_beyond(base, beyond_uavs, seeds, threads, out);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cerr << "stwo: reproduce: sweeps took " << fixed(secs, 1) << " s\n";
  write_method_table(out);
  if (no_figures) return 0;
  run_report_builder(find_tools_dir(), out);
  std::cerr << "stwo: reproduce: wrote " << out << "/REPORT.md and the figures\n";
  return 0;
}

}  // namespace

void add_reproduce_command(CLI::App& app, Action& action) {
  struct Args {
    int seeds = 10, threads = 0, beyond_uavs = 200;
    bool no_figures = false, quick = false;
    std::string out;
  };
  auto a = std::make_shared<Args>();
  auto* r = app.add_subcommand(
      "reproduce",
      "Reproduce the paper's evaluation on the default scenario: sweeps, Table II, Figures 2-4, REPORT.md");
  CLI::Option* seeds = r->add_option("--seeds", a->seeds, "Seeds per point")->capture_default_str();
  r->add_option("--threads", a->threads, "Worker threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  r->add_flag("--no-figures", a->no_figures, "Write the CSVs only");
  CLI::Option* beyond =
      r->add_option("--beyond-uavs", a->beyond_uavs,
                    "UAVs of the beyond-the-paper table (NC, own traffic, handover costs, the bound); 0 skips it")
          ->capture_default_str()
          ->check(CLI::Range(0, 100000));
  r->add_flag("--quick", a->quick,
              "A first look: one seed and no beyond-the-paper sweeps (--seeds 1 --beyond-uavs 0); the figures "
              "have no confidence bands")
      ->excludes(seeds)
      ->excludes(beyond);
  r->add_option("--out", a->out, "Output directory: new, empty, or an earlier reproduce output (a rerun resumes it)")
      ->required();
  r->callback([&action, a] {
    if (a->quick) a->seeds = 1, a->beyond_uavs = 0;
    action = [a] { return cmd_reproduce(a->seeds, a->threads, a->out, a->no_figures, a->beyond_uavs); };
  });
}

}  // namespace stwo::cli
