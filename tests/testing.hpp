// The test toolkit: what every test executable shares. Numbers compared to a
// relative tolerance, files read whole, processes run without a shell (argv,
// working directory, extra environment; stdout and stderr captured).
// The brute-force oracle and the random scenarios are in support.hpp; the CLI
// fixture (a temporary directory and the real binary) in cli_fixture.hpp.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace stwo::test {

// |a - b| within `rel` of max(1, |b|): what "equal costs" means in the tests
// (sums of ~100 terms in another order differ in the last bits).
inline bool near(double a, double b, double rel = 1e-9) {
  return std::fabs(a - b) <= rel * std::max(1.0, std::fabs(b));
}

// The file's bytes ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ProcessResult {
  int status = -1;  // exit status, or 128 + signal
  std::string out, err;
};

// A started process (fork + execvp, stdin /dev/null); wait() collects it.
class Process {
 public:
  Process(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
          const std::map<std::string, std::string>& env = {})
      : out_(cwd / ".stdout"), err_(cwd / ".stderr") {
    pid_ = ::fork();
    if (pid_ == 0) {
      if (::chdir(cwd.c_str()) != 0) ::_exit(126);
      const int in = ::open("/dev/null", O_RDONLY);
      const int out = ::open(out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (in < 0 || out < 0 || err < 0) ::_exit(126);
      ::dup2(in, 0), ::dup2(out, 1), ::dup2(err, 2);
      for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execvp(args[0], args.data());
      ::_exit(127);
    }
  }
  pid_t pid() const { return pid_; }
  ProcessResult wait() {
    int raw = 0;
    while (::waitpid(pid_, &raw, 0) < 0) {
    }
    ProcessResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : WIFSIGNALED(raw) ? 128 + WTERMSIG(raw) : -1;
    r.out = slurp(out_);
    r.err = slurp(err_);
    std::filesystem::remove(out_);
    std::filesystem::remove(err_);
    return r;
  }

 private:
  pid_t pid_ = -1;
  std::filesystem::path out_, err_;
};

inline ProcessResult run_process(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                                 const std::map<std::string, std::string>& env = {}) {
  return Process(argv, cwd, env).wait();
}

}  // namespace stwo::test
