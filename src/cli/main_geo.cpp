#include "commands.hpp"

// stwo-geo: every command, with import, export and report (GDAL, PROJ);
// `stwo` execs it for those three (commands.hpp).
int main(int argc, char** argv) { return stwo::cli::run(argc, argv, &stwo::cli::add_geo_commands); }
