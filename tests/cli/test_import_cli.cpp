// `stwo import` as a user meets it, on the fixtures of tests/data/import
// (GeoJSON, GeoPackage, Shapefile in UTM, OSM XML; OpenCelliD CSV with and
// without header): counts, heights by source, coordinates against cs2cs,
// the geo block back to lon/lat, bad input refused, and the result plans.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_fixture.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using stwo_testing::CliRun;
using stwo_testing::slurp;

class Import : public stwo_testing::CliFixture {
 protected:
  static std::string data(const std::string& name) { return std::string(STWO_IMPORT_DATA) + "/" + name; }
  json imported(const std::string& args, const std::string& out = "s.json") {
    const CliRun r = stwo("import " + args + " --out " + out);
    EXPECT_EQ(r.status, 0) << r.err;
    return json::parse(slurp(dir_ / out));
  }
  const json* building(const json& s, const std::string& source_id) {
    for (const auto& b : s["buildings"])
      if (b.value("source_id", "") == source_id) return &b;
    ADD_FAILURE() << "no building " << source_id;
    return nullptr;
  }
  // cs2cs from proj-bin, independent of stwo's GDAL calls.
  std::pair<double, double> cs2cs(const std::string& from, const std::string& to, double a, double b) {
    char line[200];
    std::snprintf(line, sizeof line, "echo '%.10f %.10f' | cs2cs -f %%.10f %s %s", a, b, from.c_str(), to.c_str());
    const CliRun r = shell(line);
    EXPECT_EQ(r.status, 0) << r.err;
    std::istringstream in(r.out);
    double x = NAN, y = NAN;
    in >> x >> y;
    EXPECT_TRUE(std::isfinite(x) && std::isfinite(y)) << line << " gave: " << r.out << r.err;
    return {x, y};
  }
  // Runs import, expects refusal naming `needle`, one line, no output file.
  void expect_refused(const std::string& args, const std::string& needle, int status = 1) {
    const CliRun r = stwo("import " + args + " --out out.json");
    EXPECT_EQ(r.status, status) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out.json"));
  }
};

TEST_F(Import, GeoJsonCountsHeightsAndSummary) {
  const CliRun r =
      stwo("import --buildings " + data("district.geojson") + " --sites " + data("cells.csv") + " --out s.json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* line : {"35 features read, 30 buildings imported", "1 a line", "1 a point", "1 building=no",
                           "1 fewer than 3 distinct points", "1 no building tag", "1 self-intersecting",
                           "8 building:levels, 3 default, 17 height, 2 num_floors; 1 did not parse",
                           "way/3003: height=tall does not parse", "7 base stations after merging"})
    EXPECT_NE(r.err.find(line), std::string::npos) << line << "\n" << r.err;
  const json s = json::parse(slurp(dir_ / "s.json"));
  ASSERT_EQ(s["buildings"].size(), 30u);
  EXPECT_DOUBLE_EQ((*building(s, "way/1000"))["height_m"].get<double>(), 12.0);
  EXPECT_DOUBLE_EQ((*building(s, "way/1001"))["height_m"].get<double>(), 12.5);
  EXPECT_NEAR((*building(s, "way/1002"))["height_m"].get<double>(), 12.192, 1e-9);
  EXPECT_DOUBLE_EQ((*building(s, "way/1003"))["height_m"].get<double>(), 17.5);  // (4 + 1 roof) levels
  EXPECT_DOUBLE_EQ((*building(s, "way/1004"))["height_m"].get<double>(), 21.0);  // num_floors 6
  EXPECT_DOUBLE_EQ((*building(s, "way/1005"))["height_m"].get<double>(), 38.5);  // "2;4;11" levels
  EXPECT_DOUBLE_EQ((*building(s, "way/3003"))["height_m"].get<double>(), 10.0);  // default
  EXPECT_DOUBLE_EQ((*building(s, "way/3001"))["min_height_m"].get<double>(), 110.0);
  EXPECT_DOUBLE_EQ((*building(s, "way/3002"))["min_height_m"].get<double>(), 7.0);  // building:min_level 2
  int parts = 0, holes = 0;
  for (const auto& b : s["buildings"])
    if (b["source_id"] == "relation/2001")
      ++parts, holes += b.contains("holes") ? static_cast<int>(b["holes"].size()) : 0;
  EXPECT_EQ(parts, 2);
  EXPECT_EQ(holes, 1);
  ASSERT_EQ(s["base_stations"].size(), 7u);
  EXPECT_EQ(s["base_stations"][0]["name"], "262-2-1200-50000");
  EXPECT_DOUBLE_EQ(s["base_stations"][0]["height_m"].get<double>(), 25.0);
  EXPECT_EQ(s["geo"]["crs"], "EPSG:32633");
}

