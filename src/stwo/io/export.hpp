// Exports of a result file (docs/FORMATS.md): ns-2 mobility traces for ns-3, CSV
// tables, GeoJSON and KML. Every format is a pure function of the result, the
// step duration and the start time, so reruns are byte-identical.
#pragma once

#include <optional>
#include <string>

#include "stwo/io/result_io.hpp"

namespace stwo {

enum class ExportFormat { Ns2, Csv, LinksCsv, GeoJson, Kml };

std::optional<ExportFormat> parse_export_format(const std::string& name);

struct ExportOptions {
  double step_s = 1.0;         // step t happens at t * step_s seconds
  double start_epoch_s = 0.0;  // t = 0, seconds since 1970-01-01T00:00:00Z
};

// "2026-05-01T12:00:00Z", "2026-05-01T14:00:00.5+02:00", "2026-05-01" (UTC
// midnight); a missing offset means UTC. nullopt when the text is not ISO 8601.
std::optional<double> parse_iso8601(const std::string& text);
// UTC, "YYYY-MM-DDTHH:MM:SSZ", with milliseconds when not whole seconds.
std::string format_iso8601(double epoch_s);

// Checks that the result is complete enough to export (per UAV: path, serving
// BSs and RSRP of one length, BS indices in range); throws InputError naming
// the UAV. Then writes the format's text. kml and the lon/lat columns need the
// scenario's `geo` block (kml is refused without it).
std::string export_result(const LoadedResult& result, ExportFormat format, const ExportOptions& options);

}  // namespace stwo
