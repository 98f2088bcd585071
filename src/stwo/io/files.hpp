// File helpers: whole-file reads and atomic writes (temporary file, then rename),
// so a failed run never leaves a partial output behind.
#pragma once

#include <string>

namespace stwo {

// Throws InputError "PATH: cannot read (reason)".
std::string read_text_file(const std::string& path);

// Writes `content` to PATH.tmp-PID, then renames it over PATH. Throws
// InputError naming the path on failure and removes the temporary file.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace stwo
