// Files fcg-tool writes besides stdout (the --svg pictures), written whole or
// not at all: the text goes to a new temporary file beside PATH (mkstemp:
// exclusive, never a link or a file of the user's), which is then renamed to
// PATH (an atomic replacement on POSIX file systems) and removed on any
// failure. A symbolic link is followed (the file it names is replaced), a
// replaced file keeps its mode, and a PATH that exists but is no regular
// file (a directory, a device, a FIFO) is refused: renaming would remove it.
// Errors go to stderr as "fcg-tool CMD: cannot write PATH: reason".
#pragma once

#include <string>

namespace fcg::tool {

// Checks, before any long work, that PATH can be written: refuses "-" and ""
// (stdout carries the report) and what is not a file, then creates a temporary file
// beside it and removes it again, so that an interrupted run leaves nothing.
bool probe_output_file(const char *cmd, const std::string &path);

// Writes text to a temporary file beside PATH and renames it to PATH.
bool write_output_file(const char *cmd, const std::string &path, const std::string &text);

}  // namespace fcg::tool