TEST_F(Import, CoordinatesMatchCs2csAndGeoRoundTrips) {
  const json s = imported("--buildings " + data("district.geojson") + " --sites " + data("cells.csv"));
  const json src = json::parse(slurp(data("district.geojson")));
  const double oe = s["geo"]["origin"][0], on = s["geo"]["origin"][1];
  const std::string crs = s["geo"]["crs"];
  int checked = 0;
  for (const auto& f : src["features"]) {
    if (f["geometry"]["type"] != "Polygon" || f["properties"].value("building", "") == "no") continue;
    const std::string id = f["properties"]["@id"];
    if (id == "way/4005" || id == "way/4006" || !f["properties"].contains("building")) continue;
    const json& b = *building(s, id);
    const double lon = f["geometry"]["coordinates"][0][0][0], lat = f["geometry"]["coordinates"][0][0][1];
    const auto [e, n] = cs2cs("EPSG:4326", crs, lat, lon);  // EPSG:4326 is latitude first
    EXPECT_NEAR(b["footprint"][0][0].get<double>() + oe, e, 0.5) << id;
    EXPECT_NEAR(b["footprint"][0][1].get<double>() + on, n, 0.5) << id;
    const auto [lat2, lon2] =
        cs2cs(crs, "EPSG:4326", b["footprint"][0][0].get<double>() + oe, b["footprint"][0][1].get<double>() + on);
    EXPECT_NEAR(lon2, lon, 1e-6) << id;
    EXPECT_NEAR(lat2, lat, 1e-6) << id;
    if (++checked == 6) break;
  }
  EXPECT_EQ(checked, 6);
}

