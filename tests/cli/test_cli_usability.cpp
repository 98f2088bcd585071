// A new user's first hour with the real binary: typos named with the nearest
// known word, outputs that would overwrite an input or name a directory,
// reproduce's --out and --quick, check on the wrong kind of file, strict
// method lists, one wording for a missing file, NC's progress on a terminal.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "testing.hpp"
#include "stwo/search/method_registry.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using stwo::test::ProcessResult;
using stwo::test::slurp;

namespace {

class FirstHour : public stwo_testing::TempDirTest {
 protected:
  ProcessResult stwo(std::vector<std::string> args, const std::map<std::string, std::string>& env = {}) {
    args.insert(args.begin(), STWO_BINARY);
    return stwo::test::run_process(args, dir_, env);
  }
  void write(const fs::path& p, const std::string& text) const { std::ofstream(p, std::ios::binary) << text; }
  // A small plan's result file, r.json, and its scenario s.json.
  void small_result() {
    ASSERT_EQ(stwo({"scenario", "--uavs", "3", "--out", "s.json"}).status, 0);
    const ProcessResult r = stwo({"plan", "--scenario", "s.json", "--method", "vanilla", "--out", "r.json"});
    ASSERT_EQ(r.status, 0) << r.err;
  }
  // A refusal in one line holding `needle`, with exit status `status`.
  static void expect_one_line(const ProcessResult& r, int status, const std::string& needle) {
    EXPECT_EQ(r.status, status) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << "want: " << needle << "\nstderr: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  }
};

TEST_F(FirstHour, ExportAndReportRefuseToOverwriteTheirInput) {
  small_result();
  const std::string before = slurp(path("r.json"));
  for (const std::string out : {"r.json", "./r.json"}) {
    expect_one_line(stwo({"export", "r.json", "--format", "csv", "--out", out}), 1,
                    "--out " + out + " is the result file; refusing to overwrite an input");
    expect_one_line(stwo({"report", "r.json", "--out", out}), 1, "--out " + out + " is the result file r.json");
    EXPECT_EQ(slurp(path("r.json")), before);
  }
}

TEST_F(FirstHour, UnknownWordsAreNamedWithTheNearestKnownOne) {
  small_result();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"comapre"}, "stwo: unknown command 'comapre'; did you mean 'compare'? (see stwo --help)"},
      {{"exprot", "r.json"}, "stwo: unknown command 'exprot'; did you mean 'export'?"},
      {{"plan", "--methd", "stwo"}, "stwo plan: unknown option '--methd'; did you mean '--method'?"},
      {{"plan", "--method", "stwo", "--out", "x.json", "--sed=3"},
       "stwo plan: unknown option '--sed'; did you mean '--seed'?"},
      {{"compare", "--uav", "20"}, "stwo compare: unknown option '--uav'; did you mean '--uavs'?"},
      {{"compare", "-uavs", "20"}, "stwo compare: unknown option '-uavs'; did you mean '--uavs'?"},
      {{"sweep", "--vary", "uavs=4", "--ot", "d"}, "stwo sweep: unknown option '--ot'; did you mean '--out'?"},
      {{"check", "--stirct", "r.json"}, "stwo check: unknown option '--stirct'; did you mean '--strict'?"},
      {{"plan", "--zzzzzz"}, "stwo plan: unknown option '--zzzzzz' (see stwo plan --help)"},
      // import, export and report run in stwo-geo: the same help there.
      {{"export", "r.json", "--formt", "csv", "--out", "x.csv"},
       "stwo export: unknown option '--formt'; did you mean '--format'?"},
      {{"report", "r.json", "--ot", "x.html"}, "stwo report: unknown option '--ot'; did you mean '--out'?"},
      {{"import", "--buildngs", "b.geojson"}, "stwo import: unknown option '--buildngs'; did you mean '--buildings'?"},
  };
  for (const auto& [args, message] : cases) {
    const ProcessResult r = stwo(args);
    expect_one_line(r, 2, message);
    EXPECT_EQ(r.err.find("required"), std::string::npos) << "the typo comes first: " << r.err;
  }
  EXPECT_FALSE(fs::exists(path("x.json")));
  EXPECT_FALSE(fs::exists(path("x.csv")));
}

