// What fcgd-load writes on its standard output for fcgd (same machine, so
// native byte order): kMagic, a uint32 fcg_status, then
//   FCG_OK:    uint64 vertices, uint64 triangles, 3 doubles per vertex,
//              3 uint32 indices per triangle (fcg_object_mesh_vertices/_triangles),
//              uint32 warnings (at most kLoaderMaxWarnings), and per warning
//              a uint32 length (at most kLoaderMaxWarningBytes) and its bytes:
//              the load's warnings, which fcgd's rebuilt object cannot know
//              (a unit the file declares, bodies dropped, repairs made);
//   otherwise: uint32 length, that many bytes of error message.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fcgd {

// "2": the warnings were added (an fcgd and an fcgd-load of different
// releases refuse each other's answers instead of misreading them).
constexpr char kLoaderMagic[8] = {'F', 'C', 'G', 'L', 'O', 'A', 'D', '2'};
constexpr std::size_t kLoaderMaxWarnings = 32;
constexpr std::size_t kLoaderMaxWarningBytes = 2048;

}  // namespace fcgd