TEST_F(Import, EveryFormatGivesTheSameBuildings) {
  const json geojson = imported("--buildings " + data("district.geojson") + " --sites " + data("cells.csv"), "a.json");
  const json gpkg =
      imported("--buildings " + data("district.gpkg") + " --sites " + data("cells_noheader.csv"), "b.json");
  EXPECT_EQ(geojson["buildings"], gpkg["buildings"]);
  EXPECT_EQ(geojson["base_stations"], gpkg["base_stations"]);  // header line optional
  // The Shapefile is in UTM 33N and keeps only height and building.
  const CliRun r =
      stwo("import --buildings " + data("district_utm.shp") + " --sites " + data("cells.csv") + " --out c.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("33 features read, 29 buildings imported"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("13 default, 16 height"), std::string::npos) << r.err;
  const json shp = json::parse(slurp(dir_ / "c.json"));
  EXPECT_EQ(shp["geo"]["crs"], geojson["geo"]["crs"]);
  for (int k = 0; k < 2; ++k)
    EXPECT_NEAR(shp["geo"]["origin"][k].get<double>(), geojson["geo"]["origin"][k].get<double>(), 0.01);
  // The Shapefile writer may start and orient rings differently: compare extents.
  auto extent = [](const json& ring) {
    std::array<double, 4> e = {1e300, 1e300, -1e300, -1e300};
    for (const auto& p : ring)
      e = {std::min(e[0], p[0].get<double>()), std::min(e[1], p[1].get<double>()), std::max(e[2], p[0].get<double>()),
           std::max(e[3], p[1].get<double>())};
    return e;
  };
  for (int b = 0; b < 25; ++b) {
    const auto ea = extent(geojson["buildings"][b]["footprint"]), ec = extent(shp["buildings"][b]["footprint"]);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(ea[k], ec[k], 0.01) << "building " << b;
  }
}

TEST_F(Import, OsmXmlThroughTheMultipolygonsLayer) {
  const CliRun r =
      stwo("import --buildings " + data("district.osm") + " --sites " + data("cells.csv") + " --out s.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("5 features read, 3 buildings imported"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("node/140: skipped (a point)"), std::string::npos) << r.err;
  const json s = json::parse(slurp(dir_ / "s.json"));
  EXPECT_DOUBLE_EQ((*building(s, "way/10"))["height_m"].get<double>(), 25.0);
  EXPECT_DOUBLE_EQ((*building(s, "way/11"))["height_m"].get<double>(), 17.5);  // other_tags building:levels 5
  const json& rel = *building(s, "relation/20");
  EXPECT_NEAR(rel["height_m"].get<double>(), 12.192, 1e-9);
  EXPECT_EQ(rel["holes"].size(), 1u);
}

TEST_F(Import, SitesFilterMergeAndBackhaulFile) {
  const json s = imported("--buildings " + data("district.geojson") + " --sites " + data("cells.csv") +
                          " --radio LTE,NR --site-height-m 30 --backhaul " + data("backhaul.csv") +
                          " --bs-agg-gbps 20 --agg-core-gbps 80");
  ASSERT_EQ(s["base_stations"].size(), 5u);  // GSM and UMTS dropped; two pairs merged
  EXPECT_EQ(s["base_stations"][1]["backhaul"], json({"262-2-1202-50002-A", "A-CORE"}));
  EXPECT_DOUBLE_EQ(s["base_stations"][1]["height_m"].get<double>(), 30.0);
  EXPECT_EQ(s["links"].size(), 7u);
  EXPECT_DOUBLE_EQ(s["links"][0]["capacity_gbps"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(s["links"].back()["capacity_gbps"].get<double>(), 80.0);
  const json cells =
      imported("--buildings " + data("district.geojson") + " --sites " + data("sites.geojson"), "p.json");
  EXPECT_EQ(cells["base_stations"].size(), 4u);  // six points, two merged pairs
}

TEST_F(Import, ImportedCityPlansWithEveryMethodAndChecks) {
  const std::string args = "--buildings " + data("district.geojson") + " --sites " + data("cells.csv") +
                           " --uavs 8 --goals 2 --seed 5 --departure-window 4 --aggs 2";
  const json s = imported(args);
  ASSERT_EQ(s["uavs"].size(), 8u);
  imported(args, "again.json");
  EXPECT_EQ(slurp(dir_ / "s.json"), slurp(dir_ / "again.json"));  // deterministic
  const CliRun c = stwo("compare --scenario s.json --format json");
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(json::parse(c.out)["results"].size(), 4u);
  for (const char* m : {"vanilla", "signal", "optical", "stwo"}) {
    const CliRun p = stwo(std::string("plan --scenario s.json --method ") + m + " --out r.json");
    ASSERT_EQ(p.status, 0) << m << ": " << p.err;
    const CliRun k = stwo("check r.json");
    EXPECT_EQ(k.status, 0) << m << ": " << k.out << k.err;
  }
  const CliRun d = shell(std::string("python3 '") + STWO_TOOLS_DIR + "/draw_scenario.py' s.json s.svg");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_NE(slurp(dir_ / "s.svg").find("<path"), std::string::npos);  // polygons drawn as paths
}

TEST_F(Import, BadInputIsRefusedWithNothingWritten) {
  std::ofstream(dir_ / "notes.geojson") << "hello, I am not a vector file\n";
  expect_refused("--buildings notes.geojson", "notes.geojson: not a vector file");
  expect_refused("--buildings missing.geojson", "missing.geojson: cannot read");
  expect_refused("--buildings " + data("district.geojson") + " --sites " + data("cells_bad.csv"),
                 "cells_bad.csv: line 3: expected 14 columns");
  std::ofstream(dir_ / "far.csv") << "LTE,262,2,1,1,0,2.35,48.85,1000,5,1,0,0,0\n";
  expect_refused("--buildings " + data("district.geojson") + " --sites far.csv",
                 "far.csv: none of its 1 sites is in the area");
  expect_refused("--buildings " + data("district.geojson") + " --bbox 2.3,48.8,2.4,48.9", "no building in the area");
  expect_refused("--buildings " + data("district.geojson") + " --max-nodes 1000", "more than --max-nodes 1000");
  std::ofstream(dir_ / "points.geojson")
      << R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{},"geometry":{"type":"Point","coordinates":[13.4,52.5]}}]})";
  expect_refused("--buildings points.geojson", "no building footprint among its 1 features");
  expect_refused("--buildings " + data("district.geojson") + " --bbox 1,2,3", "--bbox", 2);
  expect_refused("--buildings " + data("district.geojson") + " --uavs 3", "--uavs needs --sites");
  for (const char* ext : {".shp", ".shx", ".dbf"})  // a CRS GDAL cannot use, on metre coordinates
    fs::copy_file(data("district_utm") + ext, dir_ / (std::string("nocrs") + ext));
  std::ofstream(dir_ / "nocrs.prj") << R"(PROJCS["nonsense",PROJECTION["Foo_Bar"]])";
  expect_refused("--buildings nocrs.shp", "nocrs.shp (layer nocrs): no CRS");
}

