// `stwo import` (docs/FORMATS.md): a scenario from real buildings and cell sites.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "stwo/io/files.hpp"
#include "stwo/io/import_scenario.hpp"
#include "stwo/io/scenario_io.hpp"

#include "commands.hpp"
#include "common.hpp"

namespace stwo::cli {
namespace {

struct ImportArgs {
  ImportOptions o;
  std::string bbox, radio, out;
  long long seed = 1;
  double rate_mbps = 1000.0;
  std::string rsrp_min_dbm = "-100";
};

// --rsrp-min-dbm: a number of dBm, or "none" for no attach floor.
std::optional<double> parse_floor(const std::string& text) {
  if (text == "none") return std::nullopt;
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(d))
    throw UsageError("--rsrp-min-dbm: expected a number of dBm or none, got \"" + text + "\"");
  return d;
}

// Refuses an --out that names one of the inputs (a Shapefile's sidecar files
// included: GDAL reads them with the .shp).
void refuse_input_as_output(const ImportOptions& o, const std::string& out) {
  refuse_same_file(out, o.buildings, "--buildings file");
  const std::filesystem::path b(o.buildings);
  std::string ext = b.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".shp")
    for (const char* side : {".shx", ".dbf", ".prj", ".cpg", ".SHX", ".DBF", ".PRJ", ".CPG"}) {
      std::filesystem::path p = b;
      refuse_same_file(out, p.replace_extension(side).string(),
                       "--buildings Shapefile's " + std::string(side) + " file");
    }
  refuse_same_file(out, o.sites, "--sites file");
  refuse_same_file(out, o.backhaul.file, "--backhaul file");
}

LonLatBox parse_bbox(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    char* end = nullptr;
    const double d = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(d)) throw UsageError("--bbox: \"" + part + "\" is not a number");
    v.push_back(d);
  }
  if (v.size() != 4) throw UsageError("--bbox: expected lon0,lat0,lon1,lat1");
  const LonLatBox b{v[0], v[1], v[2], v[3]};
  if (!(b.lon0 < b.lon1 && b.lat0 < b.lat1) || b.lon0 < -180 || b.lon1 > 180 || b.lat0 < -90 || b.lat1 > 90)
    throw UsageError("--bbox: needs -180 <= lon0 < lon1 <= 180 and -90 <= lat0 < lat1 <= 90");
  return b;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw UsageError(what);
}

int cmd_import(ImportArgs a) {
  ImportOptions& o = a.o;
  if (!a.bbox.empty()) o.bbox = parse_bbox(a.bbox);
  // OpenCelliD's radio names; an unknown or empty item is named, never dropped.
  const std::vector<std::string> known_radios = {"GSM", "UMTS", "CDMA", "LTE", "NR"};
  if (!a.radio.empty())
    for (const std::string& r : split_list({a.radio}, "--radio")) {
      std::string upper = r;
      for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      if (std::find(known_radios.begin(), known_radios.end(), upper) == known_radios.end())
        throw UsageError(unknown_item("--radio", "radio", r, known_radios));
      o.site.radios.push_back(r);
    }
  require(o.resolution_m > 0 && std::isfinite(o.resolution_m), "--resolution-m must be positive");
  require(o.altitude_m > 0 && std::isfinite(o.altitude_m), "--altitude-m must be positive");
  require(o.heights.level_height_m > 0 && std::isfinite(o.heights.level_height_m), "--level-height-m must be positive");
  require(o.heights.default_height_m > 0 && std::isfinite(o.heights.default_height_m),
          "--default-height-m must be positive");
  require(o.site.height_m >= 0 && std::isfinite(o.site.height_m), "--site-height-m must be >= 0");
  require(o.site.merge_m >= 0 && std::isfinite(o.site.merge_m), "--site-merge-m must be >= 0");
  require(o.backhaul.bs_agg_gbps > 0 && o.backhaul.agg_core_gbps > 0,
          "--bs-agg-gbps and --agg-core-gbps must be positive");
  require(o.backhaul.aggs >= 0, "--aggs must be positive");
  require(o.backhaul.file.empty() || o.backhaul.aggs == 0, "give --backhaul or --aggs, not both");
  require(o.max_nodes > 0, "--max-nodes must be positive");
  require(o.uavs.count >= 1, "--uavs must be positive");
  require(o.uavs.goals >= 1, "--goals must be >= 1");
  require(o.uavs.departure_window >= 0, "--departure-window must be >= 0");
  require(a.seed >= 0, "--seed must be >= 0");
  require(a.rate_mbps > 0 && std::isfinite(a.rate_mbps), "--rate-mbps must be positive");
  o.uavs.seed = static_cast<std::uint64_t>(a.seed);
  o.uavs.rate_mbps = a.rate_mbps;
  o.rsrp_min_dbm = parse_floor(a.rsrp_min_dbm);
  refuse_input_as_output(o, a.out);
  const ImportResult r = import_scenario(o);
  nlohmann::json j = scenario_to_json(r.scenario);
  // No sites, so no UAVs: an absent list (the reader then asks for "uavs" or
  // "uav_generator") rather than "uavs": [], which it refuses with other advice.
  if (r.scenario.uavs.empty()) j.erase("uavs");
  write_file_atomic(a.out, j.dump(2) + "\n");
  std::cerr << r.summary << "stwo: wrote " << a.out << "\n";
  return 0;
}

}  // namespace

