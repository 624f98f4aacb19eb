// Where fcg-tool's object comes from: a mesh file, or the built-in example.
#pragma once

#include <string>
#include <vector>

#include <fcg/fcg.h>

namespace fcg::tool {

struct ObjectSource {
    fcg_object *object = nullptr;
    std::string name;  // the path, or "builtin:rhombicuboctahedron"
};

// Empty path: the built-in example (a rhombicuboctahedron of edge 1, 26 faces,
// the size of the paper's example objects). options: NULL for the defaults.
// On failure prints the error to stderr and returns false.
bool load_object(const std::string &path, ObjectSource &out, const fcg_load_options *options = nullptr);

// What the library warned about while loading it (a dropped body, a
// repaired winding, a unit the file declared): fcg_object_warning().
std::vector<std::string> object_warnings(const fcg_object *obj);

constexpr const char *kExampleName = "builtin:rhombicuboctahedron";

}  // namespace fcg::tool
