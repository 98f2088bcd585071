// File helpers: whole-file reads and atomic writes (temporary file, then rename),
// so a failed run never leaves a partial output behind.
#pragma once

#include <string>

namespace stwo {

// Throws InputError "PATH: cannot read (reason)"; a directory is named as such.
std::string read_text_file(const std::string& path);

// Writes `content` to a fresh temporary file beside PATH (mkstemp: created
// with O_CREAT|O_EXCL, so a planted file or symlink is never opened), fsyncs
// it and renames it over PATH. Every error path removes the temporary file and
// throws InputError naming PATH. The file gets the usual 0666 & ~umask mode.
void write_file_atomic(const std::string& path, const std::string& content);

// Throws InputError "OPTION PATH is the WHAT; ..." when `out` and `input` name
// the same file or directory (through links, "..", or relative paths), so that
// an output never silently overwrites an input. An empty `input` is no input.
void refuse_same_file(const std::string& out, const std::string& input, const std::string& what,
                      const std::string& option = "--out");

}  // namespace stwo