void add_import_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<ImportArgs>();
  auto* c = app.add_subcommand("import", geo_command_description("import"));
  auto& o = a->o;
  c->add_option("--buildings", o.buildings,
                "Building footprints: any vector file GDAL reads (GeoJSON, Shapefile, "
                "GeoPackage, OSM .osm/.pbf)")
      ->required();
  c->add_option("--sites", o.sites, "Cell sites: OpenCelliD CSV (.csv) or GeoJSON points");
  c->add_option("--backhaul", o.backhaul.file, "CSV bs,agg: the AGG of every base station");
  c->add_option("--aggs", o.backhaul.aggs, "AGGs by k-means of BS positions (default min(3, BSs))");
  c->add_option("--bs-agg-gbps", o.backhaul.bs_agg_gbps, "BS-AGG link capacity, Gbps")->capture_default_str();
  c->add_option("--agg-core-gbps", o.backhaul.agg_core_gbps, "AGG-Core link capacity, Gbps")->capture_default_str();
  c->add_option("--bbox", a->bbox, "Area lon0,lat0,lon1,lat1 (default: the buildings' extent)");
  c->add_option("--resolution-m", o.resolution_m, "Grid spacing, m")->capture_default_str();
  c->add_option("--altitude-m", o.altitude_m, "UAV flight altitude, m")->capture_default_str();
  c->add_option("--level-height-m", o.heights.level_height_m, "Height of one building level, m")->capture_default_str();
  c->add_option("--default-height-m", o.heights.default_height_m, "Height of a building without height tags, m")
      ->capture_default_str();
  c->add_option("--site-height-m", o.site.height_m, "Antenna height of every BS, m")->capture_default_str();
  c->add_option("--site-merge-m", o.site.merge_m, "Cells closer than this become one BS, m")->capture_default_str();
  c->add_option("--radio", a->radio, "Keep only these radios, e.g. LTE,NR (default: all)");
  c->add_option("--rsrp-min-dbm", a->rsrp_min_dbm,
                "Attach floor radio.rsrp_min_dbm, dBm, or none (the district and city presets' floor)")
      ->capture_default_str();
  auto* uavs = c->add_option("--uavs", o.uavs.count, "UAVs drawn from the uav_generator it writes (needs --sites)")
                   ->capture_default_str();
  c->add_option("--seed", a->seed, "Seed of the UAV placement")->capture_default_str();
  c->add_option("--goals", o.uavs.goals, "Distinct goal nodes")->capture_default_str();
  c->add_option("--departure-window", o.uavs.departure_window, "Departures uniform in [0, W] steps")
      ->capture_default_str();
  c->add_option("--rate-mbps", a->rate_mbps, "Rate of every UAV, Mbps")->capture_default_str();
  c->add_option("--max-nodes", o.max_nodes, "Refuse a grid with more nodes")->capture_default_str();
  c->add_option("--out", a->out, "Output scenario JSON")->required();
  c->callback([&action, a, uavs] {
    a->o.uavs_given = uavs->count() > 0;
    action = [a] { return cmd_import(*a); };
  });
}

}  // namespace stwo::cli
