// A PLY file's data walked against its header before assimp reads it.
// assimp 5.2.5 aborts the process (an ai_assert in its triangulation, built
// in Debian's package) on an ASCII PLY cut off in its vertex data, spins
// forever on a header with no end_header, and calls a PLY cut in its face
// list "not manifold". Here every element the header declares is walked,
// property by property (lists by their counts), so such a file is refused
// with what is missing, and assimp only sees PLY data that is complete.
// ASCII data is taken as assimp's reader takes it: one line per element
// (\n, \r\n or a lone \r), blank and comment lines skipped, values beyond
// those declared ignored, types PLY does not define counted as one value.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

namespace fcg::mesh {

// True when `head` (the first bytes of some data) starts as assimp takes a
// PLY file to ("ply" in any case), whatever the file's name says.
bool looks_like_ply(const char *head, std::size_t head_size);

// Throw FCG_E_FORMAT, naming `what`, unless the PLY data holds every
// element its header declares. From a buffer, or from an open file read
// from its start.
void check_ply_data(const char *data, std::size_t size, const std::string &what);
void check_ply_file(std::FILE *file, const std::string &what);

}  // namespace fcg::mesh
