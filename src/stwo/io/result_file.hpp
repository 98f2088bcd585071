// Reading a result file from disk, for the commands that consume results
// (export, report): errors are prefixed with the path.
#pragma once

#include <string>

#include "stwo/io/result_io.hpp"

namespace stwo {

LoadedResult load_result_file(const std::string& path);

}  // namespace stwo
