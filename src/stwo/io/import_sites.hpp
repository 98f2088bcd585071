// Cell sites: OpenCelliD CSV (14 columns radio,mcc,net,area,cell,unit,lon,
// lat,range,samples,changeable,created,updated,averageSignal; header line
// optional) or GeoJSON/any OGR points, filtered and merged into base stations.
#pragma once

#include <string>
#include <vector>

#include "stwo/io/import_frame.hpp"
#include "stwo/model/scenario.hpp"

namespace stwo {

struct Cell {
  std::string radio, mcc, net, area, cell;
  double lon = 0, lat = 0;
  std::string name;  // mcc-net-area-cell, or the point's name
};

// CSV when the name ends in .csv, else any vector file of points. Throws
// InputError naming the line (CSV) or feature for a malformed record.
std::vector<Cell> read_cells(const std::string& path);

struct SiteOptions {
  std::vector<std::string> radios;  // empty: every radio; compared case-insensitively
  double merge_m = 30.0;
  double height_m = 25.0;
};

struct SiteCounts {
  long read = 0, other_radio = 0, outside = 0, kept = 0;
};

// Keeps cells in the area with a wanted radio and merges, in file order, each
// cell into the first base station whose first cell lies closer than merge_m
// (the BS stands at its cells' mean position, named after its first cell).
// Throws InputError naming the file when no cell is left.
std::vector<BaseStation> sites_to_base_stations(const std::vector<Cell>& cells, const LocalFrame& frame,
                                                const LonLatBox& area, const SiteOptions& options, SiteCounts& counts,
                                                const std::string& path);

}  // namespace stwo
