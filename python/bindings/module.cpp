// stwo._core: the native half of the `stwo` Python module (docs/PYTHON.md). It runs
// the C++ library through the code paths the CLI sits on too (stwo/run:
// compile_world, run_plan; result_to_json), so a Result's to_json() is the text
// `stwo plan --no-timing --out` writes, byte for byte. python/stwo/__init__.py
// holds the Python-side API on top.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <iomanip>
#include <sstream>

#include "stwo/run/options.hpp"
#include "stwo/run/plan_run.hpp"
#include "stwo/run/world_setup.hpp"
#include "stwo/model/metrics.hpp"
#include "stwo/io/result_io.hpp"
#include "stwo/io/scenario_io.hpp"
#include "stwo/model/default_scenario.hpp"

namespace py = pybind11;

namespace stwo::python {
namespace {

// A scenario as loaded: overrides and UAV generation apply when it is planned,
// exactly as `stwo plan --scenario FILE [overrides]` applies them.
struct PyScenario {
  Scenario scenario;
  std::string source;  // prefixes error messages: the file, "default scenario", ...
};

// One method's plan; the World is shared by the results of one compare().
struct PyResult {
  std::shared_ptr<const World> world;
  PlanResult plan;
  Metrics metrics;
  std::string source;
};

// The overrides of plan/compare, as the CLI's options.
struct PlanArgs {
  run::ScenarioOptions scenario;
  run::SearchArgs search;
};

PlanArgs plan_args(std::optional<int> uavs, std::optional<long long> seed, std::optional<double> rate_mbps,
                   std::optional<double> agg_core_gbps, std::optional<double> bs_agg_gbps, std::optional<int> horizon,
                   bool allow_wait, std::optional<double> handover_cost, bool own_traffic, double table_memory_mb,
                   bool tables) {
  PlanArgs a;
  a.scenario.uavs = uavs;
  a.scenario.seed = seed;
  a.scenario.rate_mbps = rate_mbps;
  a.scenario.agg_core_gbps = agg_core_gbps;
  a.scenario.bs_agg_gbps = bs_agg_gbps;
  a.scenario.horizon = horizon;
  a.scenario.allow_wait = allow_wait;
  a.scenario.handover_cost = handover_cost;
  a.scenario.own_traffic = own_traffic;
  if (!(table_memory_mb > 0)) throw run::UsageError("--table-memory-mb must be a positive number");
  a.search.table_memory_mb = table_memory_mb;
  a.search.no_tables = !tables;
  return a;
}

// Runs with the GIL released (see the bindings): no Python objects in here.
// `option` names the methods in messages, as the CLI: --method (plan) or --methods (compare).
std::vector<PyResult> plan_methods(const PyScenario& s, const std::vector<std::string>& method_names,
                                   const std::string& option, const PlanArgs& args) {
  const std::vector<Method> methods = run::parse_methods(method_names, option);
  std::shared_ptr<const World> world = run::compile_world(s.scenario, args.scenario, s.source);
  std::vector<PyResult> results;
  for (Method m : methods) {
    PlanResult r = run::run_plan(*world, m, s.source, args.search);
    Metrics metrics = compute_metrics(*world, r.uavs);
    results.push_back({world, std::move(r), std::move(metrics), s.source});
  }
  return results;
}

PyScenario load_file(const std::string& path) {
  PyScenario s{load_scenario_file(path), path};
  run::compile_world(s.scenario, {}, s.source);  // refuse now what `stwo plan` would refuse
  return s;
}

PyScenario from_text(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source + ": malformed JSON (" + e.what() + ")");
  }
  PyScenario s;
  s.source = source;
  try {
    s.scenario = scenario_from_json(j);
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
  run::compile_world(s.scenario, {}, s.source);
  return s;
}

PyScenario embedded_default(std::optional<int> uavs, std::optional<long long> seed) {
  run::ScenarioOptions o;
  o.uavs = uavs;
  o.seed = seed;
  const auto world = run::compile_world(default_scenario(), o, "default scenario");
  return {world->scenario(), "default scenario"};
}

// The resolved scenario, as `stwo scenario --out` writes it.
std::string resolved_text(const PyScenario& s) {
  const auto world = run::compile_world(s.scenario, {}, s.source);
  return scenario_to_json(world->scenario()).dump(2) + "\n";
}

std::string percent(double ratio) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << 100 * ratio;
  return s.str();
}

