#include "commands.hpp"

// stwo: every command; import, export and report run in stwo-geo (commands.hpp).
int main(int argc, char** argv) {
  if (argc > 1 && stwo::cli::is_geo_command(argv[1])) return stwo::cli::exec_geo(argv);
  return stwo::cli::run(argc, argv, &stwo::cli::list_geo_commands);
}
