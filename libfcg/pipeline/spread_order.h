// The farthest-point order of the faces' normals (spread_order.cpp), in
// which each tier of the search order enters the search (search_order.h),
// computed only as far as the search asks for it, so that a search stopped
// after a few sets does not pay for ordering every face of a large scan.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include <Eigen/Core>

namespace fcg::pipeline::detail {

class SpreadOrder {
public:
    // Farthest-point order of unit vectors from `first` by 1 - cos, ties to
    // the lower index.
    SpreadOrder(const std::vector<Eigen::Vector3d> &normals, size_t first);
    ~SpreadOrder();
    SpreadOrder(const SpreadOrder &) = delete;
    SpreadOrder &operator=(const SpreadOrder &) = delete;

    size_t size() const { return n_; }
    // The face at position p (< size()). Safe to call from several threads:
    // what is not computed yet is computed under a lock, and what is
    // published never changes.
    uint32_t operator[](size_t p) const {
        if (p < ready_.load(std::memory_order_acquire)) return data_[p];
        return extend_to(p);
    }
    // The whole order (computes what is left).
    const std::vector<uint32_t> &all() const;

private:
    struct State;
    uint32_t extend_to(size_t p) const;

    size_t n_ = 0;
    std::unique_ptr<State> s_;
    const uint32_t *data_ = nullptr;  // the order's storage, n_ entries, filled up to ready_
    mutable std::atomic<size_t> ready_{0};
    mutable std::mutex m_;
};

}  // namespace fcg::pipeline::detail
