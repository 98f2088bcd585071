// The `stwo` command line (docs/CLI.md). Two binaries share it: `stwo` holds every
// command but the three that need GDAL and PROJ (import, export, report),
// which it hands to `stwo-geo` beside it, so that the others do not load
// GDAL's hundred shared libraries (docs/ARCHITECTURE.md, "Two binaries").
#pragma once

#include <functional>

// Declared only: CLI11 is header-only and costs ~40 s of compile per file
// that includes it, so the command files include it (common.hpp) and main.cpp
// does not.
namespace CLI {
class App;
}  // namespace CLI

namespace stwo::cli {

using Action = std::function<int()>;

// Registers import, export and report on `app`: for real (stwo-geo), or as
// entries of `stwo --help` that stwo never parses (it execs stwo-geo first).
using GeoCommands = void (*)(CLI::App& app, Action& action);
void add_geo_commands(CLI::App& app, Action& action);
void list_geo_commands(CLI::App& app, Action& action);

// The one-line help of each (shared by both binaries).
const char* geo_command_description(const char* name);
// True for the commands stwo-geo runs.
bool is_geo_command(const char* name);
// Replaces the process with stwo-geo (beside this binary) on the same
// arguments; returns only on failure, with the exit status after a message.
int exec_geo(char** argv);

// `stwo serve` (cmd_serve.cpp), the planning service.
void add_serve_command(CLI::App& app, Action& action);

// Runs the CLI; returns the process exit status (0 ok, 1 bad input, 2 usage).
int run(int argc, char** argv, GeoCommands geo);

}  // namespace stwo::cli
