// Reading a JSON file with one clear message per failure, naming the path:
// missing, a directory, unreadable, malformed, or a number beyond a double.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace stwo {

nlohmann::json read_json_file(const std::string& path);

}  // namespace stwo
