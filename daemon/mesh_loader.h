// Loads a mesh file in the fcgd-load child process (resource limits, a
// wall-clock deadline) and builds the fcg_object from what it sends back.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <fcg/fcg.h>

namespace fcgd {

using ObjectPtr = std::shared_ptr<const fcg_object>;
ObjectPtr adopt_object(fcg_object *obj);  // destroyed with fcg_object_destroy

struct LoaderLimits {
    std::string program;         // path of fcgd-load
    double timeout_s = 20;
    int memory_mb = 2048;
    int cpu_s = 10;
    int64_t max_triangles = 100000;
};

struct LoadFailure {
    int32_t status = 0;          // a grasp_response_t status: MESH_ERROR, TOO_LARGE, INTERNAL
    std::string message;
};

// A mesh file's object, rebuilt here from the body the loader kept, and
// what loading the file warned about (the rebuilt object's own warnings are
// about that body, not the file: a unit the file declares, the bodies
// dropped and the repairs made are known only to the loader).
struct LoadedMesh {
    ObjectPtr object;
    std::vector<std::string> warnings;
};

// On success returns the mesh; otherwise nullptr and *why.
std::shared_ptr<const LoadedMesh> load_mesh_isolated(const LoaderLimits &limits, const std::string &path,
                                                     LoadFailure *why);

}  // namespace fcgd
