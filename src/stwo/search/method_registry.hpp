// The one list of planning methods. Every name, label and property that the
// command line (help, errors, defaults), sweeps, the Python module, the report
// and the tests show or iterate over is read from kMethods; with_policy()
// (planners.cpp) maps each Method to its cost policy.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace stwo {

enum class Method { Vanilla, Signal, Optical, Stwo, Nc };

struct MethodInfo {
  Method id;
  std::string_view name;   // command-line and file name
  std::string_view label;  // the paper's name, used in tables and figures
  bool load_feedback;      // plans each UAV against the load of those before it
  bool paper;              // one of the paper's four: the default of compare, sweep and reproduce
  bool bookable;           // plans one UAV at a time, so `stwo serve` can book it (NC re-plans the fleet)
};

inline constexpr MethodInfo kMethods[] = {
    {Method::Vanilla, "vanilla", "Vanilla A*", false, true, true},
    {Method::Signal, "signal", "Signal-Aware A*", false, true, true},
    {Method::Optical, "optical", "Sequential Optical-only A*", true, true, true},
    {Method::Stwo, "stwo", "STWO", true, true, true},
    {Method::Nc, "nc", "STWO-NC", true, false, false},  // negotiated.hpp
};

// Row i describes the method with enum value i, so a look-up is an index.
inline constexpr bool kMethodsIndexed = [] {
  for (std::size_t i = 0; i < std::size(kMethods); ++i)
    if (static_cast<std::size_t>(kMethods[i].id) != i) return false;
  return true;
}();
static_assert(kMethodsIndexed, "kMethods: row i must describe Method value i");

constexpr const MethodInfo& method_info(Method m) { return kMethods[static_cast<std::size_t>(m)]; }

// The paper's four methods, in table order.
inline constexpr auto kPaperMethods = [] {
  constexpr std::size_t n = static_cast<std::size_t>(
      std::count_if(std::begin(kMethods), std::end(kMethods), [](const MethodInfo& i) { return i.paper; }));
  std::array<Method, n> out{};
  std::size_t k = 0;
  for (const MethodInfo& i : kMethods)
    if (i.paper) out[k++] = i.id;
  return out;
}();

inline std::string method_name(Method m) { return std::string(method_info(m).name); }
inline std::string method_label(Method m) { return std::string(method_info(m).label); }
inline bool uses_load_feedback(Method m) { return method_info(m).load_feedback; }

inline std::optional<Method> parse_method(std::string_view name) {
  for (const MethodInfo& i : kMethods)
    if (i.name == name) return i.id;
  return std::nullopt;
}

// The names of the methods that pass `keep` (default: all), joined by `sep`:
// method_names(", ") is "vanilla, signal, optical, stwo, nc".
template <class Keep>
std::string method_names(std::string_view sep, Keep keep) {
  std::string out;
  for (const MethodInfo& i : kMethods)
    if (keep(i)) out += (out.empty() ? "" : std::string(sep)) + std::string(i.name);
  return out;
}
inline std::string method_names(std::string_view sep) {
  return method_names(sep, [](const MethodInfo&) { return true; });
}

}  // namespace stwo