TEST_F(FirstHour, MethodListsAreStrict) {
  expect_one_line(stwo({"compare", "--uavs", "3", "--methods", "stwo,,vanilla"}), 2,
                  "--methods: item 2 of \"stwo,,vanilla\" is empty");
  expect_one_line(stwo({"sweep", "--vary", "uavs=3", "--methods", "stwo,", "--out", "sw"}), 2,
                  "--methods: item 2 of \"stwo,\" is empty");
  // Every registered name, in registry order: "vanilla, signal, ..., x or y".
  std::string names;
  for (std::size_t i = 0; i < std::size(stwo::kMethods); ++i)
    names += (i == 0 ? "" : i + 1 == std::size(stwo::kMethods) ? " or " : ", ") + std::string(stwo::kMethods[i].name);
  expect_one_line(stwo({"compare", "--uavs", "3", "--methods", "vanilla,stwoo"}), 2,
                  "--methods: unknown method \"stwoo\"; did you mean stwo? (expected " + names + ")");
  EXPECT_FALSE(fs::exists(path("sw")));
  const ProcessResult ok = stwo({"compare", "--uavs", "3", "--methods", "vanilla,signal", "--format", "csv"});
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(std::count(ok.out.begin(), ok.out.end(), '\n'), 3) << ok.out;
}

TEST_F(FirstHour, OutNamingADirectoryIsSaidSoBeforeAnyWork) {
  small_result();
  fs::create_directories(path("d"));
  const std::vector<std::vector<std::string>> commands = {
      {"plan", "--scenario", "s.json", "--method", "stwo"},
      {"scenario", "--uavs", "3"},
      {"generate", "--width", "20", "--height", "20", "--uavs", "3"},
      {"export", "r.json", "--format", "geojson"},
      {"report", "r.json"},
  };
  for (const std::string out : {"d", "d/", "new/"}) {
    for (auto args : commands) {
      args.insert(args.end(), {"--out", out});
      expect_one_line(stwo(args), 1, "--out " + out + " names a directory; --out is the file to write (e.g. --out ");
    }
  }
  EXPECT_TRUE(fs::is_empty(path("d")));
  EXPECT_FALSE(fs::exists(path("new")));
}

TEST_F(FirstHour, MissingFilesReadTheSameInEveryCommand) {
  const std::vector<std::vector<std::string>> commands = {
      {"plan", "--scenario", "nope.json", "--method", "stwo", "--out", "x.json"},
      {"bound", "--scenario", "nope.json"},
      {"check", "nope.json"},
      {"export", "nope.json", "--format", "csv", "--out", "x.csv"},
      {"report", "nope.json", "--out", "x.html"},
  };
  for (const auto& args : commands) expect_one_line(stwo(args), 1, "nope.json: cannot read (no such file)");
}

TEST_F(FirstHour, CheckOnAScenarioSaysSoFirstInOneLine) {
  ASSERT_EQ(stwo({"scenario", "--uavs", "3", "--out", "s.json"}).status, 0);
  ProcessResult r = stwo({"check", "s.json"});
  expect_one_line(r, 1, "s.json: a scenario, not a result");
  EXPECT_NE(r.err.find("stwo plan --scenario s.json"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  write(path("c.json"), R"({"schema": "stwo.compare/1", "results": []})");
  expect_one_line(stwo({"check", "c.json"}), 1, "c.json: not a result (schema \"stwo.compare/1\"");
}

TEST_F(FirstHour, CheckRefusesRepeatedFieldsThatDisagreeWithTheScenario) {
  small_result();
  const json good = json::parse(slurp(path("r.json")));
  ASSERT_GE(good["links"].size(), 3u);
  const std::vector<std::pair<std::string, std::string>> edits = {
      {"/links/2/capacity_gbps", "links[2].capacity_gbps: "},
      {"/links/1/name", "links[1].name: "},
      {"/links/0/kind", "links[0].kind: "},
      {"/uavs/1/rate_mbps", "uavs[1].rate_mbps: "},
      {"/uavs/0/id", "uavs[0].id: "},
  };
  for (const auto& [pointer, needle] : edits) {
    json bad = good;
    const json::json_pointer at(pointer);
    bad[at] = bad[at].is_string() ? json("other") : json(bad[at].get<double>() + 7);
    write(path("bad.json"), bad.dump());
    const ProcessResult r = stwo({"check", "bad.json"});
    EXPECT_EQ(r.status, 1) << pointer << ": " << r.err;
    EXPECT_NE(r.err.find("bad.json: " + needle), std::string::npos) << pointer << ": " << r.err;
  }
  EXPECT_EQ(stwo({"check", "r.json"}).status, 0);
}

TEST_F(FirstHour, MisspelledRequiredFieldsGetTheSuggestionToo) {
  ASSERT_EQ(stwo({"scenario", "--uavs", "3", "--out", "s.json"}).status, 0);
  json s = json::parse(slurp(path("s.json")));
  s["links"][0]["capcity_gbps"] = s["links"][0]["capacity_gbps"];
  s["links"][0].erase("capacity_gbps");
  write(path("bad.json"), s.dump());
  expect_one_line(stwo({"plan", "--scenario", "bad.json", "--method", "stwo", "--out", "x.json"}), 1,
                  "bad.json: links[0].capacity_gbps: missing required field; links[0] has \"capcity_gbps\": did "
                  "you mean capacity_gbps?");
  // A known field of another name is no misspelling: x is missing, y is there.
  s = json::parse(slurp(path("s.json")));
  s["base_stations"][0].erase("x");
  write(path("bad.json"), s.dump());
  const ProcessResult r = stwo({"plan", "--scenario", "bad.json", "--method", "stwo", "--out", "x.json"});
  expect_one_line(r, 1, "base_stations[0].x: missing required field");
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("x.json")));
}

