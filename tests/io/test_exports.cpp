// Unit tests of the export and report building blocks: ISO 8601 times, the
// geo block, PROJ lon/lat, CSV/XML escaping, script-safe JSON, the ns-2
// trace's timing and the report's refusal of mixed scenarios.
#include <gtest/gtest.h>

#include <cmath>

#include "stwo/io/export.hpp"
#include "stwo/io/export_common.hpp"
#include "stwo/io/scenario_io.hpp"
#include "stwo/model/default_scenario.hpp"
#include "stwo/model/geometry.hpp"
#include "stwo/model/world.hpp"
#include "stwo/report/report.hpp"

namespace stwo {
namespace {

using nlohmann::json;

TEST(Exports, Iso8601RoundTripsAndHonoursOffsets) {
  EXPECT_EQ(parse_iso8601("1970-01-01T00:00:00Z"), 0.0);
  EXPECT_EQ(parse_iso8601("2026-05-01T12:00:00Z"), 1777636800.0);
  EXPECT_EQ(parse_iso8601("2026-05-01T14:00:00+02:00"), 1777636800.0);
  EXPECT_EQ(parse_iso8601("2026-05-01"), 1777593600.0);
  EXPECT_EQ(format_iso8601(1777636800.0), "2026-05-01T12:00:00Z");
  EXPECT_EQ(format_iso8601(1777636800.5), "2026-05-01T12:00:00.500Z");
  EXPECT_EQ(format_iso8601(-1.0), "1969-12-31T23:59:59Z");
  EXPECT_FALSE(parse_iso8601("yesterday"));
  EXPECT_FALSE(parse_iso8601("2026-02-30T00:00:00Z"));
  EXPECT_FALSE(parse_iso8601("2026-05-01T25:00:00Z"));
}

TEST(Exports, GeoBlockRoundTripsThroughScenarioFiles) {
  Scenario s = default_scenario();
  s.geo = GeoFrame{"EPSG:32633", 500000, 5000000};
  const Scenario back = scenario_from_json(scenario_to_json(s));
  ASSERT_TRUE(back.geo);
  EXPECT_EQ(back.geo->crs, "EPSG:32633");
  EXPECT_EQ(back.geo->origin_e, 500000);
  EXPECT_FALSE(scenario_from_json(scenario_to_json(default_scenario())).geo);
  json bad = scenario_to_json(s);
  bad["geo"]["origin"] = {1};
  EXPECT_THROW(scenario_from_json(bad), InputError);
}

TEST(Exports, ProjGivesLonLatOfTheUtmZoneCentre) {
  // The central meridian of UTM zone 33 is 15 E; northing 0 is the equator.
  const exporting::GeoTransform geo(GeoFrame{"EPSG:32633", 500000, 0});
  const auto [lon, lat] = geo.lon_lat({0, 0});
  EXPECT_NEAR(lon, 15.0, 1e-9);
  EXPECT_NEAR(lat, 0.0, 1e-9);
  EXPECT_THROW(exporting::GeoTransform(GeoFrame{"not a crs", 0, 0}), InputError);
}

TEST(Exports, CsvAndXmlEscaping) {
  EXPECT_EQ(exporting::csv_field("BS1"), "BS1");
  EXPECT_EQ(exporting::csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(exporting::csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(exporting::xml_text("<a & \"b\">"), "&lt;a &amp; &quot;b&quot;&gt;");
}

TEST(Exports, ScriptSafeJsonCannotCloseTheScriptElement) {
  const json j = {{"name", "</script><!-- & \xe2\x80\xa8"}};
  const std::string text = script_safe_json(j);
  for (const char* bad : {"<", ">", "&", "\xe2\x80\xa8"}) EXPECT_EQ(text.find(bad), std::string::npos) << bad;
  EXPECT_EQ(json::parse(text), j);
}

TEST(Exports, BuildingRingsOfABox) {
  Building b;
  b.x0 = 1, b.y0 = 2, b.x1 = 3, b.y1 = 5;
  const auto rings = building_rings(b);
  ASSERT_EQ(rings.size(), 1u);
  ASSERT_EQ(rings[0].size(), 4u);
  EXPECT_EQ(rings[0][2].x, 3);
  EXPECT_EQ(rings[0][2].y, 5);
}

LoadedResult small_result() {
  Scenario s = default_scenario();
  regenerate_uavs(s);
  s.uavs.resize(3);
  const World world(s);
  const PlanResult plan = stwo::plan(world, Method::Vanilla);
  return result_from_json(result_to_json(world, plan, compute_metrics(world, plan.uavs), false));
}

TEST(Exports, Ns2StepsLeaveOneStepEarlyAtTheStepSpeed) {
  const LoadedResult r = small_result();
  ExportOptions o;
  o.step_s = 2;
  const std::string trace = export_result(r, ExportFormat::Ns2, o);
  const UavPlan& u = r.uavs[0];
  const Point2 p1 = exporting::node_point(r.scenario, u.nodes[1]), p0 = exporting::node_point(r.scenario, u.nodes[0]);
  const std::string line = "$ns_ at " + exporting::number((u.departure) * 2.0) + " \"$node_(0) setdest " +
                           exporting::number(p1.x) + " " + exporting::number(p1.y) + " " +
                           exporting::number(std::hypot(p1.x - p0.x, p1.y - p0.y) / 2) + "\"";
  EXPECT_NE(trace.find(line), std::string::npos) << line;
  EXPECT_NE(trace.find("$node_(2) set Z_ 100"), std::string::npos);
}

TEST(Exports, IncompleteResultsAreRefusedNamingTheUav) {
  LoadedResult r = small_result();
  r.uavs[1].serving[0] = 99;
  try {
    export_result(r, ExportFormat::Csv, {});
    FAIL() << "accepted a serving BS out of range";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("uavs[1]"), std::string::npos) << e.what();
  }
  r = small_result();
  r.reported_rsrp[0].pop_back();
  EXPECT_THROW(report_data({{"a.json", r}}), InputError);
}

TEST(Exports, KmlNeedsGeo) { EXPECT_THROW(export_result(small_result(), ExportFormat::Kml, {}), InputError); }

TEST(Report, RefusesResultsOfDifferentScenarios) {
  const LoadedResult a = small_result();
  LoadedResult b = a;
  b.scenario.cost.gamma = 900;
  EXPECT_NO_THROW(report_data({{"a.json", a}, {"a2.json", a}}));
  try {
    report_data({{"a.json", a}, {"b.json", b}});
    FAIL() << "mixed scenarios accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.json"), std::string::npos) << e.what();
  }
  const json d = report_data({{"a.json", a}, {"a2.json", a}});
  EXPECT_EQ(d["results"][1]["name"], "vanilla#2");
}

TEST(Report, PageIsSelfContainedWithAStrictPolicy) {
  const std::string page = report_html({{"a.json", small_result()}});
  EXPECT_NE(page.find("default-src 'none'"), std::string::npos);
  EXPECT_NE(page.find("window.stwoReport"), std::string::npos);
  EXPECT_EQ(page.find("@STWO_"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
}

}  // namespace
}  // namespace stwo
