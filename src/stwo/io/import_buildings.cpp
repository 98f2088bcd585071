#include "stwo/io/import_buildings.hpp"

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include "stwo/model/geometry.hpp"

namespace stwo {
namespace {

constexpr std::size_t kMaxNotes = 10;

// What a layer needs once: its transformation to lon/lat and its tag fields.
struct LayerInfo {
  Transform to_lon_lat;
  int other_tags = -1;  // OSM driver: the hstore of tags without a column
  bool has_building_tag = false;
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

LayerInfo describe_layer(OGRLayer* layer, const std::string& path) {
  LayerInfo info;
  OGRFeatureDefn* defn = layer->GetLayerDefn();
  info.other_tags = defn->GetFieldIndex("other_tags");
  info.has_building_tag = defn->GetFieldIndex("building") >= 0 || info.other_tags >= 0;
  const OGRSpatialReference* srs = layer->GetSpatialRef();
  const std::string what = path + " (layer " + layer->GetName() + ")";
  if (srs) {
    info.to_lon_lat = transform_to_lon_lat(*srs, what);
  } else {
    // No CRS: only lon/lat coordinates are believable (GeoJSON's default).
    OGREnvelope env;
    if (layer->GetExtent(&env, TRUE) == OGRERR_NONE &&
        (env.MinX < -180 || env.MaxX > 180 || env.MinY < -90 || env.MaxY > 90))
      throw InputError(what +
                       ": no CRS and coordinates outside lon/lat range (give the file a CRS, e.g. "
                       "ogr2ogr -a_srs EPSG:XXXX)");
    info.to_lon_lat = transform_to_lon_lat(wgs84_lon_lat(), what);
  }
  return info;
}

std::string feature_id(OGRFeature& f, OGRLayer* layer) {
  auto field = [&](const char* key) -> std::string {
    const int i = f.GetFieldIndex(key);
    return i >= 0 && f.IsFieldSetAndNotNull(i) ? f.GetFieldAsString(i) : "";
  };
  for (const char* key : {"@id", "id"}) {
    std::string v = field(key);
    if (!v.empty() && v.find('/') != std::string::npos) return v;  // "way/123" (osmtogeojson, overpass)
  }
  if (const std::string way = field("osm_way_id"); !way.empty()) return "way/" + way;  // OGR OSM driver
  if (const std::string osm = field("osm_id"); !osm.empty()) {  // OGR OSM driver layers, else as given
    const std::string name = layer->GetName();
    return name == "multipolygons" ? "relation/" + osm
           : name == "points"      ? "node/" + osm
           : name == "lines"       ? "way/" + osm
                                   : osm;
  }
  if (std::string id = field("id"); !id.empty()) return id;  // Overture and others
  return std::string(layer->GetName()) + ":" + std::to_string(f.GetFID());
}

std::vector<Point2> ring_points(const OGRLinearRing* ring) {
  std::vector<Point2> pts;
  if (!ring) return pts;
  for (int k = 0; k < ring->getNumPoints(); ++k) pts.push_back({ring->getX(k), ring->getY(k)});
  return pts;
}

}  // namespace

void ImportCounts::note(const std::string& line) {
  if (notes.size() < kMaxNotes) notes.push_back(line);
}

void ImportCounts::skip(const std::string& reason, const std::string& where) {
  ++skipped[reason];
  note(where + ": skipped (" + reason + ")");
}

std::map<std::string, std::string> parse_hstore(const std::string& text) {
  std::map<std::string, std::string> tags;
  std::size_t i = 0;
  auto quoted = [&](std::string& out) {
    while (i < text.size() && text[i] != '"') ++i;
    if (i >= text.size()) return false;
    for (++i; i < text.size() && text[i] != '"'; ++i) {
      if (text[i] == '\\' && i + 1 < text.size()) ++i;
      out += text[i];
    }
    ++i;
    return true;
  };
  while (i < text.size()) {
    std::string key, value;
    if (!quoted(key)) break;
    const std::size_t arrow = text.find("=>", i);
    if (arrow == std::string::npos) break;
    i = arrow + 2;
    if (!quoted(value)) break;
    tags[key] = value;
  }
  return tags;
}

std::vector<RawBuilding> read_buildings(const std::string& path, const HeightRule& rule, ImportCounts& counts) {
  std::error_code ec;
  if (path.rfind("/vsi", 0) != 0 && !std::filesystem::exists(path, ec))  // GDAL's virtual paths aside
    throw InputError(path + ": cannot read (no such file)");
  GDALAllRegister();
  CPLErrorReset();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  GDALDatasetUniquePtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
  CPLPopErrorHandler();
  if (!ds) {
    const std::string why = CPLGetLastErrorMsg();
    throw InputError(path + ": not a vector file GDAL can read" + (why.empty() ? "" : " (" + why + ")"));
  }
  std::map<OGRLayer*, LayerInfo> layers;
  std::vector<RawBuilding> out;
  ds->ResetReading();
  OGRLayer* layer = nullptr;
  CPLPushErrorHandler(CPLQuietErrorHandler);
  while (OGRFeatureUniquePtr f{ds->GetNextFeature(&layer, nullptr, nullptr, nullptr)}) {
    ++counts.read;
    auto [it, fresh] = layers.try_emplace(layer);
    if (fresh) {
      try {
        it->second = describe_layer(layer, path);
      } catch (...) {
        CPLPopErrorHandler();
        throw;
      }
    }
    LayerInfo& info = it->second;
    const std::string id = feature_id(*f, layer);
    const std::string where = path + ": " + id;
    std::optional<std::map<std::string, std::string>> other;
    auto tag = [&](const char* key) -> std::string {
      const int i = f->GetFieldIndex(key);
      if (i >= 0) return f->IsFieldSetAndNotNull(i) ? f->GetFieldAsString(i) : "";
      if (info.other_tags < 0 || !f->IsFieldSetAndNotNull(info.other_tags)) return "";
      if (!other) other = parse_hstore(f->GetFieldAsString(info.other_tags));
      const auto t = other->find(key);
      return t == other->end() ? "" : t->second;
    };
    const OGRGeometry* geom = f->GetGeometryRef();
    if (!geom || geom->IsEmpty()) {
      counts.skip("no geometry", where);
      continue;
    }
    const auto type = wkbFlatten(geom->getGeometryType());
    std::unique_ptr<OGRGeometry> g(geom->hasCurveGeometry() ? geom->getLinearGeometry() : geom->clone());
    const auto linear = wkbFlatten(g->getGeometryType());
    if (linear != wkbPolygon && linear != wkbMultiPolygon) {
      const bool point = type == wkbPoint || type == wkbMultiPoint;
      const bool line = type == wkbLineString || type == wkbMultiLineString || type == wkbCircularString ||
                        type == wkbCompoundCurve || type == wkbMultiCurve;
      counts.skip(point ? "a point" : line ? "a line" : "not a polygon", where);
      continue;
    }
    if (info.has_building_tag) {
      const std::string b = lower(tag("building")), part = lower(tag("building:part"));
      if (b == "no" || (b.empty() && (part.empty() || part == "no"))) {
        counts.skip(b == "no" ? "building=no" : "no building tag", where);
        continue;
      }
    }
    if (g->transform(info.to_lon_lat.get()) != OGRERR_NONE) {
      CPLPopErrorHandler();
      throw InputError(where + ": its coordinates cannot be transformed to lon/lat");
    }
    const BuildingHeight height = building_height(tag, rule);
    if (!height.unparsed.empty()) {
      ++counts.unparsed_heights;
      counts.note(where + ": " + height.unparsed + " does not parse; used " + height_source_name(height.source));
    }
    std::string name = tag("name");
    if (name.empty()) name = id;
    std::vector<const OGRPolygon*> parts;
    if (linear == wkbPolygon) {
      parts.push_back(g->toPolygon());
    } else {
      for (const OGRPolygon* p : *g->toMultiPolygon()) parts.push_back(p);
    }
    for (std::size_t k = 0; k < parts.size(); ++k) {
      RawBuilding rb;
      rb.name = parts.size() > 1 ? name + "#" + std::to_string(k + 1) : name;
      rb.source_id = id;
      rb.where = parts.size() > 1 ? where + " part " + std::to_string(k + 1) : where;
      rb.height = height;
      rb.rings.push_back(ring_points(parts[k]->getExteriorRing()));
      for (int h = 0; h < parts[k]->getNumInteriorRings(); ++h)
        rb.rings.push_back(ring_points(parts[k]->getInteriorRing(h)));
      OGREnvelope env;
      parts[k]->getEnvelope(&env);
      rb.box = {env.MinX, env.MinY, env.MaxX, env.MaxY};
      out.push_back(std::move(rb));
    }
  }
  CPLPopErrorHandler();
  return out;
}

LonLatBox buildings_extent(const std::vector<RawBuilding>& raw) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  LonLatBox box{inf, inf, -inf, -inf};
  for (const auto& b : raw) {
    box.lon0 = std::min(box.lon0, b.box.lon0), box.lat0 = std::min(box.lat0, b.box.lat0);
    box.lon1 = std::max(box.lon1, b.box.lon1), box.lat1 = std::max(box.lat1, b.box.lat1);
  }
  return box;
}

std::vector<Building> place_buildings(const std::vector<RawBuilding>& raw, const LocalFrame& frame,
                                      const LonLatBox& area, ImportCounts& counts) {
  std::vector<Building> out;
  for (const auto& rb : raw) {
    if (!area.intersects(rb.box)) {
      counts.skip("outside the area", rb.where);
      continue;
    }
    std::vector<std::vector<Point2>> rings;
    for (const auto& ring : rb.rings) {
      std::vector<Point2> local;
      for (const Point2& p : ring) local.push_back(frame.to_local(p.x, p.y));
      rings.push_back(clean_ring(local));
    }
    if (rings[0].size() < 3) {
      counts.skip("fewer than 3 distinct points", rb.where);
      continue;
    }
    if (!std::all_of(rings.begin(), rings.end(), [](const auto& r) { return ring_is_simple(r); })) {
      counts.skip("self-intersecting or degenerate ring", rb.where);
      continue;
    }
    if (!(rb.height.min_height_m < rb.height.height_m)) {
      counts.skip("min_height not below height", rb.where);
      continue;
    }
    Building b;
    b.name = rb.name;
    b.source_id = rb.source_id;
    b.footprint = rings[0];
    b.holes.assign(rings.begin() + 1, rings.end());
    b.height_m = rb.height.height_m;
    b.min_height_m = rb.height.min_height_m;
    set_bounding_box(b);
    ++counts.heights[height_source_name(rb.height.source)];
    out.push_back(std::move(b));
  }
  counts.imported = static_cast<long>(out.size());
  return out;
}

}  // namespace stwo
