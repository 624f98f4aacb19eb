// What fcgd-load writes on its standard output for fcgd (same machine, so
// native byte order): kMagic, a uint32 fcg_status, then
//   FCG_OK:    uint64 vertices, uint64 triangles, 3 doubles per vertex,
//              3 uint32 indices per triangle (fcg_object_mesh_vertices/_triangles);
//   otherwise: uint32 length, that many bytes of error message.
#pragma once

#include <cstdint>

namespace fcgd {

constexpr char kLoaderMagic[8] = {'F', 'C', 'G', 'L', 'O', 'A', 'D', '1'};

}  // namespace fcgd
