// Reading mesh files with assimp: every format it knows, node transforms
// applied, triangles only, coordinates in the file's own units.
#pragma once

#include <cstddef>
#include <string>

#include "mesh/triangle_mesh.h"

namespace fcg::mesh {

struct ReadOptions {
    bool allow_risky_formats = false;  // see mesh/import_guard.h
};

// Throws fcg::Error: FCG_E_IO (missing, unreadable, a directory),
// FCG_E_FORMAT (unknown format, parse error), FCG_E_NO_TRIANGLES.
TriangleMesh read_mesh_file(const std::string &path, const ReadOptions &options = {});

// format_hint: a file extension such as "stl" (may be empty).
TriangleMesh read_mesh_memory(const void *data, std::size_t size, const std::string &format_hint,
                              const ReadOptions &options = {});

}  // namespace fcg::mesh
