#include "mesh/import_guard.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <locale>
#include <sstream>
#include <vector>

#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/importerdesc.h>

#include "common/error.h"
#include "common/text.h"

namespace fcg::mesh {
namespace {

// Extensions of the importers removed by default (see the header).
const char *const kRisky[] = {"lws", "lwo", "lxo", "md5mesh", "md5anim", "md5camera", "mdl", "hmp", "md2", "md3",
                              "smd", "vta", "irr", "irrmesh", "ogex", "ase", "ask", "csm", "blend", "ifc",
                              "ifczip", "stp", "mdc", "pk3", "bsp"};

std::string lower(std::string s) {
    for (char &c : s) c = ascii_lower(c);
    return s;
}

}  // namespace

std::string file_extension(const std::string &path) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    return lower(path.substr(dot + 1));
}

bool is_risky_extension(const std::string &extension) {
    const std::string e = lower(extension);
    return std::any_of(std::begin(kRisky), std::end(kRisky), [&](const char *r) { return e == r; });
}

std::size_t harden_importer(Assimp::Importer &importer, bool allow_risky) {
    // Keep the file's own axes: no up-axis rotation for COLLADA.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    // Bone pyramids that assimp invents for skeletons are not geometry.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
    // From memory, SMD's animation list re-reads the buffer once per line.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_SMD_LOAD_ANIMATION_LIST, false);
    // AC3D's "subdiv N" asks for N Catmull-Clark steps, each 4x the faces
    // (a 2.7 KB file with subdiv 9 took over 5 GB); the control polygons are
    // the polyhedron (ac3d_subdivision_warning says so).
    importer.SetPropertyBool(AI_CONFIG_IMPORT_AC_EVAL_SUBDIVISION, false);
    if (allow_risky) return 0;
    std::vector<Assimp::BaseImporter *> remove;
    for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
        const aiImporterDesc *d = importer.GetImporterInfo(i);
        if (!d || !d->mFileExtensions) continue;
        std::istringstream exts(d->mFileExtensions);
        exts.imbue(std::locale::classic());  // as every stream here
        std::string e;
        bool risky = false;
        while (exts >> e) risky |= is_risky_extension(e);
        if (risky) remove.push_back(importer.GetImporter(i));
    }
    std::size_t removed = 0;
    for (Assimp::BaseImporter *imp : remove)
        if (imp && importer.UnregisterLoader(imp) == aiReturn_SUCCESS) {
            delete imp;  // the Importer no longer owns it
            ++removed;
        }
    return removed;
}

std::string ac3d_subdivision_warning(const std::function<int()> &next_byte) {
    unsigned long long objects = 0, deepest = 0;
    std::string line;
    for (int c = next_byte();; c = next_byte()) {
        if (c >= 0 && c != '\n') {
            if (line.size() < 64) line.push_back(static_cast<char>(c));
            continue;
        }
        std::istringstream l(line);
        l.imbue(std::locale::classic());  // not the host's global C++ locale: "1.000" is 1
        std::string w;
        unsigned long long n = 0;
        if (l >> w && w == "subdiv" && l >> n && n > 0) ++objects, deepest = std::max(deepest, n);
        line.clear();
        if (c < 0) break;
    }
    if (objects == 0) return "";
    return "the AC3D file asks for Catmull-Clark subdivision (subdiv " + std::to_string(deepest) + " at most, in " +
           std::to_string(objects) + (objects == 1 ? " object" : " objects") +
           "); its control polygons are taken as the polyhedron, not subdivided";
}

std::string binary_stl_size_note(const char *head, std::size_t head_size, std::size_t total_size) {
    if (head_size < 84) return "";
    uint32_t count = 0;  // little-endian, after the 80-byte header
    for (int k = 3; k >= 0; --k) count = (count << 8) | static_cast<unsigned char>(head[80 + k]);
    const unsigned long long expected = 84ull + 50ull * count;
    if (expected == total_size) return "";
    return "; read as a binary STL, its header claims " + std::to_string(count) + " triangles (84 + 50 x " +
           std::to_string(count) + " = " + std::to_string(expected) + " bytes) but it holds " +
           std::to_string(total_size) + " bytes: a truncated or corrupt file (an ASCII STL starts with \"solid\")";
}

void check_header_counts(const std::string &extension, const char *head, std::size_t head_size,
                         std::size_t total_size, const std::string &what) {
    const std::string text(head, head_size);
    auto too_many = [&](unsigned long long claimed, unsigned long long min_bytes, const char *kind) {
        if (claimed > 0 && claimed > total_size / std::max<unsigned long long>(min_bytes, 1))
            fail(FCG_E_FORMAT, "cannot read " + what + ": its header claims " + std::to_string(claimed) + " " + kind +
                                   " but the data holds only " + std::to_string(total_size) +
                                   " bytes (a truncated or corrupt file)");
    };
    if (extension == "off") {
        // "OFF" (maybe with prefixes such as "COFF"), then "nv nf ne".
        std::istringstream in(text);
        in.imbue(std::locale::classic());  // not the host's global C++ locale: "1.000" is 1
        std::string magic;
        unsigned long long nv = 0, nf = 0;
        in >> magic;
        while (in.peek() == '\n' || in.peek() == ' ' || in.peek() == '\r') in.get();
        while (in.peek() == '#') {
            std::string skip;
            std::getline(in, skip);
        }
        if (in >> nv >> nf) {
            too_many(nv, 6, "vertices");  // "0 0 0\n"
            too_many(nf, 4, "faces");     // "3 0 1 2" shares no bytes with vertices
        }
    }
}

}  // namespace fcg::mesh