py::object json_to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

py::list paths(const PyResult& r) {
  py::list out;
  for (const auto& u : r.plan.uavs) {
    py::array_t<std::int32_t> a({static_cast<py::ssize_t>(u.nodes.size()), py::ssize_t{2}});
    auto v = a.mutable_unchecked<2>();
    for (std::size_t s = 0; s < u.nodes.size(); ++s) {
      v(s, 0) = r.world->node_i(u.nodes[s]);
      v(s, 1) = r.world->node_j(u.nodes[s]);
    }
    out.append(std::move(a));
  }
  return out;
}

py::list serving(const PyResult& r) {
  py::list out;
  for (const auto& u : r.plan.uavs) {
    py::array_t<std::int32_t> a(static_cast<py::ssize_t>(u.serving.size()));
    auto v = a.mutable_unchecked<1>();
    for (std::size_t s = 0; s < u.serving.size(); ++s) v(s) = u.serving[s];
    out.append(std::move(a));
  }
  return out;
}

// Per step, the RSRP at the serving BS, as the result file's rsrp_dbm.
py::list rsrp(const PyResult& r) {
  py::list out;
  for (const auto& u : r.plan.uavs) {
    py::array_t<double> a(static_cast<py::ssize_t>(u.nodes.size()));
    auto v = a.mutable_unchecked<1>();
    for (std::size_t s = 0; s < u.nodes.size(); ++s) v(s) = r.world->rsrp(u.nodes[s], u.serving[s]);
    out.append(std::move(a));
  }
  return out;
}

// Links x steps (t = 0..T_end), Gbps, background included: the result file's load_gbps.
py::array_t<double> link_loads(const PyResult& r) {
  const auto loads = link_loads_gbps(*r.world, r.plan.uavs);
  const std::size_t steps = loads.empty() ? 0 : loads.front().size();
  py::array_t<double> a({static_cast<py::ssize_t>(loads.size()), static_cast<py::ssize_t>(steps)});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t l = 0; l < loads.size(); ++l)
    for (std::size_t t = 0; t < steps; ++t) v(l, t) = loads[l][t];
  return a;
}

py::dict stats(const PyResult& r) {
  py::dict d;
  d["wall_ms"] = r.plan.wall_ms;
  d["expansions"] = r.plan.expansions;
  return d;
}

void translate_errors() {
  // Bad input and bad options raise ValueError with the CLI's message.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const run::UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
}

}  // namespace
}  // namespace stwo::python

