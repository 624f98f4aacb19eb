// The order in which the search takes the faces (search_order.cpp): in
// tiers by how nearly they face the centre of mass, each tier in its own
// farthest-point order of normals (SpreadOrder), computed as far as the
// search reads it.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "pipeline/spread_order.h"

namespace fcg::pipeline::detail {

class SearchOrder {
public:
    // normals: unit, one per face; tier: each face's group (0 first; the
    // groups follow in increasing tier, an empty one taking no place);
    // area: what picks each group's first face (the largest, ties to the
    // lower index). group0, when given: the SpreadOrder of group 0 as this
    // constructor would make it (over its faces in ascending index, from
    // the largest), made already by whoever chose the tiers.
    SearchOrder(const std::vector<Eigen::Vector3d> &normals, const std::vector<unsigned char> &tier,
                const std::vector<double> &area, std::unique_ptr<SpreadOrder> group0 = nullptr);
    SearchOrder(const SearchOrder &) = delete;
    SearchOrder &operator=(const SearchOrder &) = delete;

    size_t size() const { return size_; }
    size_t facing() const { return group_.empty() ? 0 : group_[0].size(); }  // faces in tier 0
    // The face at position p (< size()); safe from several threads, as
    // SpreadOrder's.
    uint32_t operator[](size_t p) const {
        size_t g = 0;
        while (p >= start_[g + 1]) ++g;
        return group_[g][(*order_[g])[p - start_[g]]];
    }
    // The whole order (computes what is left).
    const std::vector<uint32_t> &all() const;

private:
    size_t size_ = 0;
    std::vector<std::vector<uint32_t>> group_;         // the faces of each tier, ascending
    std::vector<size_t> start_;                        // tier g's first position; one more at the end: size_
    std::vector<std::unique_ptr<SpreadOrder>> order_;  // each tier's order, over positions in group_
    mutable std::once_flag all_once_;
    mutable std::vector<uint32_t> all_;
};

}  // namespace fcg::pipeline::detail
