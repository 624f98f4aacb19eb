#include "mesh/assimp_reader.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "common/error.h"

namespace fcg::mesh {
namespace {

// Triangulate polygons and join vertices; we skip points and lines ourselves
// (rather than asking SortByPType to drop them) so that a point cloud is
// reported as "no triangles" instead of a parse failure. ValidateDataStructure
// turns broken indices in a file into an import error instead of a crash.
constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_SortByPType | aiProcess_ValidateDataStructure;

void configure(Assimp::Importer &importer) {
    // Keep the file's own axes: no up-axis rotation for COLLADA.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
}

struct Counts {
    std::size_t points = 0;
    std::size_t lines = 0;
};

void append_node(const aiScene &scene, const aiNode &node, const aiMatrix4x4 &parent,
                 TriangleMesh &out, Counts &counts, int depth) {
    if (depth > 1000) fail(FCG_E_FORMAT, "the file's node hierarchy is deeper than 1000 levels");
    const aiMatrix4x4 transform = parent * node.mTransformation;
    // A mirroring transform turns the winding over; undo that so outward stays outward.
    const bool mirrored = transform.Determinant() < 0;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        if (node.mMeshes[m] >= scene.mNumMeshes) fail(FCG_E_FORMAT, "a node refers to a missing mesh");
        const aiMesh &mesh = *scene.mMeshes[node.mMeshes[m]];
        const std::size_t base = out.vertices.size();
        if (base + mesh.mNumVertices > 0xFFFFFFFFull) fail(FCG_E_FORMAT, "more than 2^32 vertices");
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = transform * mesh.mVertices[v];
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

TriangleMesh scene_to_mesh(const aiScene &scene, const std::string &what) {
    TriangleMesh out;
    Counts counts;
    if (scene.mRootNode) append_node(scene, *scene.mRootNode, aiMatrix4x4(), out, counts, 0);
    if (out.triangles.empty()) {
        std::string msg = what + " holds no triangles";
        if (counts.points || counts.lines)
            msg += " (only " + std::to_string(counts.points) + " points and " +
                   std::to_string(counts.lines) + " line segments: a point cloud or wireframe is not a solid)";
        else if (scene.mNumMeshes == 0)
            msg += " (no meshes at all)";
        fail(FCG_E_NO_TRIANGLES, msg);
    }
    return out;
}

[[noreturn]] void import_failed(const Assimp::Importer &importer, const std::string &what) {
    std::string why = importer.GetErrorString();
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    // A point cloud fails assimp's validation ("Mesh contains no faces").
    if (why.find("contains no faces") != std::string::npos)
        fail(FCG_E_NO_TRIANGLES, what + " holds no triangles (its meshes have no faces: a point cloud is not a solid)");
    if (why.find("No suitable reader") != std::string::npos)
        fail(FCG_E_FORMAT, "the format of " + what + " is not recognised (no mesh reader accepts it)");
    fail(FCG_E_FORMAT, "cannot read " + what + ": " + (why.empty() ? "the file does not parse" : why));
}

}  // namespace

TriangleMesh read_mesh_file(const std::string &path) {
    const std::string what = "'" + path + "'";
    struct stat st {};
    if (path.empty()) fail(FCG_E_IO, "no mesh file given (empty path)");
    if (::stat(path.c_str(), &st) != 0)
        fail(FCG_E_IO, "cannot open " + what + ": " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) fail(FCG_E_IO, "cannot read " + what + ": it is a directory");
    if (!S_ISREG(st.st_mode)) fail(FCG_E_IO, "cannot read " + what + ": not a regular file");
    if (std::FILE *f = std::fopen(path.c_str(), "rb")) {
        std::fclose(f);
    } else {
        fail(FCG_E_IO, "cannot open " + what + ": " + std::strerror(errno));
    }
    if (st.st_size == 0) fail(FCG_E_FORMAT, "cannot read " + what + ": the file is empty (0 bytes)");

    Assimp::Importer importer;
    configure(importer);
    const aiScene *scene = importer.ReadFile(path, kImportFlags);
    if (!scene) import_failed(importer, what);
    return scene_to_mesh(*scene, what);
}

TriangleMesh read_mesh_memory(const void *data, std::size_t size, const std::string &format_hint) {
    const std::string what = "the mesh buffer" + (format_hint.empty() ? std::string() : " (" + format_hint + ")");
    if (size == 0) fail(FCG_E_FORMAT, "cannot read " + what + ": it is empty (0 bytes)");
    Assimp::Importer importer;
    configure(importer);
    const aiScene *scene = importer.ReadFileFromMemory(data, size, kImportFlags, format_hint.c_str());
    if (!scene) import_failed(importer, what);
    return scene_to_mesh(*scene, what);
}

}  // namespace fcg::mesh
