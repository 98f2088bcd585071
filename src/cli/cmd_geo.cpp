// The three commands stwo-geo adds to the shared command line (commands.hpp).
#include "commands.hpp"
#include "common.hpp"

namespace stwo::cli {

void add_geo_commands(CLI::App& app, Action& action) {
  add_export_command(app, action);
  add_report_command(app, action);
  add_import_command(app, action);
}

}  // namespace stwo::cli
