// Where fcg-tool's object comes from: a mesh file, or the built-in example.
#pragma once

#include <string>

#include <fcg/fcg.h>

namespace fcg::tool {

struct ObjectSource {
    fcg_object *object = nullptr;
    std::string name;  // the path, or "builtin:rhombicuboctahedron"
};

// Empty path: the built-in example (a rhombicuboctahedron of edge 1, 26 faces,
// the size of the paper's example objects). On failure prints the error to
// stderr and returns false.
bool load_object(const std::string &path, ObjectSource &out);

constexpr const char *kExampleName = "builtin:rhombicuboctahedron";

}  // namespace fcg::tool
