// `stwo generate`: a random synthetic city scenario.
#include <functional>
#include <iostream>
#include <utility>
#include <vector>
#include "stwo/io/files.hpp"
#include "stwo/io/scenario_io.hpp"
#include "stwo/model/generator.hpp"

#include "common.hpp"

namespace stwo::cli {
namespace {

using nlohmann::json;

int cmd_generate(const CityOptions& o, const std::string& out) {
  refuse_directory_output(out, "scenario.json");
  Scenario s;
  try {
    s = generate_city(o);
  } catch (const InputError& e) {
    throw UsageError(e.what());  // every generate input is an option
  }
  write_file_atomic(out, scenario_to_json(s).dump(2) + "\n");
  std::cerr << "stwo: wrote " << out << " (" << s.grid.width << " x " << s.grid.height << " grid, "
            << s.base_stations.size() << " BSs, " << s.uavs.size() << " UAVs)\n";
  return 0;
}

}  // namespace

void add_generate_command(CLI::App& app, Action& action) {
  auto city = std::make_shared<CityOptions>();
  auto out = std::make_shared<std::string>();
  auto preset = std::make_shared<std::string>();
  auto floor = std::make_shared<double>(0.0);
  auto* g = app.add_subcommand("generate", "Write a random synthetic city scenario");
  // Each option also records how to copy itself onto a preset, so that
  // explicit options override `--preset`.
  using Copy = std::function<void(const CityOptions&, CityOptions&)>;
  auto explicit_options = std::make_shared<std::vector<std::pair<CLI::Option*, Copy>>>();
  auto add = [&](const char* name, auto CityOptions::*field, const char* help) {
    CLI::Option* opt = g->add_option(name, (*city).*field, help)->capture_default_str();
    explicit_options->push_back({opt, [field](const CityOptions& from, CityOptions& to) { to.*field = from.*field; }});
  };
  add("--width", &CityOptions::width, "Grid nodes along x");
  add("--height", &CityOptions::height, "Grid nodes along y");
  add("--resolution-m", &CityOptions::resolution_m, "Node spacing, m");
  add("--buildings", &CityOptions::buildings, "Number of buildings");
  add("--min-height-m", &CityOptions::building_min_height_m, "Lowest building, m");
  add("--max-height-m", &CityOptions::building_max_height_m, "Tallest building, m");
  add("--bs", &CityOptions::base_stations, "Number of base stations");
  add("--aggs", &CityOptions::aggregation_nodes, "Number of aggregation nodes");
  add("--uavs", &CityOptions::uavs, "Number of UAVs");
  add("--rate-mbps", &CityOptions::rate_mbps, "Rate of every UAV, Mbps");
  add("--bs-agg-gbps", &CityOptions::bs_agg_gbps, "BS-AGG link capacity, Gbps");
  add("--agg-core-gbps", &CityOptions::agg_core_gbps, "AGG-Core link capacity, Gbps");
  add("--seed", &CityOptions::seed, "Random seed");
  add("--goals", &CityOptions::goals, "Goals drawn from this many hub nodes");
  add("--departure-window", &CityOptions::departure_window, "Departures uniform in [0, W] steps");
  CLI::Option* floor_opt = g->add_option("--rsrp-min-dbm", *floor, "Attach floor radio.rsrp_min_dbm (default: none)");
  g->add_option("--preset", *preset,
                "district (400 x 400, 20 BSs, 300 UAVs, 4 goals) or city (1000 x 1000, 100 BSs, "
                "1000 UAVs, 10 goals); explicit options override it")
      ->check(CLI::IsMember({"district", "city"}));
  g->add_option("--out", *out, "Output scenario JSON")->required();
  g->callback([&action, city, out, preset, floor, floor_opt, explicit_options] {
    if (floor_opt->count() > 0) city->rsrp_min_dbm = *floor;
    if (!preset->empty()) {
      CityOptions chosen;
      chosen.seed = city->seed;
      apply_city_preset(*preset, chosen);
      for (const auto& [opt, copy] : *explicit_options)
        if (opt->count() > 0) copy(*city, chosen);
      if (floor_opt->count() > 0) chosen.rsrp_min_dbm = *floor;
      *city = chosen;
    }
    action = [city, out] { return cmd_generate(*city, *out); };
  });
}

}  // namespace stwo::cli
