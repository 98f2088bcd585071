// Option values the CLI, the Python module and other front ends share: the
// error for a bad one, comma-separated lists and method names (checked
// against the method registry, an unknown name answered with the nearest).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "stwo/search/method_registry.hpp"

namespace stwo::run {

// A bad option value or argument (the CLI exits 2), as opposed to bad input
// in a file (InputError, exit 1).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The comma-separated items of an option's values ("stwo,nc", or several
// values): an empty item ("stwo,,nc", a trailing comma, "") is a UsageError
// naming the option, the value and the item's place.
std::vector<std::string> split_list(const std::vector<std::string>& values, const std::string& option);

// The message for an item that is none of `known`:
// 'OPTION: unknown WHAT "ITEM"; did you mean X? (expected a, b or c)'.
std::string unknown_item(const std::string& option, const std::string& what, const std::string& item,
                         const std::vector<std::string>& known);

// The paper's four method names (the default of --methods).
std::vector<std::string> paper_method_names();

// Method names, each value a comma-separated list (split_list); an unknown
// name is a UsageError naming the nearest registered one.
std::vector<Method> parse_methods(const std::vector<std::string>& names, const std::string& option);

}  // namespace stwo::run
