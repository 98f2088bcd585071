// The one list of planning methods. Every name, label and property that the
// command line (help, errors, defaults), sweeps, the Python module, the report
// and the tests show or iterate over is read from kMethods; with_policy()
// (policies.hpp) maps each Method to its cost policy.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace stwo {

enum class Method { Vanilla, Signal, Optical, Stwo, Nc, StwoStatic };

struct MethodInfo {
  Method id;
  std::string_view name;   // command-line and file name
  std::string_view label;  // the paper's name, used in tables and figures
  bool load_feedback;      // plans each UAV against the load of those before it
  bool reads_load;         // its node cost reads the link load: it keeps cost-to-go tables (checked in with_policy)
  bool one_pass;           // planned in one pass, UAV after UAV, by its policy alone (NC re-plans in rounds)
  bool paper;              // one of the paper's four: the default of compare, sweep and reproduce
  bool bookable;           // `stwo serve` can book it: one pass, and any load it reads is the live one
};

inline constexpr MethodInfo kMethods[] = {
    {.id = Method::Vanilla,
     .name = "vanilla",
     .label = "Vanilla A*",
     .load_feedback = false,
     .reads_load = false,
     .one_pass = true,
     .paper = true,
     .bookable = true},
    {.id = Method::Signal,
     .name = "signal",
     .label = "Signal-Aware A*",
     .load_feedback = false,
     .reads_load = false,
     .one_pass = true,
     .paper = true,
     .bookable = true},
    {.id = Method::Optical,
     .name = "optical",
     .label = "Sequential Optical-only A*",
     .load_feedback = true,
     .reads_load = true,
     .one_pass = true,
     .paper = true,
     .bookable = true},
    {.id = Method::Stwo,
     .name = "stwo",
     .label = "STWO",
     .load_feedback = true,
     .reads_load = true,
     .one_pass = true,
     .paper = true,
     .bookable = true},
    {.id = Method::Nc,
     .name = "nc",
     .label = "STWO-NC",
     .load_feedback = true,
     .reads_load = true,
     .one_pass = false,
     .paper = false,
     .bookable = false},  // negotiated.hpp
    // STWO's cost against the background load alone: every UAV plans as if it
    // flew by itself, which isolates what the sequential load feedback buys.
    {.id = Method::StwoStatic,
     .name = "stwo-static",
     .label = "STWO, static load",
     .load_feedback = false,
     .reads_load = true,
     .one_pass = true,
     .paper = false,
     .bookable = false},
};

// Row i describes the method with enum value i, so a look-up is an index.
inline constexpr bool kMethodsIndexed = [] {
  for (std::size_t i = 0; i < std::size(kMethods); ++i)
    if (static_cast<std::size_t>(kMethods[i].id) != i) return false;
  return true;
}();
static_assert(kMethodsIndexed, "kMethods: row i must describe Method value i");

constexpr const MethodInfo& method_info(Method m) { return kMethods[static_cast<std::size_t>(m)]; }

// The methods whose row passes `keep`, in registry order, as a constexpr array.
template <auto keep>
constexpr auto methods_where() {
  constexpr std::size_t n = static_cast<std::size_t>(std::count_if(std::begin(kMethods), std::end(kMethods), keep));
  std::array<Method, n> out{};
  std::size_t k = 0;
  for (const MethodInfo& i : kMethods)
    if (keep(i)) out[k++] = i.id;
  return out;
}

// The paper's four methods, in table order.
inline constexpr auto kPaperMethods = methods_where<[](const MethodInfo& i) { return i.paper; }>();
// Every method planned in one pass by its policy: what the brute-force tests prove optimal UAV by UAV.
inline constexpr auto kOnePassMethods = methods_where<[](const MethodInfo& i) { return i.one_pass; }>();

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