TEST_F(FirstHour, ReproduceRefusesAForeignDirectoryAndDocumentsQuick) {
  fs::create_directories(path("mine"));
  write(path("mine") / "notes.txt", "precious\n");
  expect_one_line(stwo({"reproduce", "--quick", "--out", "mine"}), 1,
                  "--out mine: a non-empty directory that is not a reproduce output");
  EXPECT_EQ(slurp(path("mine") / "notes.txt"), "precious\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(path("mine")), fs::directory_iterator()), 1);
  EXPECT_EQ(stwo({"reproduce", "--quick", "--seeds", "3", "--out", "q"}).status, 2);
  EXPECT_FALSE(fs::exists(path("q")));
  const ProcessResult help = stwo({"reproduce", "--help"});
  EXPECT_NE(help.out.find("--quick"), std::string::npos) << help.out;
}

TEST_F(FirstHour, ReproduceQuickRunsOneSeedWithoutTheBeyondSweeps) {
  fs::create_directories(path("tools"));
  write(path("tools") / "report.py", "import pathlib, sys\npathlib.Path(sys.argv[1], 'REPORT.md').write_text('ok')\n");
  const std::map<std::string, std::string> env = {{"STWO_TOOLS_DIR", path("tools").string()}};
  const ProcessResult r = stwo({"reproduce", "--quick", "--threads", "2", "--out", "q"}, env);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json::parse(slurp(path("q") / "uavs" / "sweep.json"))["seeds"], 1);
  EXPECT_FALSE(fs::exists(path("q") / "beyond"));
  EXPECT_TRUE(fs::exists(path("q") / "REPORT.md"));
  // Its own directory: a rerun resumes it.
  const ProcessResult again = stwo({"reproduce", "--quick", "--threads", "2", "--no-figures", "--out", "q"}, env);
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(again.err.find(" run, 0 already done"), std::string::npos) << again.err;
}

TEST_F(FirstHour, NcShowsProgressOnATerminal) {
  // script(1) gives the run a terminal; the bar shows after one second.
  const std::string line = std::string("'") + STWO_BINARY +
                           "' plan --method nc --nc-replan all --uavs 200 --rounds 4 --out nc.json";  // a few seconds
  const ProcessResult r = stwo::test::run_process({"script", "-qec", line, "/dev/null"}, dir_);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("stwo: nc round "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" UAVs, "), std::string::npos) << r.out;
}

}  // namespace

namespace {

// `stwo methods` shows the method registry, and every list of methods a user
// meets (the error of a wrong --method, compare's default rows) is that list.
TEST_F(FirstHour, MethodsCommandListsTheRegistryThatErrorsAndDefaultsUse) {
  const ProcessResult j = stwo({"methods", "--format", "json"});
  ASSERT_EQ(j.status, 0) << j.err;
  const json rows = json::parse(j.out);
  ASSERT_EQ(rows.size(), std::size(stwo::kMethods));
  std::vector<std::string> paper;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].at("name"), stwo::kMethods[i].name);
    EXPECT_EQ(rows[i].at("label"), stwo::kMethods[i].label);
    if (rows[i].at("paper").get<bool>()) paper.push_back(rows[i].at("name"));
  }
  EXPECT_EQ(paper, (std::vector<std::string>{"vanilla", "signal", "optical", "stwo"}));
  const ProcessResult table = stwo({"methods"});
  ASSERT_EQ(table.status, 0) << table.err;
  for (const auto& row : rows) EXPECT_NE(table.out.find(row.at("label").get<std::string>()), std::string::npos);

  const ProcessResult bad = stwo({"plan", "--method", "stwoo", "--out", "r.json"});
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_NE(bad.err.find("did you mean stwo?"), std::string::npos) << bad.err;
  for (const auto& row : rows) EXPECT_NE(bad.err.find(row.at("name").get<std::string>()), std::string::npos) << bad.err;

  const ProcessResult c = stwo({"compare", "--uavs", "4", "--format", "json"});
  ASSERT_EQ(c.status, 0) << c.err;
  std::vector<std::string> compared;
  const json compare = json::parse(c.out);
  for (const auto& row : compare.at("results")) compared.push_back(row.at("method"));
  EXPECT_EQ(compared, paper);
}

}  // namespace