PYBIND11_MODULE(_core, m) {
  using namespace stwo::python;
  m.doc() = "Native part of the stwo module; use `import stwo`.";
  translate_errors();
  m.attr("VERSION") = STWO_VERSION;
  // The method registry (stwo/search/method_registry.hpp), one dict per method.
  py::list registry;
  for (const stwo::MethodInfo& i : stwo::kMethods)
    registry.append(py::dict(py::arg("name") = std::string(i.name), py::arg("label") = std::string(i.label),
                             py::arg("load_feedback") = i.load_feedback, py::arg("reads_load") = i.reads_load,
                             py::arg("one_pass") = i.one_pass, py::arg("paper") = i.paper,
                             py::arg("bookable") = i.bookable));
  m.attr("METHOD_REGISTRY") = registry;
  m.attr("DEFAULT_TABLE_MEMORY_MB") = stwo::PlanOptions{}.table_memory_mb;

  py::class_<PyScenario>(m, "Scenario", "A scenario as loaded; plan() applies overrides and draws UAVs.")
      .def_property_readonly("name", [](const PyScenario& s) { return s.scenario.name; })
      .def_property_readonly(
          "source", [](const PyScenario& s) { return s.source; },
          "What error messages name: the file, 'default scenario' or 'scenario dict'.")
      .def("to_json", &resolved_text, py::call_guard<py::gil_scoped_release>(),
           "The resolved scenario (UAVs listed), the text `stwo scenario --out` writes.")
      .def("__repr__", [](const PyScenario& s) {
        return "<stwo.Scenario '" + s.scenario.name + "' from " + s.source + ", grid " +
               std::to_string(s.scenario.grid.width) + " x " + std::to_string(s.scenario.grid.height) + ">";
      });

  py::class_<PyResult>(m, "Result", "One method's plan of every UAV (a result file, in memory).")
      .def_property_readonly("method", [](const PyResult& r) { return stwo::method_name(r.plan.method); })
      .def_property_readonly("metrics",
                             [](const PyResult& r) { return json_to_python(stwo::metrics_to_json(r.metrics)); })
      .def_property_readonly("stats", &stats)
      .def_property_readonly("uav_ids",
                             [](const PyResult& r) {
                               std::vector<int> ids;
                               for (const auto& u : r.plan.uavs) ids.push_back(u.id);
                               return py::array_t<std::int32_t>(py::cast(ids));
                             })
      .def_property_readonly("paths", &paths, "Per UAV, int32 (T_k, 2): grid [i, j] per step.")
      .def_property_readonly("serving", &serving, "Per UAV, int32 (T_k,): serving BS index per step.")
      .def_property_readonly("rsrp", &rsrp, "Per UAV, float64 (T_k,): RSRP (dBm) at the serving BS.")
      .def_property_readonly("link_loads", &link_loads, "float64 (links, steps): load in Gbps.")
      .def_property_readonly("link_names",
                             [](const PyResult& r) {
                               std::vector<std::string> names;
                               for (const auto& l : r.world->scenario().links) names.push_back(l.name);
                               return names;
                             })
      .def_property_readonly(
          "link_capacities",
          [](const PyResult& r) {
            std::vector<double> caps;
            for (const auto& l : r.world->scenario().links) caps.push_back(l.capacity_gbps);
            return py::array_t<double>(py::cast(caps));
          },
          "float64 (links,): capacity in Gbps.")
      .def_property_readonly("scenario",
                             [](const PyResult& r) {
                               return PyScenario{r.world->scenario(), r.source};
                             })
      .def(
          "to_json",
          [](const PyResult& r, bool timing) {
            return stwo::result_to_json(*r.world, r.plan, r.metrics, timing).dump() + "\n";
          },
          py::arg("timing") = false, py::call_guard<py::gil_scoped_release>(),
          "The result file's text; timing=False is `stwo plan --no-timing`.")
      .def("__repr__", [](const PyResult& r) {
        return "<stwo.Result " + stwo::method_name(r.plan.method) + ", " + std::to_string(r.plan.uavs.size()) +
               " UAVs, peak load " + percent(r.metrics.peak_load) + " %>";
      });

  m.def("load_scenario_file", &load_file, py::arg("path"), py::call_guard<py::gil_scoped_release>());
  m.def("scenario_from_text", &from_text, py::arg("text"), py::arg("source"), py::call_guard<py::gil_scoped_release>());
  m.def("default_scenario", &embedded_default, py::arg("uavs") = py::none(), py::arg("seed") = py::none(),
        py::call_guard<py::gil_scoped_release>());
  m.def(
      "plan_methods",
      [](const PyScenario& s, const std::vector<std::string>& methods, const std::string& option,
         std::optional<int> uavs, std::optional<long long> seed, std::optional<double> rate_mbps,
         std::optional<double> agg_core_gbps, std::optional<double> bs_agg_gbps, std::optional<int> horizon,
         bool allow_wait, std::optional<double> handover_cost, bool own_traffic, double table_memory_mb, bool tables) {
        return plan_methods(s, methods, option,
                            plan_args(uavs, seed, rate_mbps, agg_core_gbps, bs_agg_gbps, horizon, allow_wait,
                                      handover_cost, own_traffic, table_memory_mb, tables));
      },
      py::arg("scenario"), py::arg("methods"), py::arg("option") = "--methods", py::kw_only(),
      py::arg("uavs") = py::none(), py::arg("seed") = py::none(), py::arg("rate_mbps") = py::none(),
      py::arg("agg_core_gbps") = py::none(), py::arg("bs_agg_gbps") = py::none(), py::arg("horizon") = py::none(),
      py::arg("allow_wait") = false, py::arg("handover_cost") = py::none(), py::arg("own_traffic") = false,
      py::arg("table_memory_mb") = stwo::PlanOptions{}.table_memory_mb, py::arg("tables") = true,
      py::call_guard<py::gil_scoped_release>(),
      "Plans the scenario with each method on one compiled World, the GIL released.");
}