// An imported city carries a uav_generator: --uavs and --seed redraw its UAVs
// on plan, scenario and sweep, with --goals and --departure-window kept.
TEST_F(Import, ImportedCityCarriesAGeneratorThatEveryCommandRedraws) {
  const json s = imported("--buildings " + data("district.geojson") + " --sites " + data("cells.csv") +
                          " --goals 2 --departure-window 4 --seed 5");
  ASSERT_TRUE(s.contains("uav_generator")) << s.dump();
  const json& g = s["uav_generator"];
  EXPECT_EQ(g["count"], 10);  // the default --uavs
  EXPECT_EQ(g["seed"], 5);
  EXPECT_EQ(g["departure_window"], 4);
  ASSERT_EQ(g["goals"].size(), 2u);
  EXPECT_EQ(g["goals"][0], g["goal"]);
  const double res = s["grid"]["resolution_m"];
  EXPECT_EQ(g["start_region"],
            json({0.0, 0.0, (s["grid"]["width"].get<int>() - 1) * res, (s["grid"]["height"].get<int>() - 1) * res}));
  ASSERT_EQ(s["uavs"].size(), 10u);
  for (std::size_t k = 0; k < s["uavs"].size(); ++k) EXPECT_EQ(s["uavs"][k]["goal"], g["goals"][k % 2]) << k;
  // The scenario reader redraws exactly the UAVs import wrote.
  ASSERT_EQ(stwo("scenario --scenario s.json --uavs 10 --seed 5 --strict --out again.json").status, 0);
  EXPECT_EQ(json::parse(slurp(dir_ / "again.json"))["uavs"], s["uavs"]);

  const CliRun p = stwo("plan --scenario s.json --uavs 20 --seed 9 --method vanilla --strict --out r.json");
  ASSERT_EQ(p.status, 0) << p.err;
  const json r = json::parse(slurp(dir_ / "r.json"));
  ASSERT_EQ(r["uavs"].size(), 20u);
  std::set<int> departures;
  for (const auto& u : r["uavs"]) departures.insert(u["departure"].get<int>());
  EXPECT_GE(*departures.begin(), 0);
  EXPECT_LE(*departures.rbegin(), 4);
  EXPECT_GT(departures.size(), 1u);  // the window is honoured when redrawing
  EXPECT_EQ(stwo("check r.json").status, 0);
  const CliRun w = stwo("sweep --scenario s.json --vary uavs=3,6 --seeds 2 --methods vanilla,stwo --out runs");
  ASSERT_EQ(w.status, 0) << w.err;
  EXPECT_TRUE(fs::exists(dir_ / "runs" / "runs.csv"));

  // Without --sites no UAV can be placed: the file then lists none, and plan
  // says what is missing instead of advising to remove an empty list.
  const json bare = imported("--buildings " + data("district.geojson"), "bare.json");
  EXPECT_FALSE(bare.contains("uavs"));
  const CliRun b = stwo("plan --scenario bare.json --method vanilla --out rb.json");
  EXPECT_EQ(b.status, 1);
  EXPECT_EQ(b.err.find("remove"), std::string::npos) << b.err;
}

