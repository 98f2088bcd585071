// Progress on stderr for long runs: shown only when stderr is a terminal and
// the run has taken more than a second, so pipes and logs stay clean.
#pragma once

#include <chrono>
#include <string>

namespace stwo::cli {

class Progress {
 public:
  explicit Progress(std::string label, std::string unit = "UAVs");
  ~Progress();
  void update(int done, int total);
  // The label of later updates ("stwo: nc round 2/20").
  void set_label(std::string label) { label_ = std::move(label); }
  void finish();

 private:
  std::string label_;
  std::string unit_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
  bool enabled_;
  bool drawn_ = false;
};

}  // namespace stwo::cli
