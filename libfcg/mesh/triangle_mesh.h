// A triangle soup as read from a file or given by a caller: the input of
// everything else. Triangle ids (positions in `triangles`) are what faces
// report back, so readers keep the file's triangle order.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fcg::mesh {

using Triangle = std::array<uint32_t, 3>;

struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<Triangle> triangles;
    std::vector<std::string> warnings;  // what the reader noticed (units, ...)
    bool read_as_floats = false;        // came through assimp, which stores 32-bit floats
};

}  // namespace fcg::mesh
