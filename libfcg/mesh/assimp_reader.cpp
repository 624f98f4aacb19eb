#include "mesh/assimp_reader.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/commonMetaData.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "common/error.h"
#include "common/text.h"
#include "mesh/import_guard.h"
#include "mesh/importer_frames.h"
#include "mesh/large_stack.h"
#include "mesh/ply_check.h"
#include "mesh/reader_message.h"

namespace fcg::mesh {
namespace {

// Triangulate polygons. Vertices are joined by libfcg's weld (relative to
// the object's size), not by assimp's JoinIdenticalVertices: its fixed
// epsilon merged distinct corners of objects smaller than ~1e-4 file units
// (a 3e-9 cube lost three of its eight). We skip points and lines ourselves
// (rather than asking SortByPType to drop them) so that a point cloud is
// reported as "no triangles" instead of a parse failure. ValidateDataStructure
// turns broken indices in a file into an import error instead of a crash.
constexpr unsigned kImportFlags = aiProcess_Triangulate |
                                  aiProcess_SortByPType | aiProcess_ValidateDataStructure;

// For loads from memory: any other file the data names (a material, a
// buffer, an animation) is refused rather than looked up in the process's
// working directory.
class NoFilesIOSystem : public Assimp::IOSystem {
public:
    bool Exists(const char *) const override { return false; }
    char getOsSeparator() const override { return '/'; }
    Assimp::IOStream *Open(const char *, const char *) override { return nullptr; }
    void Close(Assimp::IOStream *stream) override { delete stream; }
};

void refuse_risky(const std::string &extension, const std::string &what, bool allow_risky) {
    if (!allow_risky && is_risky_extension(extension))
        fail(FCG_E_FORMAT, "cannot read " + what + ": the ." + extension +
                               " importer of assimp 5.2.5 has known memory-safety bugs on malformed files, so "
                               "libfcg disables it; convert the mesh to STL, OBJ, PLY, OFF or glTF, or, if you trust the "
                               "file, allow it (fcg-tool --allow-risky-formats; the C API's fcg_load_options.flags "
                               "FCG_LOAD_ALLOW_RISKY_FORMATS; fcgd never reads them)");
}

struct Counts {
    std::size_t points = 0;
    std::size_t lines = 0;
};

void append_node(const aiScene &scene, const aiNode &node, const aiMatrix4x4 &parent,
                 TriangleMesh &out, Counts &counts, int depth) {
    if (depth > 100000) fail(FCG_E_FORMAT, "the file's node hierarchy is deeper than 100000 levels");
    const aiMatrix4x4 transform = parent * node.mTransformation;
    // A mirroring transform turns the winding over; undo that so outward stays outward.
    const bool mirrored = transform.Determinant() < 0;
    // Most files have no transform: take their coordinates as they are
    // (times the identity, an infinite coordinate made NaNs of the others,
    // and the error showed (inf, -nan, -nan) for a vertex "inf 1 1").
    const bool identity = transform.IsIdentity();
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        if (node.mMeshes[m] >= scene.mNumMeshes) fail(FCG_E_FORMAT, "a node refers to a missing mesh");
        const aiMesh &mesh = *scene.mMeshes[node.mMeshes[m]];
        const std::size_t base = out.vertices.size();
        if (base + mesh.mNumVertices > 0xFFFFFFFFull) fail(FCG_E_FORMAT, "more than 2^32 vertices");
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = identity ? mesh.mVertices[v] : transform * mesh.mVertices[v];
            out.vertices.emplace_back(p.x, p.y, p.z);
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace &face = mesh.mFaces[f];
            if (face.mNumIndices == 1) { ++counts.points; continue; }
            if (face.mNumIndices == 2) { ++counts.lines; continue; }
            if (face.mNumIndices != 3) continue;  // Triangulate leaves none; be safe.
            Triangle t{};
            for (int k = 0; k < 3; ++k) {
                if (face.mIndices[k] >= mesh.mNumVertices) fail(FCG_E_FORMAT, "a face refers to a missing vertex");
                t[k] = static_cast<uint32_t>(base + face.mIndices[k]);
            }
            if (mirrored) std::swap(t[1], t[2]);
            out.triangles.push_back(t);
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
        append_node(scene, *node.mChildren[c], transform, out, counts, depth + 1);
}

TriangleMesh scene_to_mesh(const aiScene &scene, const FrameFix &fix, const std::string &what) {
    TriangleMesh out;
    Counts counts;
    out.warnings = fix.warnings;
    out.read_as_floats = true;
    if (const aiNode *root = scene.mRootNode) {
        if (fix.drop_root_transform) {
            // The root as if its transform were the identity: its meshes as
            // they are, its children under their own transforms.
            aiNode bare;
            bare.mNumMeshes = root->mNumMeshes;
            bare.mMeshes = root->mMeshes;
            bare.mNumChildren = root->mNumChildren;
            bare.mChildren = root->mChildren;
            struct Unborrow {  // aiNode's destructor would free what it borrowed
                aiNode &n;
                ~Unborrow() { n.mMeshes = nullptr, n.mNumMeshes = 0, n.mChildren = nullptr, n.mNumChildren = 0; }
            } unborrow{bare};
            append_node(scene, bare, aiMatrix4x4(), out, counts, 0);
        } else {
            append_node(scene, *root, fix.above_root, out, counts, 0);
        }
    }
    if (out.triangles.empty()) {
        std::string msg = what + " holds no triangles";
        if (counts.points || counts.lines)
            msg += " (only " + std::to_string(counts.points) + " points and " +
                   std::to_string(counts.lines) + " line segments: a point cloud or wireframe is not a solid)";
        else if (scene.mNumMeshes == 0)
            msg += " (no meshes at all)";
        fail(FCG_E_NO_TRIANGLES, msg);
    }
    // An infinite coordinate that a triangle uses: say why a finite number
    // in the file may read so (build_polyhedron reports NaNs and the rest).
    for (std::size_t t = 0; t < out.triangles.size(); ++t)
        for (uint32_t v : out.triangles[t])
            if (v < out.vertices.size() && out.vertices[v].array().isInf().any())
                fail(FCG_E_NON_FINITE, what + ": vertex " + std::to_string(v) + " (used by triangle " +
                                           std::to_string(t) + ") has an infinite coordinate " +
                                           fcg::point_text(out.vertices[v]) +
                                           ": assimp reads 32-bit floats, so a value beyond +-3.4e38 in the "
                                           "file reads as infinite");
    return out;
}

// Whether assimp will read this data with its PLY reader: by the extension
// (or hint) first, by the content when no reader claims the extension (a
// binary STL whose free-text header starts "PLY..." stays an STL).
bool read_as_ply(const std::string &ext, const char *head, std::size_t n) {
    if (ext == "ply") return true;
    if (!ext.empty() && Assimp::Importer().IsExtensionSupported("." + ext)) return false;
    return looks_like_ply(head, n);
}

// What the data showed before assimp read it, for messages.
struct DataFacts {
    std::string stl_size;  // binary_stl_size_note
};

[[noreturn]] void import_failed(const Assimp::Importer &importer, const std::string &what, const DataFacts &facts) {
    std::string why = shortened_reader_message(importer.GetErrorString());
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    // A point cloud fails assimp's validation ("Mesh contains no faces").
    if (why.find("contains no faces") != std::string::npos)
        fail(FCG_E_NO_TRIANGLES, what + " holds no triangles (its meshes have no faces: a point cloud is not a solid)");
    // An STL of no facets; an OFF of vertices and no faces.
    if (why.find("contains no vertices") != std::string::npos)
        fail(FCG_E_NO_TRIANGLES, what + " holds no triangles (its meshes have no vertices)");
    if (why.find("OFF: There are no valid faces") != std::string::npos)
        fail(FCG_E_NO_TRIANGLES, what + " holds no triangles (its OFF data has no valid faces)");
    if (why.find("No suitable reader") != std::string::npos)
        fail(FCG_E_FORMAT, "the format of " + what + " is not recognised (no mesh reader accepts it)");
    if (why.find("STL storage representation") != std::string::npos && !facts.stl_size.empty()) {
        if (why.back() == '.') why.pop_back();
        why += facts.stl_size;
    }
    fail(FCG_E_FORMAT, "cannot read " + what + ": " + (why.empty() ? "the file does not parse" : why));
}

// The scene assimp read, in the file's own coordinates (importer_frames.h).
TriangleMesh imported_mesh(Assimp::Importer &importer, const aiScene *scene, const std::string &what,
                           const DataFacts &facts) {
    if (!scene) import_failed(importer, what, facts);
    const FrameFix fix = frame_fix(*scene);
    if (fix.undo_left_handed) {
        scene = importer.ApplyPostProcessing(aiProcess_MakeLeftHanded | aiProcess_FlipWindingOrder);
        if (!scene) import_failed(importer, what, facts);
    }
    return scene_to_mesh(*scene, fix, what);
}

}  // namespace

TriangleMesh read_mesh_file(const std::string &path, const ReadOptions &options) {
    const std::string what = "'" + path + "'";
    struct stat st {};
    if (path.empty()) fail(FCG_E_IO, "no mesh file given (empty path)");
    if (::stat(path.c_str(), &st) != 0) {
        const int err = errno;
        fail(FCG_E_IO, "cannot open " + what + ": " + system_error_text(err));
    }
    if (S_ISDIR(st.st_mode)) fail(FCG_E_IO, "cannot read " + what + ": it is a directory");
    if (!S_ISREG(st.st_mode)) fail(FCG_E_IO, "cannot read " + what + ": not a regular file");
    // Opened once for the checks below (assimp opens it again itself).
    std::FILE *f = std::fopen(path.c_str(), "rb");
    if (!f) {
        const int err = errno;
        fail(FCG_E_IO, "cannot open " + what + ": " + system_error_text(err));
    }
    struct Closer {
        std::FILE *f;
        ~Closer() { std::fclose(f); }
    } closer{f};
    if (st.st_size == 0) fail(FCG_E_FORMAT, "cannot read " + what + ": the file is empty (0 bytes)");

    const std::string ext = file_extension(path);
    refuse_risky(ext, what, options.allow_risky_formats);
    std::string note;  // a warning about what assimp was told not to do
    DataFacts facts;
    {
        char head[4096];
        const std::size_t n = std::fread(head, 1, sizeof head, f);
        check_header_counts(ext, head, n, static_cast<std::size_t>(st.st_size), what);
        facts.stl_size = binary_stl_size_note(head, n, static_cast<std::size_t>(st.st_size));
        const bool ply = read_as_ply(ext, head, n), ac3d = n >= 4 && std::memcmp(head, "AC3D", 4) == 0;
        if (ply || ac3d) {
            std::rewind(f);
            if (ply) check_ply_file(f, what);
            else note = ac3d_subdivision_warning([f] { return std::fgetc(f); });
        }
    }
    TriangleMesh mesh;
    run_with_large_stack([&] {
        Assimp::Importer importer;
        harden_importer(importer, options.allow_risky_formats);
        mesh = imported_mesh(importer, importer.ReadFile(path, kImportFlags), what, facts);
    });
    if (!note.empty()) mesh.warnings.push_back(note);
    return mesh;
}

TriangleMesh read_mesh_memory(const void *data, std::size_t size, const std::string &format_hint,
                              const ReadOptions &options) {
    const std::string what = "the mesh buffer" + (format_hint.empty() ? std::string() : " (" + format_hint + ")");
    if (size == 0) fail(FCG_E_FORMAT, "cannot read " + what + ": it is empty (0 bytes)");
    const std::string ext = file_extension("x." + format_hint);
    refuse_risky(ext, what, options.allow_risky_formats);
    check_header_counts(ext, static_cast<const char *>(data), std::min<std::size_t>(size, 4096), size, what);
    const char *bytes = static_cast<const char *>(data);
    if (read_as_ply(ext, bytes, size)) check_ply_data(bytes, size, what);
    DataFacts facts;
    facts.stl_size = binary_stl_size_note(bytes, size, size);
    std::string note;
    if (size >= 4 && std::memcmp(bytes, "AC3D", 4) == 0) {
        std::size_t at = 0;
        note = ac3d_subdivision_warning([&] { return at < size ? static_cast<unsigned char>(bytes[at++]) : -1; });
    }
    TriangleMesh mesh;
    run_with_large_stack([&] {
        Assimp::Importer importer;
        harden_importer(importer, options.allow_risky_formats);
        importer.SetIOHandler(new NoFilesIOSystem);  // the Importer owns it
        mesh = imported_mesh(importer, importer.ReadFileFromMemory(data, size, kImportFlags, format_hint.c_str()),
                             what, facts);
    });
    if (!note.empty()) mesh.warnings.push_back(note);
    return mesh;
}

}  // namespace fcg::mesh
