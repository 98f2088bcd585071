#include "stwo/io/import_backhaul.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "stwo/io/import_csv.hpp"

namespace stwo {
namespace {

double dist2(Point2 a, Point2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

int nearest(Point2 p, const std::vector<Point2>& centres) {
  int best = 0;
  for (int c = 1; c < static_cast<int>(centres.size()); ++c)
    if (dist2(p, centres[c]) < dist2(p, centres[best])) best = c;
  return best;
}

// AGG name of every station, from the CSV.
std::vector<std::string> aggs_from_file(const std::vector<BaseStation>& stations, const std::string& path) {
  std::map<std::string, int> index;
  for (int b = 0; b < static_cast<int>(stations.size()); ++b) index[stations[b].name] = b;
  std::vector<std::string> agg(stations.size());
  const auto records = read_csv_records(path);
  for (std::size_t k = 0; k < records.size(); ++k) {
    const auto& r = records[k];
    if (k == 0 && r.fields.size() == 2 && r.fields[0] == "bs" && r.fields[1] == "agg") continue;
    const std::string where = path + ": line " + std::to_string(r.line);
    if (r.fields.size() != 2)
      throw InputError(where + ": expected 2 columns bs,agg, got " + std::to_string(r.fields.size()));
    const auto it = index.find(r.fields[0]);
    if (it == index.end()) continue;  // a site filtered out or merged away; a typo shows as a BS with no row
    if (r.fields[1].empty()) throw InputError(where + ": empty agg");
    if (!agg[it->second].empty()) throw InputError(where + ": base station \"" + r.fields[0] + "\" is listed twice");
    agg[it->second] = r.fields[1];
  }
  for (std::size_t b = 0; b < stations.size(); ++b)
    if (agg[b].empty()) throw InputError(path + ": base station \"" + stations[b].name + "\" has no row");
  return agg;
}

}  // namespace

std::vector<int> kmeans(const std::vector<Point2>& points, int k) {
  std::vector<Point2> centres = {points[0]};
  while (static_cast<int>(centres.size()) < k) {  // farthest point from the chosen centres
    std::size_t far = 0;
    double far_d = -1;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double d = dist2(points[i], centres[nearest(points[i], centres)]);
      if (d > far_d) far = i, far_d = d;
    }
    centres.push_back(points[far]);
  }
  std::vector<int> of(points.size(), -1);
  for (int iteration = 0; iteration < 100; ++iteration) {
    bool changed = false;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const int c = nearest(points[i], centres);
      changed |= c != of[i];
      of[i] = c;
    }
    if (!changed) break;
    std::vector<Point2> sum(centres.size());
    std::vector<int> n(centres.size(), 0);
    for (std::size_t i = 0; i < points.size(); ++i)
      sum[of[i]].x += points[i].x, sum[of[i]].y += points[i].y, ++n[of[i]];
    for (std::size_t c = 0; c < centres.size(); ++c)
      if (n[c] > 0) centres[c] = {sum[c].x / n[c], sum[c].y / n[c]};
  }
  return of;
}

void attach_backhaul(std::vector<BaseStation>& stations, std::vector<Link>& links, const BackhaulOptions& o) {
  std::vector<std::string> agg;
  if (!o.file.empty()) {
    agg = aggs_from_file(stations, o.file);
  } else {
    const int n = static_cast<int>(stations.size());
    const int k = o.aggs > 0 ? o.aggs : std::min(3, n);
    if (k > n)
      throw InputError("--aggs " + std::to_string(k) + " is more than the " + std::to_string(n) + " base stations");
    std::vector<Point2> pts;
    for (const auto& b : stations) pts.push_back({b.x, b.y});
    for (int c : kmeans(pts, k)) agg.push_back("AGG" + std::to_string(c + 1));
  }
  std::map<std::string, bool> core_done;
  std::vector<Link> core;
  for (std::size_t b = 0; b < stations.size(); ++b) {
    const std::string bs_agg = stations[b].name + "-" + agg[b], agg_core = agg[b] + "-CORE";
    links.push_back({bs_agg, "bs_agg", o.bs_agg_gbps, 0.0});
    if (!core_done[agg[b]]) core.push_back({agg_core, "agg_core", o.agg_core_gbps, 0.0}), core_done[agg[b]] = true;
    stations[b].backhaul = {bs_agg, agg_core};
  }
  links.insert(links.end(), core.begin(), core.end());
}

}  // namespace stwo
