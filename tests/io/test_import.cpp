// Import building blocks without files: the height rule, OSM tag strings,
// k-means and backhaul layout.
#include <gtest/gtest.h>

#include <map>

#include "stwo/io/import_backhaul.hpp"
#include "stwo/io/import_buildings.hpp"
#include "stwo/io/import_heights.hpp"

namespace stwo {
namespace {

TEST(ImportHeights, LengthsWithUnitsAndLists) {
  EXPECT_DOUBLE_EQ(*parse_length_m("12 m"), 12.0);
  EXPECT_DOUBLE_EQ(*parse_length_m("12.5"), 12.5);
  EXPECT_DOUBLE_EQ(*parse_length_m("40 ft"), 40 * 0.3048);
  EXPECT_DOUBLE_EQ(*parse_length_m("12m"), 12.0);
  EXPECT_DOUBLE_EQ(*parse_length_m("2;4;11"), 11.0);
  EXPECT_DOUBLE_EQ(*parse_length_m(" 7 metres "), 7.0);
  EXPECT_FALSE(parse_length_m("tall"));
  EXPECT_FALSE(parse_length_m("12 furlongs"));
  EXPECT_FALSE(parse_length_m("-3"));
  EXPECT_FALSE(parse_length_m(""));
  EXPECT_FALSE(parse_level_count("4 m"));
  EXPECT_DOUBLE_EQ(*parse_level_count("2;4"), 4.0);
}

TEST(ImportHeights, RuleOrderAndBase) {
  std::map<std::string, std::string> tags;
  auto tag = [&](const char* k) {
    auto it = tags.find(k);
    return it == tags.end() ? std::string() : it->second;
  };
  const HeightRule rule{3.0, 9.0};
  tags = {{"height", "20"}, {"building:levels", "10"}};
  EXPECT_EQ(building_height(tag, rule).source, HeightSource::Height);
  EXPECT_DOUBLE_EQ(building_height(tag, rule).height_m, 20);
  tags = {{"building:levels", "4"}, {"roof:levels", "1"}, {"building:min_level", "2"}};
  auto h = building_height(tag, rule);
  EXPECT_EQ(h.source, HeightSource::Levels);
  EXPECT_DOUBLE_EQ(h.height_m, 15);
  EXPECT_DOUBLE_EQ(h.min_height_m, 6);
  tags = {{"num_floors", "5"}, {"min_height", "4 m"}};
  h = building_height(tag, rule);
  EXPECT_EQ(h.source, HeightSource::NumFloors);
  EXPECT_DOUBLE_EQ(h.height_m, 15);
  EXPECT_DOUBLE_EQ(h.min_height_m, 4);
  tags = {{"height", "tall"}};
  h = building_height(tag, rule);
  EXPECT_EQ(h.source, HeightSource::Default);
  EXPECT_DOUBLE_EQ(h.height_m, 9);
  EXPECT_EQ(h.unparsed, "height=tall");
  tags = {{"height", "oops"}, {"building:levels", "2"}};  // a bad tag falls through to the next rule
  EXPECT_EQ(building_height(tag, rule).source, HeightSource::Levels);
}

TEST(ImportTags, OsmOtherTags) {
  const auto t = parse_hstore(R"("height"=>"12 m","building:levels"=>"4","name"=>"Haus \"A\", B")");
  EXPECT_EQ(t.at("height"), "12 m");
  EXPECT_EQ(t.at("building:levels"), "4");
  EXPECT_EQ(t.at("name"), "Haus \"A\", B");
  EXPECT_TRUE(parse_hstore("").empty());
}

TEST(ImportBackhaul, KmeansSeparatesClustersDeterministically) {
  std::vector<Point2> pts;
  for (int k = 0; k < 5; ++k)
    pts.push_back({k * 1.0, 0}), pts.push_back({1000 + k * 1.0, 5}), pts.push_back({0, 800.0 + k});
  const auto a = kmeans(pts, 3), b = kmeans(pts, 3);
  EXPECT_EQ(a, b);
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(a[i], a[i % 3]) << i;  // each lattice column together
  EXPECT_NE(a[0], a[1]);
  EXPECT_NE(a[1], a[2]);
  EXPECT_NE(a[0], a[2]);
}

TEST(ImportBackhaul, OneLinkPerBsAndPerAgg) {
  std::vector<BaseStation> bss = {{"A", 0, 0, 25, {}}, {"B", 5, 0, 25, {}}, {"C", 900, 0, 25, {}}};
  std::vector<Link> links;
  BackhaulOptions o;
  o.aggs = 2;
  o.bs_agg_gbps = 40;
  attach_backhaul(bss, links, o);
  ASSERT_EQ(links.size(), 5u);
  EXPECT_EQ(bss[0].backhaul, (std::vector<std::string>{"A-AGG1", "AGG1-CORE"}));
  EXPECT_EQ(bss[1].backhaul[1], "AGG1-CORE");
  EXPECT_EQ(bss[2].backhaul[1], "AGG2-CORE");
  EXPECT_EQ(links[0].capacity_gbps, 40);
  EXPECT_EQ(links[4].kind, "agg_core");
  o.aggs = 4;
  EXPECT_THROW(attach_backhaul(bss, links, o), InputError);
}

}  // namespace
}  // namespace stwo

#include "stwo/io/scenario_io.hpp"
#include "stwo/model/default_scenario.hpp"

namespace stwo {
namespace {

TEST(PolygonScenarioFile, RoundTripsFootprintsHolesBaseSourceAndGeo) {
  Scenario s = default_scenario();
  Building b;
  b.name = "court";
  b.footprint = {{100, 100}, {200, 100}, {200, 180}, {100, 180}};
  b.holes = {{{130, 120}, {170, 120}, {170, 160}, {130, 160}}};
  b.height_m = 130;
  b.min_height_m = 12;
  b.source_id = "relation/42";
  s.buildings.push_back(b);
  s.geo = GeoFrame{"EPSG:32633", 391480.5, 5820103.25};
  const nlohmann::json j = scenario_to_json(s);
  EXPECT_FALSE(j["buildings"].back().contains("x0"));  // the polygon form only
  const Scenario back = scenario_from_json(j);
  const Building& r = back.buildings.back();
  ASSERT_EQ(r.footprint.size(), 4u);
  ASSERT_EQ(r.holes.size(), 1u);
  EXPECT_EQ(r.holes[0][2].x, 170);
  EXPECT_EQ(r.min_height_m, 12);
  EXPECT_EQ(r.source_id, "relation/42");
  EXPECT_EQ(r.x0, 100);  // the bounding box is set on parse
  EXPECT_EQ(r.y1, 180);
  ASSERT_TRUE(back.geo);
  EXPECT_EQ(back.geo->crs, "EPSG:32633");
  EXPECT_EQ(back.geo->origin_n, 5820103.25);
  EXPECT_EQ(scenario_to_json(back), j);
  nlohmann::json bad = j;
  bad["buildings"].back()["footprint"] = {{0, 0}, {1, 1}, {0, 0}};
  try {
    (void)scenario_from_json(bad);
    FAIL() << "a 2-point footprint was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("buildings[3].footprint"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stwo
