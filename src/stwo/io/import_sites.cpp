#include "stwo/io/import_sites.hpp"

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "stwo/io/import_csv.hpp"

namespace stwo {
namespace {

constexpr int kOpenCellidColumns = 14;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && lower(s.substr(s.size() - suffix.size())) == suffix;
}

double coordinate(const std::string& text, const std::string& where, const char* what, double limit) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || std::fabs(v) > limit)
    throw InputError(where + ": " + what + " \"" + text + "\" is not a valid coordinate");
  return v;
}

std::vector<Cell> read_csv_cells(const std::string& path) {
  std::vector<Cell> cells;
  const auto records = read_csv_records(path);
  for (std::size_t k = 0; k < records.size(); ++k) {
    const auto& r = records[k];
    if (k == 0 && !r.fields.empty() && lower(r.fields[0]) == "radio") continue;  // the header line
    const std::string where = path + ": line " + std::to_string(r.line);
    if (static_cast<int>(r.fields.size()) != kOpenCellidColumns)
      throw InputError(where + ": expected " + std::to_string(kOpenCellidColumns) +
                       " columns (radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,"
                       "updated,averageSignal), got " +
                       std::to_string(r.fields.size()));
    Cell c;
    c.radio = r.fields[0], c.mcc = r.fields[1], c.net = r.fields[2], c.area = r.fields[3], c.cell = r.fields[4];
    c.lon = coordinate(r.fields[6], where, "lon", 180);
    c.lat = coordinate(r.fields[7], where, "lat", 90);
    c.name = c.mcc + "-" + c.net + "-" + c.area + "-" + c.cell;
    cells.push_back(std::move(c));
  }
  return cells;
}

std::vector<Cell> read_point_cells(const std::string& path) {
  GDALAllRegister();
  CPLErrorReset();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  GDALDatasetUniquePtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
  CPLPopErrorHandler();
  if (!ds) throw InputError(path + ": not a CSV or vector file GDAL can read");
  std::vector<Cell> cells;
  for (OGRLayer* layer : ds->GetLayers()) {
    const OGRSpatialReference* srs = layer->GetSpatialRef();
    const Transform ct = transform_to_lon_lat(srs ? *srs : wgs84_lon_lat(), path);
    for (auto& f : *layer) {
      const std::string where = path + ": feature " + std::to_string(f->GetFID());
      const OGRGeometry* g = f->GetGeometryRef();
      if (!g || wkbFlatten(g->getGeometryType()) != wkbPoint) throw InputError(where + ": a site must be a Point");
      double x = g->toPoint()->getX(), y = g->toPoint()->getY();
      if (!ct->Transform(1, &x, &y)) throw InputError(where + ": cannot be transformed to lon/lat");
      auto field = [&](const char* key) -> std::string {
        const int i = f->GetFieldIndex(key);
        return i >= 0 && f->IsFieldSetAndNotNull(i) ? f->GetFieldAsString(i) : "";
      };
      Cell c;
      c.radio = field("radio"), c.mcc = field("mcc"), c.net = field("net"), c.area = field("area"),
      c.cell = field("cell");
      c.lon = x, c.lat = y;
      c.name = !c.cell.empty()          ? c.mcc + "-" + c.net + "-" + c.area + "-" + c.cell
               : !field("name").empty() ? field("name")
                                        : "site-" + std::to_string(f->GetFID());
      cells.push_back(std::move(c));
    }
  }
  return cells;
}

}  // namespace

std::vector<Cell> read_cells(const std::string& path) {
  return ends_with(path, ".csv") ? read_csv_cells(path) : read_point_cells(path);
}

std::vector<BaseStation> sites_to_base_stations(const std::vector<Cell>& cells, const LocalFrame& frame,
                                                const LonLatBox& area, const SiteOptions& o, SiteCounts& counts,
                                                const std::string& path) {
  std::vector<std::string> radios;
  for (const auto& r : o.radios) radios.push_back(lower(r));
  struct Site {
    Point2 first, sum;
    int members = 0;
    std::string name;
  };
  std::vector<Site> sites;
  for (const Cell& c : cells) {
    ++counts.read;
    if (!radios.empty() && std::find(radios.begin(), radios.end(), lower(c.radio)) == radios.end()) {
      ++counts.other_radio;
      continue;
    }
    if (!area.contains(c.lon, c.lat)) {
      ++counts.outside;
      continue;
    }
    ++counts.kept;
    const Point2 p = frame.to_local(c.lon, c.lat);
    auto near = std::find_if(sites.begin(), sites.end(),
                             [&](const Site& s) { return std::hypot(s.first.x - p.x, s.first.y - p.y) < o.merge_m; });
    if (near == sites.end()) {
      sites.push_back({p, p, 1, c.name});
    } else {
      near->sum.x += p.x, near->sum.y += p.y, ++near->members;
    }
  }
  if (sites.empty())
    throw InputError(path + ": none of its " + std::to_string(counts.read) + " sites is in the area" +
                     (radios.empty() ? "" : " with a radio in --radio") + " (" + std::to_string(counts.outside) +
                     " outside, " + std::to_string(counts.other_radio) + " other radios)");
  std::map<std::string, int> used;
  std::vector<BaseStation> out;
  for (const Site& s : sites) {
    BaseStation bs;
    const int n = ++used[s.name];
    bs.name = n == 1 ? s.name : s.name + "#" + std::to_string(n);
    bs.x = s.sum.x / s.members;
    bs.y = s.sum.y / s.members;
    bs.height_m = o.height_m;
    out.push_back(std::move(bs));
  }
  return out;
}

}  // namespace stwo
