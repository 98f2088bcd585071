#include "commands.hpp"
#include "common.hpp"

namespace stwo::cli {
void add_geo_commands(CLI::App& app, Action& action) {
  add_export_command(app, action);
  add_report_command(app, action);
  add_import_command(app, action);
}
}  // namespace stwo::cli

// stwo-geo: every command, with import, export and report (GDAL, PROJ);
// `stwo` execs it for those three (commands.hpp).
int main(int argc, char** argv) { return stwo::cli::run(argc, argv, &stwo::cli::add_geo_commands); }