// Imports get the presets' attach floor by default, and the summary says it;
// without a floor it says how weak a signal may then serve.
TEST_F(Import, AttachFloorIsDefaultAndSaid) {
  const std::string in = "--buildings " + data("district.geojson") + " --sites " + data("cells.csv");
  const CliRun r = stwo("import " + in + " --out s.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("attach floor radio.rsrp_min_dbm -100.0 dBm"), std::string::npos) << r.err;
  EXPECT_EQ(json::parse(slurp(dir_ / "s.json"))["radio"]["rsrp_min_dbm"], -100.0);
  const CliRun n = stwo("import " + in + " --rsrp-min-dbm none --out n.json");
  ASSERT_EQ(n.status, 0) << n.err;
  EXPECT_NE(n.err.find("no attach floor"), std::string::npos) << n.err;
  EXPECT_NE(n.err.find("give --rsrp-min-dbm"), std::string::npos) << n.err;
  EXPECT_TRUE(json::parse(slurp(dir_ / "n.json"))["radio"]["rsrp_min_dbm"].is_null());
  const CliRun f = stwo("import " + in + " --rsrp-min-dbm -90 --out f.json");
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_EQ(json::parse(slurp(dir_ / "f.json"))["radio"]["rsrp_min_dbm"], -90.0);
  expect_refused(in + " --rsrp-min-dbm loud", "--rsrp-min-dbm: expected a number of dBm or none", 2);
}

// Cells on the area's north-east, north-west and south-east corners lie on
// the grid: it reaches the area's north and east edges.
TEST_F(Import, GridCoversTheWholeAreaToItsNorthAndEastEdges) {
  write("corners.csv",
        "LTE,262,2,1,1,0,13.4109247,52.5244045,1000,5,1,0,0,0\n"
        "LTE,262,2,1,2,0,13.4,52.5244045,1000,5,1,0,0,0\n"
        "LTE,262,2,1,3,0,13.4109247,52.52,1000,5,1,0,0,0\n");
  for (const char* res : {"10", "7", "25"}) {
    const json s = imported("--buildings " + data("district.geojson") +
                            " --sites corners.csv --site-merge-m 0 "
                            "--bbox 13.4,52.52,13.4109247,52.5244045 --resolution-m " +
                            std::string(res));
    const double r = s["grid"]["resolution_m"];
    const double x1 = (s["grid"]["width"].get<int>() - 1) * r, y1 = (s["grid"]["height"].get<int>() - 1) * r;
    ASSERT_EQ(s["base_stations"].size(), 3u);
    double east = 0, north = 0;
    for (const auto& b : s["base_stations"]) {
      EXPECT_LE(b["x"].get<double>(), x1) << res << " m: " << b.dump();
      EXPECT_LE(b["y"].get<double>(), y1) << res << " m: " << b.dump();
      east = std::max(east, b["x"].get<double>()), north = std::max(north, b["y"].get<double>());
    }
    EXPECT_LT(x1 - east, r) << res << " m: no spare column";  // no more than needed
    EXPECT_LT(y1 - north, r) << res << " m: no spare row";
  }
}

// --out naming an input is refused (through another spelling too), and the
// input is left as it was.
TEST_F(Import, RefusesAnOutThatIsOneOfItsInputs) {
  for (const char* f : {"district.geojson", "cells.csv", "backhaul.csv", "district_utm.shp", "district_utm.dbf",
                        "district_utm.shx", "district_utm.prj"})
    fs::copy_file(data(f), dir_ / f);
  fs::create_directory(dir_ / "sub");
  const std::string csv = slurp(dir_ / "cells.csv");
  const std::string in = "--buildings district.geojson --sites cells.csv --backhaul backhaul.csv";
  const std::pair<std::string, std::string> cases[] = {
      {in + " --out district.geojson", "--out district.geojson is the --buildings file"},
      {in + " --out sub/../cells.csv", "--out sub/../cells.csv is the --sites file"},
      {in + " --out ./backhaul.csv", "--out ./backhaul.csv is the --backhaul file"},
      {"--buildings district_utm.shp --out district_utm.dbf", "is the --buildings Shapefile's .dbf file"},
  };
  for (const auto& [args, needle] : cases) {
    const CliRun r = stwo("import " + args);
    EXPECT_EQ(r.status, 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("refusing to overwrite an input"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_EQ(slurp(dir_ / "cells.csv"), csv);
  EXPECT_EQ(slurp(dir_ / "district.geojson"), slurp(data("district.geojson")));
  EXPECT_EQ(slurp(dir_ / "district_utm.dbf"), slurp(data("district_utm.dbf")));
}

// --radio names an unknown or empty item instead of dropping it (5G is NR here).
TEST_F(Import, RadioListsNameUnknownAndEmptyItems) {
  for (const auto& [list, needle] :
       {std::pair<std::string, std::string>{"LTE,5G", "unknown radio \"5G\""}, {"LTE,,NR", "empty"}}) {
    const CliRun r = stwo("import --buildings " + data("district.geojson") + " --sites " + data("cells.csv") +
                          " --radio " + list + " --out o.json");
    EXPECT_EQ(r.status, 2) << list << ": " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "o.json"));
  }
}

}  // namespace
