// File helpers: whole-file reads and atomic writes (temporary file, then rename),
// so a failed run never leaves a partial output behind.
#pragma once

#include <string>

namespace stwo {

// Throws InputError cannot_read(path, errno); a directory is named as such.
std::string read_text_file(const std::string& path);

// The one wording of an input that cannot be read, for every command:
// "PATH: cannot read (no such file)", "PATH: cannot read (is a directory)",
// "PATH: cannot read (permission denied)", else the system's reason.
std::string cannot_read(const std::string& path, int error);

// Writes `content` to a fresh temporary file beside PATH (mkstemp: created
// with O_CREAT|O_EXCL, so a planted file or symlink is never opened), fsyncs
// it and renames it over PATH. Every error path removes the temporary file and
// throws InputError naming PATH; PATH may not be a directory. The file gets
// the usual 0666 & ~umask mode.
void write_file_atomic(const std::string& path, const std::string& content);

// Throws InputError "OPTION PATH is the WHAT; ..." when `out` and `input` name
// the same file or directory (through links, "..", or relative paths), so that
// an output never silently overwrites an input. An empty `input` is no input.
void refuse_same_file(const std::string& out, const std::string& input, const std::string& what,
                      const std::string& option = "--out");

// Throws InputError "OPTION PATH names a directory; ..." when `out`, the file
// a command is to write, is an existing directory or ends in "/": said before
// any work, with `example` as a file name to put there ("result.json").
void refuse_directory_output(const std::string& out, const std::string& example, const std::string& option = "--out");

}  // namespace stwo
