// `stwo generate`: a random synthetic city scenario.
#include <iostream>
#include "stwo/io/files.hpp"
#include "stwo/io/scenario_io.hpp"
#include "stwo/model/generator.hpp"

#include "common.hpp"

namespace stwo::cli {
namespace {

using nlohmann::json;

int cmd_generate(const CityOptions& o, const std::string& out) {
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
  auto* g = app.add_subcommand("generate", "Write a random synthetic city scenario");
  g->add_option("--width", city->width, "Grid nodes along x")->capture_default_str();
  g->add_option("--height", city->height, "Grid nodes along y")->capture_default_str();
  g->add_option("--resolution-m", city->resolution_m, "Node spacing, m")->capture_default_str();
  g->add_option("--buildings", city->buildings, "Number of buildings")->capture_default_str();
  g->add_option("--min-height-m", city->building_min_height_m, "Lowest building, m")->capture_default_str();
  g->add_option("--max-height-m", city->building_max_height_m, "Tallest building, m")->capture_default_str();
  g->add_option("--bs", city->base_stations, "Number of base stations")->capture_default_str();
  g->add_option("--aggs", city->aggregation_nodes, "Number of aggregation nodes")->capture_default_str();
  g->add_option("--uavs", city->uavs, "Number of UAVs")->capture_default_str();
  g->add_option("--rate-mbps", city->rate_mbps, "Rate of every UAV, Mbps")->capture_default_str();
  g->add_option("--bs-agg-gbps", city->bs_agg_gbps, "BS-AGG link capacity, Gbps")->capture_default_str();
  g->add_option("--agg-core-gbps", city->agg_core_gbps, "AGG-Core link capacity, Gbps")->capture_default_str();
  g->add_option("--seed", city->seed, "Random seed")->capture_default_str();
  g->add_option("--out", *out, "Output scenario JSON")->required();
  g->callback([&action, city, out] { action = [city, out] { return cmd_generate(*city, *out); }; });
}

}  // namespace stwo::cli
