#include "mesh/mass_properties.h"

namespace fcg::mesh {

MassProperties mass_properties(const std::vector<Eigen::Vector3d> &vertices,
                               const std::vector<Triangle> &triangles) {
    MassProperties mp;
    if (triangles.empty()) return mp;
    const Eigen::Vector3d ref = vertices[triangles[0][0]];
    double six_volume = 0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // sum of 6V_t * (a+b+c) (relative to ref)
    for (const Triangle &t : triangles) {
        const Eigen::Vector3d a = vertices[t[0]] - ref, b = vertices[t[1]] - ref, c = vertices[t[2]] - ref;
        const double v6 = a.dot(b.cross(c));
        six_volume += v6;
        moment += v6 * (a + b + c);
    }
    mp.volume = six_volume / 6.0;
    // Centroid of a tetrahedron (ref, a, b, c) is (a+b+c)/4 relative to ref.
    mp.centroid = six_volume != 0 ? Eigen::Vector3d(ref + moment / (4.0 * six_volume)) : ref;
    return mp;
}

}  // namespace fcg::mesh
