#include "stwo/io/export_common.hpp"

#include <cpl_conv.h>
#include <cpl_string.h>
#include <proj.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <regex>

#include "stwo/io/result_file.hpp"

namespace stwo {
namespace exporting {

std::string number(double v) {
  if (v == 0) return "0";  // no "-0"
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

Point2 node_point(const Scenario& s, int node) {
  const int i = node % s.grid.width, j = node / s.grid.width;
  return {i * s.grid.resolution_m, j * s.grid.resolution_m};
}

struct GeoTransform::Impl {
  PJ_CONTEXT* ctx = nullptr;
  PJ* pj = nullptr;
  Point2 origin;
};

GeoTransform::GeoTransform(const GeoFrame& frame) : impl_(std::make_unique<Impl>()) {
  impl_->origin = {frame.origin_e, frame.origin_n};
  impl_->ctx = proj_context_create();
  proj_log_level(impl_->ctx, PJ_LOG_NONE);
  PJ* raw = proj_create_crs_to_crs(impl_->ctx, frame.crs.c_str(), "EPSG:4326", nullptr);
  if (raw) {
    // Axis order lon, lat whatever the CRS definitions say.
    impl_->pj = proj_normalize_for_visualization(impl_->ctx, raw);
    proj_destroy(raw);
  }
  if (!impl_->pj) {
    const std::string why = proj_context_errno_string(impl_->ctx, proj_context_errno(impl_->ctx));
    proj_context_destroy(impl_->ctx);
    impl_->ctx = nullptr;
    throw InputError("scenario.geo.crs: PROJ cannot transform \"" + frame.crs + "\" to lon/lat (" + why + ")");
  }
}

GeoTransform::~GeoTransform() {
  if (impl_->pj) proj_destroy(impl_->pj);
  if (impl_->ctx) proj_context_destroy(impl_->ctx);
}

std::pair<double, double> GeoTransform::lon_lat(Point2 local) const {
  const PJ_COORD in = proj_coord(local.x + impl_->origin.x, local.y + impl_->origin.y, 0, 0);
  const PJ_COORD out = proj_trans(impl_->pj, PJ_FWD, in);
  if (!std::isfinite(out.lpzt.lam) || !std::isfinite(out.lpzt.phi))
    throw InputError("scenario.geo: point (" + number(local.x) + ", " + number(local.y) +
                     ") has no lon/lat in the CRS");
  return {out.xy.x, out.xy.y};
}

namespace {
std::string escaped(const std::string& text, int scheme) {
  char* e = CPLEscapeString(text.c_str(), static_cast<int>(text.size()), scheme);
  std::string out(e);
  CPLFree(e);
  return out;
}
}  // namespace

std::string csv_field(const std::string& text) { return escaped(text, CPLES_CSV); }
std::string xml_text(const std::string& text) { return escaped(text, CPLES_XML); }

}  // namespace exporting

std::optional<ExportFormat> parse_export_format(const std::string& name) {
  if (name == "ns2") return ExportFormat::Ns2;
  if (name == "csv") return ExportFormat::Csv;
  if (name == "links-csv") return ExportFormat::LinksCsv;
  if (name == "geojson") return ExportFormat::GeoJson;
  if (name == "kml") return ExportFormat::Kml;
  return std::nullopt;
}

std::optional<double> parse_iso8601(const std::string& text) {
  static const std::regex re(
      R"((\d{4})-(\d{2})-(\d{2})(?:[T ](\d{2}):(\d{2})(?::(\d{2})(\.\d+)?)?)?(Z|[+-]\d{2}:?\d{2})?)");
  std::smatch m;
  if (!std::regex_match(text, m, re)) return std::nullopt;
  using namespace std::chrono;
  const year_month_day ymd{year{std::stoi(m[1])}, month{static_cast<unsigned>(std::stoi(m[2]))},
                           day{static_cast<unsigned>(std::stoi(m[3]))}};
  if (!ymd.ok()) return std::nullopt;
  const int hh = m[4].matched ? std::stoi(m[4]) : 0, mm = m[5].matched ? std::stoi(m[5]) : 0;
  const int ss = m[6].matched ? std::stoi(m[6]) : 0;
  if (hh > 23 || mm > 59 || ss > 59) return std::nullopt;
  double seconds = static_cast<double>(sys_days(ymd).time_since_epoch().count()) * 86400.0 + hh * 3600 + mm * 60 + ss;
  if (m[7].matched) seconds += std::stod("0" + m[7].str());
  if (m[8].matched && m[8].str() != "Z") {
    std::string off = m[8].str();
    const int sign = off[0] == '-' ? -1 : 1;
    off.erase(std::remove(off.begin(), off.end(), ':'), off.end());
    const int oh = std::stoi(off.substr(1, 2)), om = std::stoi(off.substr(3, 2));
    if (oh > 23 || om > 59) return std::nullopt;
    seconds -= sign * (oh * 3600 + om * 60);
  }
  return seconds;
}

std::string format_iso8601(double epoch_s) {
  using namespace std::chrono;
  const long long ms = std::llround(epoch_s * 1000.0);
  const long long whole = (ms >= 0 ? ms : ms - 999) / 1000;  // floor
  const int frac = static_cast<int>(ms - whole * 1000);
  const sys_days day{days{(whole >= 0 ? whole : whole - 86399) / 86400}};
  const long long in_day = whole - static_cast<long long>(day.time_since_epoch().count()) * 86400;
  const year_month_day ymd{day};
  char buf[48];
  std::snprintf(buf, sizeof buf, "%04d-%02u-%02uT%02lld:%02lld:%02lld", static_cast<int>(ymd.year()),
                static_cast<unsigned>(ymd.month()), static_cast<unsigned>(ymd.day()), in_day / 3600, in_day / 60 % 60,
                in_day % 60);
  std::string out = buf;
  if (frac != 0) {
    std::snprintf(buf, sizeof buf, ".%03d", frac);
    out += buf;
  }
  return out + "Z";
}

std::string export_result(const LoadedResult& r, ExportFormat format, const ExportOptions& o) {
  check_result_complete(r);
  switch (format) {
    case ExportFormat::Ns2:
      return exporting::export_ns2(r, o);
    case ExportFormat::Csv:
      return exporting::export_csv(r, o);
    case ExportFormat::LinksCsv:
      return exporting::export_links_csv(r, o);
    case ExportFormat::GeoJson:
      return exporting::export_geojson(r, o);
    case ExportFormat::Kml:
      return exporting::export_kml(r, o);
  }
  return {};
}

}  // namespace stwo
