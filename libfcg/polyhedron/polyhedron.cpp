#include "polyhedron/polyhedron.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/error.h"
#include "common/float_rounding.h"
#include "common/text.h"
#include "mesh/weld.h"
#include "polyhedron/face_boundary.h"
#include "polyhedron/face_merge.h"
#include "polyhedron/surface_hint.h"
#include "polyhedron/polygon2d.h"

namespace fcg::polyhedron {
namespace {

// An orthonormal basis (u, v) of the plane with u x v = n, chosen from n alone.
void plane_basis(const Eigen::Vector3d &n, Eigen::Vector3d &u, Eigen::Vector3d &v) {
    const Eigen::Vector3d a = std::abs(n.x()) <= std::abs(n.y()) && std::abs(n.x()) <= std::abs(n.z())
                                  ? Eigen::Vector3d::UnitX()
                                  : (std::abs(n.y()) <= std::abs(n.z()) ? Eigen::Vector3d::UnitY()
                                                                        : Eigen::Vector3d::UnitZ());
    u = n.cross(a).normalized();
    v = n.cross(u);
}

// Rounded vertices of one plane lie within a few float roundings of their
// largest coordinate from their fitted plane; 8 are allowed.
constexpr double kCoplanarRoundings = 8.0;

// Coordinates beyond these lose the geometry: squared lengths of cross
// products (size^4) overflow past ~1e77 and underflow below ~1e-78 (a cube
// of 1e78 had "a face with no outer boundary", one of 1e-80 normals of
// length 1.0000056). Floats (every mesh file) never reach them.
constexpr double kLargestCoordinate = 1e60;
constexpr double kSmallestSize = 1e-60;

// A float part farther than this many sizes from its origin is warned about:
// its rounding is then 6e-5 of its size, and faces smaller than 1/1000 of the
// largest coordinate are beyond what the README promises.
constexpr double kFarFromOrigin = 1000.0;

// One pass over the vertices the triangles use: the diagonal of the box of
// the finite ones; the largest finite |coordinate|; and whether the
// coordinates look rounded to floats: every one is a float, and some use all
// 24 bits (an odd significand). Rounded data does (half of a scan's or a CAD
// export's coordinates); doubles that merely fit in floats, like integers or
// halves 1e6 from the origin, do not, and would otherwise get windows as
// wide as a float's rounding there (0.06).
struct CoordinateSummary {
    double diagonal = 0;
    double largest = 0;
    bool floats = false;        // floats, and some use all 24 bits: the rounding is a float's
    bool float_exact = false;   // every coordinate is a float (as every file's, through assimp)
};
CoordinateSummary summarize_coordinates(const mesh::TriangleMesh &m) {
    CoordinateSummary c;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    bool all_float = true, full_bits = false;
    for (const auto &t : m.triangles)
        for (uint32_t v : t) {
            if (v >= m.vertices.size()) continue;
            if (m.vertices[v].allFinite()) {
                lo = lo.cwiseMin(m.vertices[v]);
                hi = hi.cwiseMax(m.vertices[v]);
            }
            for (double x : m.vertices[v]) {
                if (!std::isfinite(x)) continue;
                c.largest = std::max(c.largest, std::abs(x));
                if (x == 0 || !all_float) continue;  // one double is enough to decide the rest
                // A normal float: 24 significant bits, exponent in float's
                // range. (Not by a float cast: gcc may drop the round trip.)
                int exponent = 0;
                const double significand = std::ldexp(std::frexp(std::abs(x), &exponent), 24);
                all_float = all_float && std::floor(significand) == significand && exponent >= -125 &&
                            exponent <= 128;
                full_bits = full_bits || std::fmod(significand, 2.0) == 1.0;
            }
        }
    c.diagonal = lo.x() <= hi.x() ? (hi - lo).norm() : 0.0;
    c.floats = all_float && full_bits;
    c.float_exact = all_float;
    return c;
}

void check_coordinate_range(double largest, double diag) {
    if (largest > kLargestCoordinate)
        fail(FCG_E_INVALID_ARGUMENT, "the mesh's coordinates reach " + number_text(largest) +
                                         ", beyond the supported " + number_text(kLargestCoordinate) +
                                         ": give it in other units");
    if (diag > 0 && diag < kSmallestSize)
        fail(FCG_E_INVALID_ARGUMENT, "the mesh is " + number_text(diag) + " across, below the supported " +
                                         number_text(kSmallestSize) + ": give it in other units");
}

void check_options(const BuildOptions &o) {
    auto bad = [](const char *what, double v) {
        fail(FCG_E_INVALID_ARGUMENT, std::string(what) + " must be finite and in range, got " + number_text(v));
    };
    if (!std::isfinite(o.weld_tolerance) || o.weld_tolerance < 0 || o.weld_tolerance > 1e-2)
        bad("weld_tolerance (relative, 0 to 1e-2)", o.weld_tolerance);
    if (!std::isfinite(o.coplanar_angle_rad) || o.coplanar_angle_rad < 0 ||
        o.coplanar_angle_rad > (o.fit_planes ? kMaxFittedAngle : kMaxCoplanarAngle))
        bad(o.fit_planes ? "coplanar_angle_rad (0 to 1 with FCG_LOAD_FIT_FACE_PLANES)"
                         : "coplanar_angle_rad (0 to 0.1; up to 1 with FCG_LOAD_FIT_FACE_PLANES)",
            o.coplanar_angle_rad);
    if (!std::isfinite(o.coplanar_distance) || o.coplanar_distance < 0 || o.coplanar_distance > 1e-2)
        bad("coplanar_distance (relative, 0 to 1e-2)", o.coplanar_distance);
}

}  // namespace

Polyhedron build_polyhedron(const mesh::TriangleMesh &input, const BuildOptions &options) {
    check_options(options);
    if (input.triangles.empty()) fail(FCG_E_NO_TRIANGLES, "the mesh holds no triangles");
    Polyhedron P;
    P.report.input_vertices = input.vertices.size();
    P.report.input_triangles = input.triangles.size();
    const CoordinateSummary coords = summarize_coordinates(input);
    double diag = coords.diagonal;
    check_coordinate_range(coords.largest, diag);
    P.coordinate_rounding = coords.floats ? kFloatRounding : kDoubleRounding;

    const mesh::WeldResult welded = mesh::weld_vertices(input, options.weld_tolerance * diag);
    mesh::Surface surface;
    try {
        surface = mesh::repair_surface(welded.mesh, diag, options.bodies, P.report.repair);
    } catch (const Error &e) {
        if (e.code() != FCG_E_NON_MANIFOLD && e.code() != FCG_E_OPEN_MESH) throw;
        SurfaceSteps steps;
        if (options.weld_tolerance > 0) {
            // Did welding do it? The same check on the mesh unwelded.
            try {
                mesh::RepairReport scratch;
                mesh::repair_surface(mesh::weld_vertices(input, 0).mesh, diag, options.bodies, scratch);
                steps.weld_broke_it = true;
            } catch (...) {  // only a diagnosis: whatever stops it, the first error stands
            }
        }
        steps.weld_distance = options.weld_tolerance * diag;
        steps.weld_tolerance = options.weld_tolerance;
        steps.diagonal = diag;
        steps.largest_coordinate = coords.largest;
        steps.floats = input.read_as_floats && coords.float_exact;
        steps.degenerate_triangles = P.report.repair.degenerate_triangles;
        fail(e.code(), e.what() + surface_hint(steps));
    }
    P.warnings = input.warnings;
    P.warnings.insert(P.warnings.end(), P.report.repair.warnings.begin(), P.report.repair.warnings.end());
    P.volume = surface.volume;
    P.center_of_mass = surface.centroid;
    P.bounds_min = P.bounds_max = surface.mesh.vertices[0];
    for (const auto &v : surface.mesh.vertices) {
        P.bounds_min = P.bounds_min.cwiseMin(v);
        P.bounds_max = P.bounds_max.cwiseMax(v);
    }
    // From here on sizes are the kept body's: bodies dropped do not set its
    // tolerances, so a part gets the faces it has alone in its file (and in
    // fcgd, which rebuilds it from the kept body).
    diag = surface.length_scale;
    P.length_scale = diag;
    const double largest = P.report.repair.bodies_dropped > 0 ? largest_coordinate(P) : coords.largest;
    // Floats far from their origin are rounded by much of the part's size:
    // the grasps are then those of a distorted part, and nothing else says so.
    if (coords.floats && largest > kFarFromOrigin * diag)
        P.warnings.push_back("the part lies about " + number_text(largest / diag, 2) +
                             " times its size from its file's origin, where its float coordinates are rounded "
                             "by up to " + number_text(kFloatRounding * largest, 3) + " (" +
                             number_text(kFloatRounding * largest / diag, 2) +
                             " of its size): faces, Q and epsilon may differ from those of the same part near "
                             "the origin (by several percent at 10,000 sizes); move it nearer its file's origin");

    // Mesh files hold floats (assimp reads every format into floats), whose
    // rounding is relative to each coordinate, not to the object: a part far
    // from its file's origin has triangles off their common plane by more
    // than 1e-6 of its size, and its faces came apart into triangles (a box
    // at 100 sizes from the origin: 12 faces). So the distance allowed is at
    // least kCoplanarRoundings roundings of the largest coordinate.
    const double dist_tol = std::max(options.coplanar_distance * diag,
                                     kCoplanarRoundings * P.coordinate_rounding * largest_coordinate(P));
    FitStats fit;
    const auto regions = merge_coplanar(surface.mesh, options.coplanar_angle_rad, dist_tol,
                                        P.coordinate_rounding * largest_coordinate(P), options.fit_planes, &fit);
    if (fit.seed_planes > 0)
        P.warnings.push_back("fitting face planes (FCG_LOAD_FIT_FACE_PLANES) took the most work allowed (" +
                             std::to_string(kFitWorkPerTriangle) + " triangles per triangle), so " +
                             std::to_string(fit.seed_planes) + " of the " + std::to_string(regions.size()) +
                             " faces were grown against their largest triangle's plane instead; a smaller "
                             "coplanar angle or distance leaves fewer triangles that tilt off their face");
    // The faces' outlines are the exact projections of their boundary edges
    // onto the face's plane, so they are straightened (collinear corners
    // dropped) and split into convex pieces with the default distance, not
    // with a wider one set for a scan's noise across the plane: with that
    // (1% of the size), jagged outlines of small faces were cut across, and
    // a noisy cone's faces came out with 69% of their triangles' area.
    const double outline_tol = std::min(dist_tol, std::max(BuildOptions{}.coplanar_distance * diag,
                                                           kCoplanarRoundings * P.coordinate_rounding *
                                                               largest_coordinate(P)));
    // The face list sized once, and the lists of loops kept from face to
    // face. (Reserving each face's own vectors to their size saved nothing
    // here, and left the faces' pieces where the planner's passes over every
    // face read them 15% slower: 2.4 ms more on a 97,175-face scan.)
    P.faces.reserve(regions.size());
    std::vector<Loop2> raw_loops, outer_candidates, holes;
    const double fitted_outline_tol = options.fit_planes ? dist_tol : outline_tol;
    for (const TriangleRegion &r : regions) {
        Face f;
        f.normal = -r.outward_normal;
        f.offset = f.normal.dot(r.point);
        f.area = r.area;
        for (uint32_t t : r.triangles) f.triangle_ids.push_back(surface.triangle_ids[t]);
        std::sort(f.triangle_ids.begin(), f.triangle_ids.end());

        // Work in the face's plane: 2-D coordinates, counter-clockwise seen from outside.
        Eigen::Vector3d u, v;
        plane_basis(r.outward_normal, u, v);
        const Eigen::Vector3d origin = r.point;
        auto to2 = [&](const Eigen::Vector3d &p) { return Eigen::Vector2d((p - origin).dot(u), (p - origin).dot(v)); };
        auto to3 = [&](const Eigen::Vector2d &q) {
            // Project onto the fitted plane so every polygon point lies on it exactly.
            return Eigen::Vector3d(origin + q.x() * u + q.y() * v);
        };

        raw_loops.clear();
        for (const auto &ids : boundary_loops(surface.mesh, r)) {
            raw_loops.emplace_back();
            for (uint32_t id : ids) raw_loops.back().push_back(to2(surface.mesh.vertices[id]));
        }
        outer_candidates.clear();
        holes.clear();
        for (const Loop2 &loop : raw_loops) {
            Loop2 clean;
            for (std::size_t i : simplify_loop(loop, outline_tol)) clean.push_back(loop[i]);
            if (clean.size() < 3) continue;
            (twice_signed_area(clean) > 0 ? outer_candidates : holes).push_back(std::move(clean));
        }
        // A face of fitted planes stands for its triangles to within the
        // distance across its plane, and its outer loop is straightened as
        // far within it: a scan's outlines are jagged by its noise, and
        // their hundreds of convex pieces made each face set's position
        // test cost milliseconds. Only a lone outer loop that touches
        // nothing (a region touching itself shares a corner, where a
        // straightened loop could cross) and stays clear of itself and the
        // holes once straightened (a neck narrower than the distance).
        if (fitted_outline_tol > outline_tol && outer_candidates.size() == 1) {
            const auto outer_raw = std::max_element(raw_loops.begin(), raw_loops.end(), [](const Loop2 &a, const Loop2 &b) {
                return twice_signed_area(a) < twice_signed_area(b);
            });
            std::vector<Loop2> rest;
            for (auto it = raw_loops.begin(); it != raw_loops.end(); ++it)
                if (it != outer_raw) rest.push_back(*it);
            if (loop_is_clear(*outer_raw, rest)) {
                Loop2 straight;
                for (std::size_t i : simplify_loop(*outer_raw, fitted_outline_tol)) straight.push_back((*outer_raw)[i]);
                if (straight.size() >= 3 && twice_signed_area(straight) > 0 && loop_is_clear(straight, holes))
                    outer_candidates[0] = std::move(straight);
            }
        }
        if (outer_candidates.empty()) fail(FCG_E_INTERNAL, "a face has no outer boundary");
        // One connected planar region has one outer loop; should numerics give
        // more, the largest is the outer boundary and the rest are dropped.
        std::stable_sort(outer_candidates.begin(), outer_candidates.end(),
                         [](const Loop2 &a, const Loop2 &b) { return twice_signed_area(a) > twice_signed_area(b); });
        const Loop2 &outer = outer_candidates[0];
        std::stable_sort(holes.begin(), holes.end(),
                         [](const Loop2 &a, const Loop2 &b) { return twice_signed_area(a) < twice_signed_area(b); });

        auto lift = [&](const Loop2 &l) {
            Polygon3 p;
            for (const auto &q : l) p.push_back(to3(q));
            return p;
        };
        f.loops.push_back(lift(outer));
        for (const auto &h : holes) f.loops.push_back(lift(h));

        if (holes.empty() && is_convex(outer, outline_tol)) {
            f.pieces.push_back(f.loops[0]);
        } else {
            // The face's own triangles, renumbered locally: the fallback
            // triangulation should ear clipping fail.
            std::vector<Eigen::Vector2d> pts;
            std::map<uint32_t, uint32_t> local;
            std::vector<std::array<uint32_t, 3>> tris;
            for (uint32_t t : r.triangles) {
                std::array<uint32_t, 3> lt{};
                for (int k = 0; k < 3; ++k) {
                    const uint32_t id = surface.mesh.triangles[t][k];
                    auto [it, fresh] = local.try_emplace(id, static_cast<uint32_t>(pts.size()));
                    if (fresh) pts.push_back(to2(surface.mesh.vertices[id]));
                    lt[k] = it->second;
                }
                tris.push_back(lt);
            }
            for (const auto &piece : convex_decomposition(outer, holes, outline_tol, pts, tris))
                f.pieces.push_back(lift(piece));
        }
        P.report.convex_pieces += f.pieces.size();
        P.faces.push_back(std::move(f));
    }

    P.report.vertices = surface.mesh.vertices.size();
    P.report.triangles = surface.mesh.triangles.size();
    P.vertices = std::move(surface.mesh.vertices);
    P.triangles = std::move(surface.mesh.triangles);
    return P;
}

}  // namespace fcg::polyhedron
