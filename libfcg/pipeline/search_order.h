// The order in which the search takes the faces (search_order.cpp): first
// the faces that face the centre of mass, then the others, each group in
// its own farthest-point order of normals (SpreadOrder), computed as far as
// the search reads it.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "pipeline/spread_order.h"

namespace fcg::pipeline::detail {

class SearchOrder {
public:
    // normals: unit, one per face; facing: whether the face is in the first
    // group; area: what picks each group's first face (the largest, ties
    // to the lower index).
    SearchOrder(const std::vector<Eigen::Vector3d> &normals, const std::vector<char> &facing,
                const std::vector<double> &area);
    SearchOrder(const SearchOrder &) = delete;
    SearchOrder &operator=(const SearchOrder &) = delete;

    size_t size() const { return size_; }
    size_t facing() const { return group_[0].size(); }  // faces in the first group
    // The face at position p (< size()); safe from several threads, as
    // SpreadOrder's.
    uint32_t operator[](size_t p) const {
        const size_t n0 = group_[0].size();
        return p < n0 ? group_[0][(*order_[0])[p]] : group_[1][(*order_[1])[p - n0]];
    }
    // The whole order (computes what is left).
    const std::vector<uint32_t> &all() const;

private:
    size_t size_ = 0;
    std::vector<uint32_t> group_[2];            // the faces of each group, ascending
    std::unique_ptr<SpreadOrder> order_[2];     // each group's order, over positions in group_
    mutable std::once_flag all_once_;
    mutable std::vector<uint32_t> all_;
};

}  // namespace fcg::pipeline::detail
