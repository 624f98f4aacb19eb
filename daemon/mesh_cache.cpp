#include "mesh_cache.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "fcgmsg_grasp_response_t.h"

namespace fcgd {

std::shared_ptr<const LoadedMesh> MeshCache::get(const std::string &path, bool *loaded, LoadFailure *why) {
    *loaded = false;
    struct stat st;
    if (stat(path.c_str(), &st) != 0) {
        why->status = FCGMSG_GRASP_RESPONSE_T_MESH_ERROR;
        why->message = "mesh_path '" + path + "': " + std::strerror(errno);
        return nullptr;
    }
    if (!S_ISREG(st.st_mode)) {
        why->status = FCGMSG_GRASP_RESPONSE_T_MESH_ERROR;
        why->message = "mesh_path '" + path + "' is not a regular file";
        return nullptr;
    }
    const Key key{path,
                  static_cast<uint64_t>(st.st_dev),
                  static_cast<uint64_t>(st.st_ino),
                  static_cast<int64_t>(st.st_size),
                  static_cast<int64_t>(st.st_mtim.tv_sec),
                  static_cast<int64_t>(st.st_mtim.tv_nsec)};
    {
        std::lock_guard<std::mutex> lock(mu_);
        if (const auto *hit = lru_.find(key)) return *hit;
    }
    // Loaded outside the lock: a slow file does not hold up cached ones. Two
    // workers asking for the same new file may both load it.
    std::shared_ptr<const LoadedMesh> mesh = load_mesh_isolated(limits_, path, why);
    if (!mesh) {
        why->message = "mesh_path '" + path + "': " + why->message;
        return nullptr;
    }
    *loaded = true;
    size_t triangles = 0;
    fcg_object_mesh_triangles(nullptr, &triangles, mesh->object.get(), 0);
    std::size_t cost = kBytesPerMesh + triangles * kBytesPerTriangle;
    for (const std::string &w : mesh->warnings) cost += w.size() + sizeof w;
    // A mesh larger than the whole budget is not kept: each request loads it.
    std::lock_guard<std::mutex> lock(mu_);
    lru_.put(key, mesh, cost);
    return mesh;
}

std::size_t MeshCache::size() const {
    std::lock_guard<std::mutex> lock(mu_);
    return lru_.size();
}

}  // namespace fcgd
