// Verification of a constructed grasp (ALGORITHM.md section 5): four
// different faces, each contact on its face plane (within eps = 1e-9 x the
// length scale) and inside a shrunk piece of its face (within 10 eps: the
// polytope layer may leave points up to eps outside a half-space, and the
// projection along n_f can stretch that by 1/cos(angle to the normal)), and
// the grasp-wrench-space test (inscribed cones with cone_edges edges, torques
// about the centre of mass divided by torque_scale, tolerance 1e-9).
#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "pipeline/internal.h"
#include "verify/wrench_check.h"

namespace fcg::pipeline::detail {

std::array<int, 4> ascending_face_order(const std::array<uint32_t, 4> &faces) {
    std::array<int, 4> order{0, 1, 2, 3};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return faces[a] < faces[b]; });
    return order;
}

bool verify_grasp(Grasp &grasp, const polyhedron::Polyhedron &object,
                  const ShrunkFaces &shrunk, const std::array<uint32_t, 4> &slots,
                  const Resolved &opt, const geometry::Tolerance &tol) {
    grasp.force_closure = false;
    std::set<uint32_t> distinct(grasp.faces.begin(), grasp.faces.end());
    if (distinct.size() != 4) return false;
    std::vector<verify::Contact> cs;
    for (int i = 0; i < 4; ++i) {
        const auto &c = grasp.contacts[i];
        if (!c.point.allFinite()) return false;
        const auto &face = object.faces[c.face];
        if (std::abs(face.normal.dot(c.point) - face.offset) > tol.eps()) return false;
        bool inside = false;
        for (const auto &piece : shrunk[slots[i]].pieces)
            if (inside_polygon(piece.points, piece.normal, c.point, 10 * tol.eps())) inside = true;
        if (!inside) return false;
        cs.push_back({c.point, c.normal});
    }
    verify::WrenchOptions wo;
    wo.mu = opt.mu;
    wo.cone_edges = opt.cone_edges;
    wo.center = opt.com;
    wo.torque_scale = opt.torque_scale;
    wo.tolerance = 1e-9;
    // In ascending face id, the order the grasp is returned in, so that its
    // contacts scored as returned (fcg-tool check) get this epsilon: a cone
    // whose normal line meets the centre may be turned by the others' order.
    std::vector<verify::Contact> ordered;
    for (int k : ascending_face_order(grasp.faces)) ordered.push_back(cs[k]);
    const verify::WrenchCheck w = verify::check_wrench_space(ordered, wo);
    grasp.epsilon = w.epsilon;
    grasp.force_closure = w.force_closure;
    return w.force_closure;
}

}  // namespace fcg::pipeline::detail
