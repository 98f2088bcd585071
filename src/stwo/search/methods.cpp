// The methods' names (docs/MODEL.md's table) and which of them feed load back.
#include <optional>
#include <string>

#include "stwo/search/planners.hpp"

namespace stwo {

std::string method_name(Method m) {
  switch (m) {
    case Method::Vanilla: return "vanilla";
    case Method::Signal: return "signal";
    case Method::Optical: return "optical";
    case Method::Stwo: return "stwo";
    case Method::Nc: return "nc";
  }
  return "?";
}

std::string method_label(Method m) {
  switch (m) {
    case Method::Vanilla: return "Vanilla A*";
    case Method::Signal: return "Signal-Aware A*";
    case Method::Optical: return "Sequential Optical-only A*";
    case Method::Stwo: return "STWO";
    case Method::Nc: return "STWO-NC";
  }
  return "?";
}

std::optional<Method> parse_method(const std::string& name) {
  for (Method m : kAllMethods)
    if (method_name(m) == name) return m;
  if (name == method_name(Method::Nc)) return Method::Nc;
  return std::nullopt;
}

bool uses_load_feedback(Method m) { return m == Method::Optical || m == Method::Stwo || m == Method::Nc; }

}  // namespace stwo
