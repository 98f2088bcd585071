// The `stwo` command line (SPEC §7): scenario, plan, compare, check, generate.
#pragma once

namespace stwo::cli {

// Runs the CLI; returns the process exit status (0 ok, 1 bad input, 2 usage).
int run(int argc, char** argv);

}  // namespace stwo::cli
