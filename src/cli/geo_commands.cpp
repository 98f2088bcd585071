// Handing import, export and report to stwo-geo (commands.hpp).
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace stwo::cli {

namespace {
constexpr const char* kGeoCommands[][2] = {
    {"export", "Export a result: ns2 (ns-3 mobility trace), csv, links-csv, geojson, kml"},
    {"report", "Write an interactive, self-contained HTML report of one or more results"},
    {"import", "Build a scenario from real building footprints and cell sites"}};
}  // namespace

const char* geo_command_description(const char* name) {
  for (const auto& c : kGeoCommands)
    if (std::strcmp(name, c[0]) == 0) return c[1];
  return "";
}

bool is_geo_command(const char* name) {
  for (const auto& c : kGeoCommands)
    if (std::strcmp(name, c[0]) == 0) return true;
  return false;
}

void list_geo_commands(CLI::App& app, Action&) {
  for (const auto& c : kGeoCommands) app.add_subcommand(c[0], c[1])->allow_extras();
}

int exec_geo(char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string geo = ec ? std::string("stwo-geo") : (self.parent_path() / "stwo-geo").string();
  // Beside this binary; without /proc, from PATH.
  if (ec)
    ::execvp(geo.c_str(), argv);
  else
    ::execv(geo.c_str(), argv);
  std::cerr << "stwo: error: `stwo " << argv[1] << "` runs " << geo << ", which cannot be started ("
            << std::strerror(errno) << "); install stwo-geo beside stwo\n";
  return 1;
}

}  // namespace stwo::cli
