// `stwo export`: a result as an ns-2 trace, CSV, GeoJSON or KML (docs/FORMATS.md).
#include <cmath>
#include <iostream>

#include "stwo/io/export.hpp"
#include "stwo/io/files.hpp"
#include "stwo/io/result_file.hpp"

#include "commands.hpp"
#include "common.hpp"

namespace stwo::cli {
namespace {

struct ExportArgs {
  std::string result, format, out, start_time;
  double step_s = 1.0;
};

int cmd_export(const ExportArgs& a) {
  const auto format = parse_export_format(a.format);
  if (!format) throw UsageError("--format: unknown format \"" + a.format + "\" (ns2, csv, links-csv, geojson, kml)");
  if (!std::isfinite(a.step_s) || a.step_s <= 0) throw UsageError("--step-s: must be a positive number");
  ExportOptions options;
  options.step_s = a.step_s;
  if (!a.start_time.empty()) {
    const auto start = parse_iso8601(a.start_time);
    if (!start)
      throw UsageError("--start-time: \"" + a.start_time + "\" is not an ISO 8601 time (e.g. 2026-05-01T12:00:00Z)");
    options.start_epoch_s = *start;
  }
  refuse_directory_output(a.out, a.format == "links-csv" ? std::string("links.csv") : "result." + a.format);
  refuse_same_file(a.out, a.result, "result file");
  const LoadedResult result = load_result_file(a.result);
  std::string text;
  try {
    text = export_result(result, *format, options);
  } catch (const InputError& e) {
    throw InputError(a.result + ": " + e.what());
  }
  write_file_atomic(a.out, text);
  std::cout << "wrote " << a.out << " (" << a.format << ", " << result.uavs.size() << " UAVs)\n";
  return 0;
}

}  // namespace

void add_export_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<ExportArgs>();
  auto* cmd = app.add_subcommand("export", geo_command_description("export"));
  cmd->add_option("result", a->result, "Result JSON written by `stwo plan`")->required();
  cmd->add_option("--format", a->format, "ns2 | csv | links-csv | geojson | kml")->required();
  cmd->add_option("--out", a->out, "Output file (written atomically)")->required();
  cmd->add_option("--step-s", a->step_s, "Seconds per step (step t happens at t * step-s)")->capture_default_str();
  cmd->add_option("--start-time", a->start_time, "ISO 8601 time of step 0 (default 1970-01-01T00:00:00Z)");
  cmd->callback([&action, a] { action = [a] { return cmd_export(*a); }; });
}

}  // namespace stwo::cli
