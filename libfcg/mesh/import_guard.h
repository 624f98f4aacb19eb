// Defences around assimp 5.2.5, which must never crash or hang libfcg's
// callers. Its importers for some (mostly game and animation) formats have
// known memory-safety bugs on malformed files (stack overflows on
// self-referencing LWS, heap overflows in MD5/MDL/HMP/ASE, out-of-bounds reads
// in CSM, a quadratic SMD animation list); those importers are removed from
// the Importer unless the caller opts in. Header counts of OFF files are
// checked against the file size before assimp allocates for them.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace Assimp {
class Importer;
}

namespace fcg::mesh {

// Lower-case file extension without the dot ("" when none).
std::string file_extension(const std::string &path);

// True when `extension` belongs to an importer disabled by default.
bool is_risky_extension(const std::string &extension);

// Configure an importer: properties that avoid known traps, and (unless
// allow_risky) the risky importers unregistered. Returns the number removed.
std::size_t harden_importer(Assimp::Importer &importer, bool allow_risky);

// The warning for an AC3D file (its bytes one by one, -1 at the end) whose
// objects ask for subdivision, which harden_importer turns off; "" if none.
std::string ac3d_subdivision_warning(const std::function<int()> &next_byte);

// Why data that is no ASCII STL is no binary STL either ("; ..."): its
// triangle count against its size. "" when they agree or it is too short.
std::string binary_stl_size_note(const char *head, std::size_t head_size, std::size_t total_size);

// Throws FCG_E_FORMAT when an OFF header (in `head`, the first bytes of the
// data) claims more elements than `total_size` bytes can hold. (PLY data is
// walked whole: ply_check.h.)
void check_header_counts(const std::string &extension, const char *head, std::size_t head_size,
                         std::size_t total_size, const std::string &what);

}  // namespace fcg::mesh
