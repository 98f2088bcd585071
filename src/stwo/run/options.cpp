#include "stwo/run/options.hpp"

#include "stwo/model/validate.hpp"

namespace stwo::run {

std::vector<std::string> split_list(const std::vector<std::string>& values, const std::string& option) {
  std::vector<std::string> items;
  for (const std::string& v : values) {
    std::size_t start = 0, place = 1;
    for (;; ++place) {
      const std::size_t comma = v.find(',', start);
      const std::string item = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      if (item.empty())
        throw UsageError(option + ": item " + std::to_string(place) + " of \"" + v +
                         "\" is empty; separate the names by single commas");
      items.push_back(item);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return items;
}

std::string unknown_item(const std::string& option, const std::string& what, const std::string& item,
                         const std::vector<std::string>& known) {
  std::string expected;
  for (std::size_t i = 0; i < known.size(); ++i)
    expected += (i == 0 ? "" : i + 1 == known.size() ? " or " : ", ") + known[i];
  const std::string near = nearest_name(item, known);
  return option + ": unknown " + what + " \"" + item + "\"" + (near.empty() ? "" : "; did you mean " + near + "?") +
         " (expected " + expected + ")";
}

std::vector<std::string> paper_method_names() {
  std::vector<std::string> out;
  for (Method m : kPaperMethods) out.push_back(method_name(m));
  return out;
}

std::vector<Method> parse_methods(const std::vector<std::string>& names, const std::string& option) {
  std::vector<Method> out;
  std::vector<std::string> known;
  for (const MethodInfo& i : kMethods) known.emplace_back(i.name);
  for (const auto& n : split_list(names, option)) {
    auto m = parse_method(n);
    if (!m) throw UsageError(unknown_item(option, "method", n, known));
    out.push_back(*m);
  }
  if (out.empty()) throw UsageError(option + ": give at least one method");
  return out;
}

}  // namespace stwo::run
