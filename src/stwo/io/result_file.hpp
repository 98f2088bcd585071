// Reading a result file from disk, for the commands that consume results
// (export, report): errors are prefixed with the path.
#pragma once

#include <string>

#include "stwo/io/result_io.hpp"

namespace stwo {

LoadedResult load_result_file(const std::string& path);

// What consumers index by: per UAV a path, serving BSs and RSRP of one entry
// per step departure..arrival, BS indices in range, one load series per link.
// Throws InputError naming the UAV ("uavs[3] (id 3): ...") or "links".
void check_result_complete(const LoadedResult& r);

}  // namespace stwo
