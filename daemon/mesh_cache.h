// Objects of meshes named by path, cached by (path, device, inode, size,
// mtime) in an LRU shared by the workers, bounded by count and by an
// estimate of their memory: a file that changes is loaded again.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <tuple>

#include "lru.h"
#include "mesh_loader.h"

namespace fcgd {

class MeshCache {
public:
    // An object takes up to ~330 bytes a triangle (geodesic spheres of 1k to
    // 80k triangles, prisms, boxes: 176 to 331), so it is counted as
    // kBytesPerTriangle a triangle, plus its warnings and kBytesPerMesh.
    static constexpr std::size_t kBytesPerTriangle = 512, kBytesPerMesh = 4096;
    MeshCache(std::size_t capacity, std::size_t max_bytes, LoaderLimits limits)
        : lru_(capacity, max_bytes), limits_(std::move(limits)) {}

    // The mesh for path, loaded in the loader process when not cached.
    // *loaded says whether this call loaded it.
    std::shared_ptr<const LoadedMesh> get(const std::string &path, bool *loaded, LoadFailure *why);

    std::size_t size() const;
    std::size_t capacity() const { return lru_.capacity(); }

private:
    using Key = std::tuple<std::string, uint64_t, uint64_t, int64_t, int64_t, int64_t>;
    mutable std::mutex mu_;
    Lru<Key, std::shared_ptr<const LoadedMesh>> lru_;
    LoaderLimits limits_;
};

}  // namespace fcgd
