// The faces' order for the search. Sets are enumerated lexicographically in
// it, so what comes first decides how soon a capped or time-budgeted search
// meets valid sets; a complete search examines the same sets in any order,
// which then only breaks ties between equal Q.
//
// First come the faces that face the centre of mass c_m: those whose
// polygon holds c_m's foot on their plane, so that a line through c_m along
// the face's normal meets it. Four such faces with spread normals have
// lines of action that can meet near c_m: a concurrent grasp, with d_c near
// 0, which q1 favours. On a convex solid whose every face faces c_m (the
// Platonic solids, prisms, spheres, the example) the order is the spread
// order of every face, as it always was. On a scan of a box, whose sides
// come as hundreds of small faces with normals in six bundles, the spread
// order alone met the first valid set after 131,072 sets of a 1,200-face
// box (5.5 s); sets of the faces facing c_m come first now (1 ms).
#include "pipeline/search_order.h"

#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

namespace {

// Whether the foot of c on the face's plane lies in one of its convex
// pieces, to within eps of an edge (so that the faces of a symmetric
// tessellation meeting at the foot are judged alike).
bool faces_point(const polyhedron::Face &f, const Eigen::Vector3d &c, double eps) {
    const Eigen::Vector3d foot = c - (f.normal.dot(c) - f.offset) * f.normal;
    for (const polyhedron::Polygon3 &q : f.pieces) {
        bool in = true;
        for (size_t k = 0, m = q.size(); k < m && in; ++k) {
            const Eigen::Vector3d e = q[(k + 1) % m] - q[k];
            // Pieces run counter-clockwise seen from outside (normal inward):
            // the foot is inside every edge when (e x (foot - q_k)) . n <= 0.
            in = e.cross(foot - q[k]).dot(f.normal) <= eps * e.norm();
        }
        if (in) return true;
    }
    return false;
}

}  // namespace

SearchOrder::SearchOrder(const std::vector<Eigen::Vector3d> &normals, const std::vector<char> &facing,
                         const std::vector<double> &area)
    : size_(normals.size()) {
    for (uint32_t i = 0; i < size_; ++i) group_[facing[i] ? 0 : 1].push_back(i);
    for (int g = 0; g < 2; ++g) {
        std::vector<Eigen::Vector3d> n;
        size_t first = 0;
        double largest = -1;
        for (size_t k = 0; k < group_[g].size(); ++k) {
            n.push_back(normals[group_[g][k]]);
            if (area[group_[g][k]] > largest) largest = area[group_[g][k]], first = k;
        }
        order_[g] = std::make_unique<SpreadOrder>(n, first);
    }
}

const std::vector<uint32_t> &SearchOrder::all() const {
    std::call_once(all_once_, [this] {
        all_.reserve(size_);
        for (size_t p = 0; p < size_; ++p) all_.push_back((*this)[p]);
    });
    return all_;
}

std::unique_ptr<SearchOrder> search_order(const polyhedron::Polyhedron &object, const std::vector<ShrunkFace> &shrunk,
                                          const std::vector<double> &area, const Eigen::Vector3d &com, double eps) {
    const size_t n = shrunk.size();
    std::vector<Eigen::Vector3d> normals(n);
    std::vector<char> facing(n);
    for (size_t i = 0; i < n; ++i) {
        const polyhedron::Face &f = object.faces[shrunk[i].face];
        normals[i] = f.normal;
        facing[i] = faces_point(f, com, eps) ? 1 : 0;
    }
    return std::make_unique<SearchOrder>(normals, facing, area);
}

}  // namespace fcg::pipeline::detail
