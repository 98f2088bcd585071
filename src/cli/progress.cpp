#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace stwo::cli {

Progress::Progress(std::string label, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      start_(std::chrono::steady_clock::now()),
      enabled_(::isatty(2) == 1) {}

Progress::~Progress() { finish(); }

void Progress::update(int done, int total) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < 1.0) return;
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100) && done < total) return;
  last_draw_ = now;
  const double eta = done > 0 ? elapsed * (total - done) / done : 0.0;
  const int width = 30, filled = total > 0 ? width * done / total : width;
  std::fprintf(stderr, "\r%s [%.*s%*s] %d/%d %s, %.1f s, ETA %.1f s   ", label_.c_str(), filled,
               "##############################", width - filled, "", done, total, unit_.c_str(), elapsed, eta);
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace stwo::cli
