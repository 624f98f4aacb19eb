// Objects of meshes named by path, cached by (path, device, inode, size,
// mtime) in a bounded LRU shared by the workers: a file that changes is
// loaded again.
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
    MeshCache(std::size_t capacity, LoaderLimits limits) : lru_(capacity), limits_(std::move(limits)) {}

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
