#include "stwo/io/json_file.hpp"

#include <filesystem>
#include <system_error>

#include "stwo/io/files.hpp"
#include "stwo/model/scenario.hpp"

namespace stwo {

namespace {
// nlohmann's what() starts with "[json.exception.out_of_range.406] "; the
// user needs the rest.
std::string without_tag(const std::string& what) {
  const auto close = what.find("] ");
  return close == std::string::npos ? what : what.substr(close + 2);
}
}  // namespace

nlohmann::json read_json_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, not a JSON file");
  const std::string text = read_text_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": malformed JSON (" + e.what() + ")");
  } catch (const nlohmann::json::out_of_range& e) {  // 406: a number beyond +-1.8e308
    throw InputError(path + ": malformed JSON: " + without_tag(e.what()) +
                     " (the number does not fit a double, largest about 1.8e308)");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": malformed JSON: " + without_tag(e.what()));
  }
}

}  // namespace stwo
