// Building footprints from any vector file GDAL/OGR reads (GeoJSON,
// Shapefile, GeoPackage, OSM .osm/.pbf through its multipolygons layer), in
// lon/lat or any projected CRS, then placed in the local frame.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "stwo/io/import_frame.hpp"
#include "stwo/io/import_heights.hpp"
#include "stwo/model/scenario.hpp"

namespace stwo {

// One polygon part as read, in lon/lat (outer ring first, then holes).
struct RawBuilding {
  std::string name, source_id, where;  // `where`: "FILE: way/123" for messages
  std::vector<std::vector<Point2>> rings;
  BuildingHeight height;
  LonLatBox box;
};

struct ImportCounts {
  long read = 0;                        // features in the file
  long imported = 0;                    // buildings written (a multipolygon gives one per part)
  std::map<std::string, long> skipped;  // by reason
  std::map<std::string, long> heights;  // by source
  long unparsed_heights = 0;
  std::vector<std::string> notes;  // the first few skipped/unparsed features, named
  void note(const std::string& line);
  void skip(const std::string& reason, const std::string& where);
};

// Reads every feature; skips (and counts) what is not a building footprint:
// no geometry, points, lines, building=no or no building tag when the file
// has one. Throws InputError for an unreadable or non-vector file or a CRS
// that cannot be transformed.
std::vector<RawBuilding> read_buildings(const std::string& path, const HeightRule& rule, ImportCounts& counts);

// The lon/lat extent of the buildings.
LonLatBox buildings_extent(const std::vector<RawBuilding>& raw);

// Projects the buildings meeting `area` into the frame; skips (and counts)
// rings with fewer than 3 distinct points, self-intersecting rings and parts
// whose base is not below their top.
std::vector<Building> place_buildings(const std::vector<RawBuilding>& raw, const LocalFrame& frame,
                                      const LonLatBox& area, ImportCounts& counts);

// Parses an OSM "other_tags" hstore string ("k"=>"v","k2"=>"v2").
std::map<std::string, std::string> parse_hstore(const std::string& text);

}  // namespace stwo
