// Hardening regressions through the real binary: reproduce without a shell,
// damaged sweep job files, merge that writes nothing until all inputs are
// read, foreign --out directories, Ctrl-C during a sweep, --out = an input.
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "testing.hpp"
#include "csv_testing.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using stwo::test::ProcessResult;
using stwo::test::slurp;

namespace {

class Hardening : public stwo_testing::TempDirTest {
 protected:
  ProcessResult stwo(std::vector<std::string> args, const std::map<std::string, std::string>& env = {},
                     const std::string& binary = STWO_BINARY) {
    args.insert(args.begin(), binary);
    return stwo::test::run_process(args, dir_, env);
  }
  void write(const fs::path& p, const std::string& text) const { std::ofstream(p, std::ios::binary) << text; }
  std::string runs(const std::string& sweep) const {
    return stwo::test::without_timing(slurp(path(sweep) / "runs.csv"));
  }
};

// A stand-in for tools/report.py: records the directory it was given.
const char* kRecordingReport =
    "import pathlib, sys\n"
    "pathlib.Path(sys.argv[1], 'report-argv.txt').write_text(sys.argv[1] + '|' + __file__)\n";

TEST_F(Hardening, ReproduceRunsTheReportBuilderWithoutAShellAndSaysWhyItFailed) {
  fs::create_directories(path("tools"));
  write(path("tools") / "report.py", kRecordingReport);
  const std::string out = "dir'q $(touch pwned)";
  const std::map<std::string, std::string> env = {{"STWO_TOOLS_DIR", path("tools").string()}};
  const std::vector<std::string> args = {"reproduce",     "--seeds", "1",     "--threads", "2",
                                         "--beyond-uavs", "20",      "--out", out};
  ProcessResult r = stwo(args, env);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(path(out) / "report-argv.txt").substr(0, out.size() + 1), out + "|");
  EXPECT_FALSE(fs::exists(path("pwned"))) << "a path must never reach a shell";
  // The beyond-the-paper part: its three sweeps and the bound of each seed.
  for (const char* part : {"methods", "own", "handover"})
    EXPECT_TRUE(fs::exists(path(out) / "beyond" / part / "summary.csv")) << part;
  EXPECT_EQ(slurp(path(out) / "beyond" / "bound.csv").substr(0, 37), "seed,peak_load_lower_bound,at_step\n1,");

  // The sweeps are done now, so each rerun only runs the report step.
  write(path("tools") / "report.py", "import sys\nsys.exit(3)\n");
  r = stwo(args, env);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("report.py: exited with status 3"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("matplotlib"), std::string::npos) << "no blame without cause: " << r.err;
  write(path("tools") / "report.py", "import os, signal\nos.kill(os.getpid(), signal.SIGKILL)\n");
  r = stwo(args, env);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("killed by signal 9"), std::string::npos) << r.err;
  auto env_python = env;
  env_python["STWO_PYTHON"] = "/nonexistent/python3";
  r = stwo(args, env_python);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot run /nonexistent/python3 (not found"), std::string::npos) << r.err;
  r = stwo(args, {{"STWO_TOOLS_DIR", path("nowhere").string()}});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("STWO_TOOLS_DIR=" + path("nowhere").string() + " has no report.py"), std::string::npos) << r.err;

  // Installed layout: PREFIX/bin/stwo finds PREFIX/share/stwo/tools.
  fs::create_directories(path("prefix/bin"));
  fs::create_directories(path("prefix/share/stwo/tools"));
  fs::copy_file(STWO_BINARY, path("prefix/bin/stwo"));
  write(path("prefix/share/stwo/tools/report.py"), kRecordingReport);
  fs::remove(path(out) / "report-argv.txt");
  r = stwo(args, {}, path("prefix/bin/stwo").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(slurp(path(out) / "report-argv.txt").find("prefix/share/stwo/tools/report.py"), std::string::npos);
}

const std::vector<std::string> kSmallSweep = {"sweep",          "--vary",    "uavs=4,5,6", "--methods",
                                              "vanilla,signal", "--threads", "2",          "--out"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& more) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

TEST_F(Hardening, DamagedJobFilesAreRunAgainWithAWarning) {
  ASSERT_EQ(stwo(with(kSmallSweep, {"clean"})).status, 0);
  fs::copy(path("clean"), path("cut"), fs::copy_options::recursive);
  const fs::path jobs = path("cut") / "jobs";
  const std::string job0 = slurp(jobs / "job-000000.csv");
  write(jobs / "job-000000.csv", job0.substr(0, job0.size() - 5));    // truncated
  write(jobs / "job-000001.csv", "name,address\nalice,1 main st\n");  // foreign
  write(jobs / "job-000002.csv", "");                                 // empty
  const ProcessResult r = stwo(with(kSmallSweep, {"cut"}));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"job-000000.csv", "job-000001.csv", "job-000002.csv"})
    EXPECT_NE(r.err.find(std::string("warning: cut/jobs/") + f + ": "), std::string::npos) << f << ": " << r.err;
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("empty job file; the job is run again"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("3 jobs run, 0 already done"), std::string::npos) << r.err;
  EXPECT_EQ(runs("clean"), runs("cut"));
}

