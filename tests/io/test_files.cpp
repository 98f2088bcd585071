// Atomic writes that never follow a planted link and leave nothing behind on
// failure; the same-file guard; the sweep job-file reader.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "stwo/io/files.hpp"
#include "stwo/model/scenario.hpp"
#include "stwo/sweep/sweep.hpp"
#include "temp_dir.hpp"

using namespace stwo;
namespace fs = std::filesystem;

namespace {

class Files : public stwo_testing::TempDirTest {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  int entries() const {
    return static_cast<int>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
};

TEST_F(Files, AtomicWriteNeverFollowsAPlantedSymlink) {
  std::ofstream(path("victim")) << "keep";
  // The old temporary name was predictable (OUT.tmp-PID) and followed links.
  fs::create_symlink(path("victim"), path("out.json.tmp-" + std::to_string(::getpid())));
  fs::create_symlink(path("victim"), path("linked.json"));
  write_file_atomic(path("out.json"), "new");
  write_file_atomic(path("linked.json"), "replaced");
  EXPECT_EQ(read_text_file(path("victim")), "keep");
  EXPECT_EQ(read_text_file(path("out.json")), "new");
  EXPECT_FALSE(fs::is_symlink(path("linked.json")));  // the link itself is replaced
  EXPECT_EQ(read_text_file(path("linked.json")), "replaced");
  EXPECT_EQ(entries(), 4);  // victim, planted link, out.json, linked.json: no temporaries
}

TEST_F(Files, AtomicWriteGivesTheUmaskModeAndCleansUpOnFailure) {
  const mode_t old = ::umask(022);
  write_file_atomic(path("a.txt"), "x");
  ::umask(old);
  struct stat st {};
  ASSERT_EQ(::stat(path("a.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  // Renaming over a non-empty directory fails: the temporary file goes too.
  fs::create_directories(path("busy/inner"));
  EXPECT_THROW(write_file_atomic(path("busy"), "x"), InputError);
  EXPECT_THROW(write_file_atomic(path("no/such/dir/f"), "x"), InputError);
  EXPECT_EQ(entries(), 2);
  try {
    read_text_file(path("busy"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("busy: cannot read (is a directory)"), std::string::npos);
  }
}

TEST_F(Files, SameFileIsRecognisedHoweverItIsSpelled) {
  std::ofstream(path("in.json")) << "{}";
  fs::create_directories(path("sub"));
  fs::create_symlink(path("in.json"), path("link.json"));
  EXPECT_THROW(refuse_same_file(path("in.json"), path("in.json"), "input"), InputError);
  EXPECT_THROW(refuse_same_file(path("sub/../in.json"), path("in.json"), "input"), InputError);
  EXPECT_THROW(refuse_same_file(path("link.json"), path("in.json"), "input"), InputError);
  EXPECT_THROW(refuse_same_file(path("new/.."), dir_.string(), "input"), InputError);
  EXPECT_NO_THROW(refuse_same_file(path("out.json"), path("in.json"), "input"));
  EXPECT_NO_THROW(refuse_same_file(path("out.json"), "", "input"));
}

TEST(JobFiles, OnlyACompleteFileOfTheJobIsAccepted) {
  SweepSpec spec;
  spec.vary = {parse_vary("uavs=4,5"), parse_vary("rate_mbps=800.5")};
  spec.seeds = 2;
  spec.methods = {Method::Vanilla, Method::Stwo};
  const SweepJob job = sweep_jobs(spec)[3];  // uavs 5, seed 2
  const std::string metrics = ",1.5,0,0.25,1,1.5,-78.5,900.25,97,12,null,0.5,40,3.125,1234\n";
  const std::string good = "3,5,800.5,2,vanilla" + metrics + "3,5,800.5,2,stwo" + metrics;
  std::string why;
  const auto rows = parse_job_file(good, spec, job, &why);
  ASSERT_TRUE(rows) << why;
  ASSERT_EQ(rows->size(), 2u);
  EXPECT_EQ((*rows)[1][3], "stwo");
  EXPECT_EQ((*rows)[1].size(), 18u);
  const std::pair<std::string, std::string> bad[] = {
      {"", "empty job file"},
      {good.substr(0, good.size() - 3), "truncated"},
      {"3,5,800.5,2,vanilla" + metrics, "1 of 2 method rows"},
      {good + "3,5,800.5,2,stwo" + metrics, "more rows"},
      {"2,5,800.5,2,vanilla" + metrics + "2,5,800.5,2,stwo" + metrics, "not a row of job 3"},
      {"3,4,800.5,2,vanilla" + metrics + "3,5,800.5,2,stwo" + metrics, "uavs is 4"},
      {"3,5,800.5,1,vanilla" + metrics + "3,5,800.5,2,stwo" + metrics, "seed"},
      {"3,5,800.5,2,stwo" + metrics + "3,5,800.5,2,vanilla" + metrics, "method stwo, expected vanilla"},
      {"3,5,800.5,2,vanilla,1.5\n" + std::string("3,5,800.5,2,stwo") + metrics, "columns"},
      {"3,5,800.5,2,vanilla,x" + metrics.substr(4) + "3,5,800.5,2,stwo" + metrics, "not a number"},
      {"\xff\xfe,\n", "not a row"}};
  for (const auto& [text, reason] : bad) {
    why.clear();
    EXPECT_FALSE(parse_job_file(text, spec, job, &why)) << text;
    EXPECT_NE(why.find(reason), std::string::npos) << text << ": " << why;
  }
}

}  // namespace
