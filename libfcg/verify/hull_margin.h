// How deep the origin lies inside the convex hull of a point set, via qhull_r.
// Kept apart from the wrench code so it can be tested on hulls whose answer is
// known by hand (squares, cubes, cross-polytopes).
#pragma once

#include <Eigen/Core>
#include <string>

namespace fcg::verify {

struct HullMargin {
    enum class Status {
        ok,      // hull built; margin and facets are meaningful
        flat,    // the points do not span R^d (too few, or all on a hyperplane)
        failed,  // qhull reported another error (precision, topology, memory)
    };
    Status status = Status::flat;
    // min over facets of -offset, facet normals unit and outward: the distance
    // from the origin to the nearest facet plane. > 0 when the origin is
    // inside, then it is the radius of the largest origin-centred ball in the
    // hull. < 0 when outside: minus the largest facet-plane violation, so the
    // sign is right but |margin| is only a lower bound on the distance to the
    // hull. 0 unless status == ok.
    double margin = 0.0;
    int facets = 0;       // hull facets (simplices, or qhull's merged facets when `merged`)
    // qhull first runs without facet merging (Q0, fast); only when that stops
    // with a precision error does it run again with merging (Qx).
    bool merged = false;
    std::string detail;   // why, when status != ok
};

// points: one point per column, d = points.rows() >= 2. `flat_tolerance`: if
// the smallest singular value of the centred points is below it, the set is
// reported flat without calling qhull. That is consistent with any margin
// test at the same tolerance: a hull holding an origin-centred ball of radius
// r has, along every direction, a point at least r from the centroid, so the
// smallest singular value is >= r. A negative flat_tolerance skips this
// check and leaves flatness to qhull (the tests use it to reach that path).
// Thread-safe: each call has its own qhT. qhull prints nothing (its error
// stream is an in-memory buffer, whose first line goes into `detail`).
HullMargin origin_margin(const Eigen::MatrixXd &points, double flat_tolerance);

}  // namespace fcg::verify
