// Volume and centroid of the convex hull of a small point set, without
// building the hull as a polytope: what the search's quality stage needs of
// C_D for every valid face set (ALGORITHM.md section 3). Qhull builds the
// same hull in about 15x the time, mostly in its general machinery; the
// search calls this for thousands of sets and keeps Qhull (convexHull) for
// the polytopes the contacts are built from.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace fcg::geometry {

struct HullMeasure {
    double volume = 0.0;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};

// Incremental hull with tolerance eps (a point within eps of a facet's plane
// does not see it). The result is only returned when it certifies itself:
// a closed, consistently oriented triangulated sphere (every directed edge
// met once each way, V - E + F = 2) whose every facet plane has every input
// point within 8 eps on its inner side, so the surface bounds conv(points)
// up to eps. Otherwise, and for sets whose affine dimension is below 3
// (within 100 eps), nullopt: the caller then uses convexHull(), whose
// volume() and centroid() this matches to ~eps * area.
std::optional<HullMeasure> hullMeasure(const std::vector<Eigen::Vector3d> &points, double eps);

}  // namespace fcg::geometry