TEST_F(Hardening, MergeReadsEveryInputBeforeWritingAndRefusesMissingJobs) {
  ASSERT_EQ(stwo(with(kSmallSweep, {"whole"})).status, 0);
  ASSERT_EQ(stwo(with(kSmallSweep, {"sh1", "--shard", "1/2"})).status, 0);
  ASSERT_EQ(stwo(with(kSmallSweep, {"sh2", "--shard", "2/2"})).status, 0);
  ProcessResult r = stwo({"merge", "sh1", "sh2", "--out", "all"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(runs("whole"), runs("all"));

  // A missing shard: non-zero, nothing written; --allow-missing merges the rest.
  r = stwo({"merge", "sh1", "--out", "part"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("1 of 3 jobs are in none of the inputs (1)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("part")));
  r = stwo({"merge", "sh1", "--out", "part", "--allow-missing"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("lacks 1 job (1)"), std::string::npos) << r.err;

  // A damaged job file in an input: named, skipped, so the job is missing.
  write(path("sh2") / "jobs" / "job-000001.csv", "1,4\n");
  r = stwo({"merge", "sh1", "sh2", "--out", "bad"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("warning: sh2/jobs/job-000001.csv: line 1: 2 columns"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("bad")));

  // --out may not be one of the inputs, however it is spelled.
  const std::string sh1_runs = slurp(path("sh1") / "runs.csv");
  r = stwo({"merge", "sh1", "sh2", "--out", "./sh1/"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("is the input sweep directory sh1"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(path("sh1") / "runs.csv"), sh1_runs);
}

TEST_F(Hardening, SweepAndMergeRefuseANonEmptyDirectoryThatIsNotASweep) {
  fs::create_directories(path("mine"));
  write(path("mine") / "runs.csv", "precious\n");
  ProcessResult r = stwo(with(kSmallSweep, {"mine"}));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("mine: a non-empty directory that is not a sweep"), std::string::npos) << r.err;
  ASSERT_EQ(stwo(with(kSmallSweep, {"sw"})).status, 0);
  r = stwo({"merge", "sw", "--out", "mine"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("mine: a non-empty directory that is not a sweep"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(path("mine") / "runs.csv"), "precious\n");
  EXPECT_FALSE(fs::exists(path("mine") / "jobs"));
  fs::create_directories(path("empty"));
  EXPECT_EQ(stwo(with(kSmallSweep, {"empty"})).status, 0);  // an empty directory is fine
}

TEST_F(Hardening, CtrlCDuringASweepSaysHowToResumeAndKeepsFinishedJobs) {
  const std::vector<std::string> args = {STWO_BINARY, "sweep", "--vary",    "uavs=20,40,60,80",
                                         "--seeds",   "3",     "--methods", "stwo",
                                         "--threads", "1",     "--out",     "long run"};
  stwo::test::Process p(args, dir_);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  const fs::path first = path("long run") / "jobs" / "job-000000.csv";
  while (!fs::exists(first) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(first));
  ::kill(p.pid(), SIGINT);
  const ProcessResult r = p.wait();
  if (r.status == 0) GTEST_SKIP() << "the sweep finished before the interrupt";
  EXPECT_EQ(r.status, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted; the finished jobs are kept in long run/jobs"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run the same command again:\n  " + std::string(STWO_BINARY) +
                       " sweep --vary uavs=20,40,60,80 --seeds 3 --methods stwo --threads 1 --out 'long run'\n"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(path("long run") / "runs.csv"));
  const ProcessResult again = stwo({args.begin() + 1, args.end()});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(again.err.find(" 0 already done"), std::string::npos) << "finished jobs are kept: " << again.err;
}

TEST_F(Hardening, OutEqualToAnInputIsRefused) {
  ASSERT_EQ(stwo({"scenario", "--uavs", "3", "--out", "s.json"}).status, 0);
  const std::string before = slurp(path("s.json"));
  fs::create_directories(path("sub"));
  fs::create_symlink(path("s.json"), path("link.json"));
  for (const auto& [cmd, out] : std::vector<std::pair<std::string, std::string>>{
           {"scenario", "s.json"}, {"plan", "./s.json"}, {"plan", "sub/../s.json"}, {"scenario", "link.json"}}) {
    std::vector<std::string> args = {cmd, "--scenario", "s.json", "--out", out};
    if (cmd == "plan") args.insert(args.end(), {"--method", "vanilla"});
    const ProcessResult r = stwo(args);
    EXPECT_EQ(r.status, 1) << cmd << " " << out;
    EXPECT_NE(r.err.find("--out " + out + " is the --scenario file"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(path("s.json")), before);
  }
  // A sweep's --scenario may not be one of the files it writes.
  ASSERT_EQ(stwo(with(kSmallSweep, {"sw"})).status, 0);
  const ProcessResult r = stwo({"sweep", "--scenario", "sw/sweep.json", "--vary", "uavs=4", "--out", "sw"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("is the --scenario file"), std::string::npos) << r.err;
}

}  // namespace
