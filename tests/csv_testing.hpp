// CSV helpers shared by the sweep tests.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace stwo::test {

// The CSV text without its timing columns (wall_ms and its statistics): the
// only columns allowed to differ between reruns, thread counts and shards.
inline std::string without_timing(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> keep;
  bool header = true;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::size_t i = 0;
    while (std::getline(ss, cell, ',')) {
      if (header) keep.push_back(cell.rfind("wall_ms", 0) != 0);
      if (i < keep.size() && keep[i]) out += cell + ',';
      ++i;
    }
    header = false;
    out += '\n';
  }
  return out;
}

}  // namespace stwo::test
