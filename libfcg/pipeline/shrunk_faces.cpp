// Edge margin: every convex piece shrunk inward in its plane (each edge moved
// inward by the margin), so that a contact inside it is at least the margin
// away from every edge of the piece. Pieces that vanish are dropped.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "common/error.h"
#include "common/text.h"
#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

namespace {

// Keep {x : a . x >= b} of a convex loop (Sutherland-Hodgman), into `out`.
void clip(const std::vector<Eigen::Vector3d> &poly, const Eigen::Vector3d &a, double b,
          std::vector<Eigen::Vector3d> &out) {
    out.clear();
    const size_t n = poly.size();
    if (n == 0) return;
    const double s0 = a.dot(poly[0]) - b;
    double sp = s0;  // each point's side, computed once
    for (size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d &p = poly[i], &q = poly[(i + 1) % n];
        const double sq = i + 1 < n ? a.dot(q) - b : s0;
        if (sp >= 0) out.push_back(p);
        if ((sp >= 0) != (sq >= 0)) {
            const double t = sp / (sp - sq);
            out.push_back(p + t * (q - p));
        }
        sp = sq;
    }
}

double loop_area(const std::vector<Eigen::Vector3d> &loop, const Eigen::Vector3d &outward) {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < loop.size(); ++i) s += loop[i].cross(loop[(i + 1) % loop.size()]);
    return 0.5 * s.dot(outward);
}

// Area centroid of a convex loop (a fan from its first point), times its area.
Eigen::Vector3d loop_moment(const std::vector<Eigen::Vector3d> &loop, const Eigen::Vector3d &outward) {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (size_t k = 1; k + 1 < loop.size(); ++k) {
        const double a = 0.5 * (loop[k] - loop[0]).cross(loop[k + 1] - loop[0]).dot(outward);
        m += a * (loop[0] + loop[k] + loop[k + 1]) / 3.0;
    }
    return m;
}

// The working loops of shrink_polygon, one set per worker (or thread),
// reused from piece to piece: a scan's 23,000 faces made 100,000 small
// allocations here.
struct ShrinkScratch {
    std::vector<Eigen::Vector3d> poly, next;
};

}  // namespace

namespace {

// What shrink_triangle computes, into `out` (its storage reused): kNotApplicable,
// kNothing (nothing of area left), or kLeft with `out` and `area` set.
// Not inlined, nor is Summary::add: survey_face and shrink_face must get the
// same bits, which one copy of the code guarantees even where the compiler
// would fuse multiplies and adds differently at two inlined sites.
enum class TriangleShrink { kNotApplicable, kNothing, kLeft };
[[gnu::noinline]] TriangleShrink shrink_triangle_into(const std::vector<Eigen::Vector3d> &loop, const Eigen::Vector3d &outward,
                                    double margin, double eps, std::vector<Eigen::Vector3d> &out, double &area) {
    const Eigen::Vector3d &p0 = loop[0], &p1 = loop[1], &p2 = loop[2];
    const double a = (p2 - p1).norm(), b = (p0 - p2).norm(), c = (p1 - p0).norm();
    const double perimeter = a + b + c;
    const Eigen::Vector3d twice = (p1 - p0).cross(p2 - p0);  // twice the area, along the triangle's normal
    const double whole = 0.5 * twice.dot(outward);
    if (!(margin >= 0) || !(whole > 0) || std::min({a, b, c}) <= 4 * eps || 2 * whole < (1 - 1e-12) * twice.norm())
        return TriangleShrink::kNotApplicable;
    const double r = twice.norm() / perimeter, scale = (r - margin) / r;
    if (!(scale > 0)) return TriangleShrink::kNothing;
    if (scale * std::min({a, b, c}) <= 4 * eps) return TriangleShrink::kNotApplicable;  // corners the clips would merge
    const Eigen::Vector3d centre = (a * p0 + b * p1 + c * p2) / perimeter;
    out.resize(3);
    out[0] = centre + scale * (p0 - centre);
    out[1] = centre + scale * (p1 - centre);
    out[2] = centre + scale * (p2 - centre);
    area = loop_area(out, outward);  // of the points as rounded, as for the clipped loops
    return area <= 1e6 * eps * eps ? TriangleShrink::kNothing : TriangleShrink::kLeft;
}

}  // namespace

// shrink_triangle (internal.h): what the three clips of shrink_polygon
// compute, without them (a scan is nearly all triangles, and the clips were
// a third of the time to its first grasp).
bool shrink_triangle(const std::vector<Eigen::Vector3d> &loop, const Eigen::Vector3d &outward, double margin,
                     double eps, std::optional<std::vector<Eigen::Vector3d>> &result, double &area) {
    std::vector<Eigen::Vector3d> out;
    switch (shrink_triangle_into(loop, outward, margin, eps, out, area)) {
    case TriangleShrink::kNotApplicable: return false;
    case TriangleShrink::kNothing: result.reset(); return true;
    case TriangleShrink::kLeft: result.emplace(std::move(out)); return true;
    }
    return false;
}

namespace {

// shrink_polygon, with the loops it works in given, and the area of what is
// left (loop_area, computed anyway for the test below) into `area`.
std::optional<std::vector<Eigen::Vector3d>> shrink_polygon(const std::vector<Eigen::Vector3d> &loop,
                                                           const Eigen::Vector3d &outward, double margin,
                                                           double eps, ShrinkScratch &scratch, double &area) {
    if (loop.size() == 3) {
        std::optional<std::vector<Eigen::Vector3d>> tri;
        if (detail::shrink_triangle(loop, outward, margin, eps, tri, area)) return tri;
    }
    std::vector<Eigen::Vector3d> &poly = scratch.poly, &next = scratch.next;
    poly.assign(loop.begin(), loop.end());
    const size_t n = loop.size();
    for (size_t i = 0; i < n && poly.size() >= 3; ++i) {
        const Eigen::Vector3d e = loop[(i + 1) % n] - loop[i];
        if (e.norm() <= eps) continue;
        const Eigen::Vector3d in = outward.cross(e).normalized();  // left of e, in the plane
        clip(poly, in, in.dot(loop[i]) + margin, next);
        poly.swap(next);
    }
    // Merge near-duplicate consecutive points (as validatePolygon does).
    std::vector<Eigen::Vector3d> out;
    out.reserve(poly.size());
    for (const auto &p : poly)
        if (out.empty() || (p - out.back()).norm() > eps) out.push_back(p);
    while (out.size() > 1 && (out.front() - out.back()).norm() <= eps) out.pop_back();
    if (out.size() < 3) return std::nullopt;
    // Something of area must be left: wider than ~1000 eps.
    area = loop_area(out, outward);
    if (area <= 1e6 * eps * eps) return std::nullopt;
    return out;
}

}  // namespace

std::optional<std::vector<Eigen::Vector3d>> shrink_polygon(const std::vector<Eigen::Vector3d> &loop,
                                                           const Eigen::Vector3d &outward, double margin,
                                                           double eps) {
    static thread_local ShrinkScratch scratch;
    double area = 0;
    return shrink_polygon(loop, outward, margin, eps, scratch, area);
}

namespace {

// Whether the geometry layer accepts a shrunk piece (validated in place):
// a sliver it refuses cannot hold a finger.
bool accepted(geometry::Polygon3 &poly, const geometry::Tolerance &tol) {
    try {
        poly = geometry::validateMergedPolygon(std::move(poly), tol);
        return true;
    } catch (const fcg::Error &) {
        return false;
    }
}

// One convex piece shrunk by the margin, as the search takes it, or
// nothing; `area`: its loop_area (validation takes the merged points as they are).
std::optional<geometry::Polygon3> shrunk_piece(const std::vector<Eigen::Vector3d> &piece,
                                               const Eigen::Vector3d &outward, double margin,
                                               const geometry::Tolerance &tol, ShrinkScratch &scratch,
                                               double &area) {
    auto s = shrink_polygon(piece, outward, margin, tol.eps(), scratch, area);
    if (!s) return std::nullopt;
    geometry::Polygon3 poly{std::move(*s), outward};
    if (!accepted(poly, tol)) return std::nullopt;
    return poly;
}

// Whether some piece of the face keeps room for a finger at this margin.
bool face_kept(const polyhedron::Face &face, double margin, const geometry::Tolerance &tol, ShrinkScratch &scratch) {
    double area = 0;
    for (const auto &piece : face.pieces)
        if (shrunk_piece(piece, -face.normal, margin, tol, scratch, area)) return true;
    return false;
}
bool face_kept(const polyhedron::Face &face, double margin, const geometry::Tolerance &tol) {
    ShrinkScratch scratch;
    return face_kept(face, margin, tol, scratch);
}

// The largest 2A / P of the face's pieces: a convex piece of area A and
// perimeter P has inradius at most that (a triangle's is exactly that), and
// shrinking by more than the inradius leaves nothing.
double room_bound(const polyhedron::Face &face) {
    double b = 0;
    for (const auto &piece : face.pieces) {
        double perimeter = 0;
        for (size_t i = 0; i < piece.size(); ++i) perimeter += (piece[(i + 1) % piece.size()] - piece[i]).norm();
        if (perimeter > 0) b = std::max(b, 2.0 * std::abs(loop_area(piece, -face.normal)) / perimeter);
    }
    return b;
}

// x as a reason shows it (number_text, 6 significant digits), read back:
// the value the suggestions check. nullopt if it does not read back.
std::optional<double> shown_margin(double x) {
    const std::string text = number_text(x, 6);
    double shown = 0;
    if (std::from_chars(text.data(), text.data() + text.size(), shown).ec != std::errc()) return std::nullopt;
    return shown;
}

}  // namespace

std::optional<double> largest_margin_for_four_faces(const polyhedron::Polyhedron &object,
                                                    const geometry::Tolerance &tol) {
    // Faces are bisected in decreasing order of room_bound, until the bound
    // of the next one cannot beat the fourth-largest margin found; once
    // four are known, a face that has no room at the fourth-largest is
    // passed over and the others are bisected from there.
    std::vector<std::pair<double, uint32_t>> bound;
    for (uint32_t f = 0; f < object.faces.size(); ++f) bound.emplace_back(room_bound(object.faces[f]), f);
    std::stable_sort(bound.begin(), bound.end(), [](const auto &a, const auto &b) { return a.first > b.first; });
    std::vector<std::pair<double, uint32_t>> best;  // the largest margins found and their faces, at most four
    for (const auto &[b, f] : bound) {
        if (best.size() == 4 && b <= best[3].first) break;
        const auto &face = object.faces[f];
        double lo = best.size() == 4 ? best[3].first : 0.0;  // kept at lo, not at hi
        if (!face_kept(face, lo, tol)) continue;
        double hi = std::max(lo, 1.01 * b + tol.eps());
        for (int it = 0; it < 60 && hi - lo > 1e-9 * hi; ++it) {
            const double mid = 0.5 * (lo + hi);
            (face_kept(face, mid, tol) ? lo : hi) = mid;
        }
        best.emplace_back(lo, f);
        std::sort(best.begin(), best.end(), [](const auto &x, const auto &y) { return x.first > y.first; });
        if (best.size() > 4) best.pop_back();
    }
    if (best.size() < 4) return std::nullopt;
    // The value as it will be shown (6 digits, rounded down), checked rather
    // than assumed to leave the four faces room.
    const std::optional<double> shown = shown_margin(best[3].first * (1 - 1e-5));
    if (!shown) return std::nullopt;
    for (const auto &kept : best)
        if (!face_kept(object.faces[kept.second], *shown, tol)) return std::nullopt;
    return shown;
}

std::optional<double> margin_keeping_most_faces(const polyhedron::Polyhedron &object, const geometry::Tolerance &tol,
                                                uint64_t &kept) {
    // The room_bound of the face at rank nine tenths is where that many
    // faces may still keep room; it is lowered by a fifth at a time until
    // they do (once or twice on a scan, whose faces are nearly all
    // triangles, for which the bound is exact). A face whose bound is below
    // the margin by more than a percent has no room at it and is not shrunk
    // (the clips work in the plane normal to the face's normal, in which a
    // piece tilted by up to 0.1 rad, the coarsest coplanar angle, has a
    // shorter perimeter, by up to 0.5%).
    const size_t n = object.faces.size();
    if (n < 8) return std::nullopt;
    const size_t need = (9 * n + 9) / 10;
    std::vector<double> bound(n);
    for (size_t f = 0; f < n; ++f) bound[f] = room_bound(object.faces[f]);
    std::vector<double> ranked = bound;
    std::nth_element(ranked.begin(), ranked.begin() + (need - 1), ranked.end(), std::greater<double>());
    ShrinkScratch scratch;
    double margin = ranked[need - 1] * (1 - 1e-5);
    for (int step = 0; step < 40 && margin > 1e3 * tol.eps(); ++step, margin *= 0.8) {
        const std::optional<double> shown = shown_margin(margin);
        if (!shown) return std::nullopt;
        kept = 0;
        for (size_t f = 0; f < n; ++f)
            kept += 1.01 * bound[f] >= *shown && face_kept(object.faces[f], *shown, tol, scratch);
        if (kept >= need) return shown;
    }
    return std::nullopt;
}

bool inside_polygon(const std::vector<Eigen::Vector3d> &loop, const Eigen::Vector3d &outward,
                    const Eigen::Vector3d &p, double tol) {
    const size_t n = loop.size();
    for (size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d e = loop[(i + 1) % n] - loop[i];
        if (e.norm() == 0) continue;
        const Eigen::Vector3d in = outward.cross(e).normalized();
        if (in.dot(p - loop[i]) < -tol) return false;
    }
    return true;
}

namespace {

// A worker's buffers for shrink_face and survey_face, passed down to them
// (each thread_local costs a call in a shared library); ShrunkFaces, making
// faces one at a time as the search asks, keeps one per thread.
struct FaceScratch {
    ShrinkScratch shrink;
    std::vector<std::pair<double, geometry::Polygon3>> kept;  // pieces and their areas
    std::vector<Eigen::Vector3d> points;                      // survey_face's triangle
};

// A face's area and area centroid, accumulated piece by piece in one order
// (shrink_face's and survey_face's, so that both give the same bits).
struct Summary {
    double area = 0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    [[gnu::noinline]] void add(double piece_area, const std::vector<Eigen::Vector3d> &points,
                               const Eigen::Vector3d &outward) {
        area += piece_area;
        moment += loop_moment(points, outward);
    }
    Eigen::Vector3d centroid(const Eigen::Vector3d &fallback) const {
        return area > 0 ? Eigen::Vector3d(moment / area) : fallback;
    }
};

// One face shrunk by the margin, or nothing when no piece keeps room.
std::optional<ShrunkFace> shrink_face(const polyhedron::Polyhedron &object, uint32_t f, double margin,
                                      const geometry::Tolerance &tol, FaceScratch &scratch) {
    const auto &face = object.faces[f];
    const Eigen::Vector3d outward = -face.normal;
    ShrunkFace sf;
    sf.face = f;
    std::vector<std::pair<double, geometry::Polygon3>> &kept = scratch.kept;
    kept.clear();
    for (const auto &piece : face.pieces) {
        double area = 0;
        if (auto poly = shrunk_piece(piece, outward, margin, tol, scratch.shrink, area))
            kept.emplace_back(area, std::move(*poly));
    }
    if (kept.empty()) return std::nullopt;
    // (stable_sort allocates even for the one piece of most faces)
    if (kept.size() > 1)
        std::stable_sort(kept.begin(), kept.end(), [](const auto &a, const auto &b) { return a.first > b.first; });
    Summary sum;
    sf.areas.reserve(kept.size());
    sf.pieces.reserve(kept.size());
    for (auto &k : kept) {
        sum.add(k.first, k.second.points, outward);
        sf.areas.push_back(k.first);
        sf.pieces.push_back(std::move(k.second));
    }
    sf.centroid = sum.centroid(sf.pieces.front().points.front());
    return sf;
}

// A face's area and centroid as shrink_face makes them, without making its
// pieces when it is one triangle that shrinks in closed form (nearly every
// face of a scan); otherwise the face itself, made into `made`. False when
// no piece keeps room.
bool survey_face(const polyhedron::Polyhedron &object, uint32_t f, double margin, const geometry::Tolerance &tol,
                 FaceScratch &scratch, double &area, Eigen::Vector3d &centroid, std::optional<ShrunkFace> &made) {
    const auto &face = object.faces[f];
    const Eigen::Vector3d outward = -face.normal;
    if (face.pieces.size() == 1 && face.pieces[0].size() == 3) {
        std::vector<Eigen::Vector3d> &points = scratch.points;
        double piece_area = 0;
        switch (shrink_triangle_into(face.pieces[0], outward, margin, tol.eps(), points, piece_area)) {
        case TriangleShrink::kNothing: return false;
        case TriangleShrink::kLeft: {
            geometry::Polygon3 poly{std::move(points), outward};  // as shrunk_piece takes it
            const bool valid = accepted(poly, tol);
            points = std::move(poly.points);  // the storage, back for the next face
            if (!valid) return false;
            Summary sum;
            sum.add(piece_area, points, outward);
            area = sum.area;
            centroid = sum.centroid(points.front());
            return true;
        }
        case TriangleShrink::kNotApplicable: break;
        }
    }
    made = shrink_face(object, f, margin, tol, scratch);
    if (!made) return false;
    area = 0;
    for (double x : made->areas) area += x;
    centroid = made->centroid;
    return true;
}

}  // namespace

ShrunkFaces shrink_faces(const polyhedron::Polyhedron &object, double margin, const geometry::Tolerance &tol,
                         uint64_t &excluded, unsigned threads) {
    const size_t n = object.faces.size();
    const unsigned workers = face_workers(n, threads);
    // Worker w surveys the faces [n w / workers, n (w + 1) / workers): the
    // parts joined in order are the list one thread makes.
    struct Part {
        std::vector<uint32_t> face;
        std::vector<double> area;
        std::vector<Eigen::Vector3d> centroid;
        std::vector<std::pair<size_t, ShrunkFace>> made;  // (index in the part, face) of those made already
        uint64_t dropped = 0;
    };
    std::vector<Part> parts(workers);
    run_workers(workers, [&](unsigned w) {
        Part &part = parts[w];
        const size_t from = n * w / workers, to = n * (w + 1) / workers;
        part.face.reserve(to - from);
        part.area.reserve(to - from);
        part.centroid.reserve(to - from);
        FaceScratch scratch;
        for (size_t f = from; f < to; ++f) {
            double area = 0;
            Eigen::Vector3d centroid;
            std::optional<ShrunkFace> made;
            if (!survey_face(object, static_cast<uint32_t>(f), margin, tol, scratch, area, centroid, made)) {
                ++part.dropped;
                continue;
            }
            if (made) part.made.emplace_back(part.face.size(), std::move(*made));
            part.face.push_back(static_cast<uint32_t>(f));
            part.area.push_back(area);
            part.centroid.push_back(centroid);
        }
    });
    ShrunkFaces result;
    result.object_ = &object;
    result.margin_ = margin;
    result.tol_ = tol;
    excluded = 0;
    size_t total = 0;
    for (const Part &part : parts) excluded += part.dropped, total += part.face.size();
    result.face_.reserve(total);
    result.area_.reserve(total);
    result.centroid_.reserve(total);
    result.made_ = std::make_unique<ShrunkFace[]>(total);
    result.once_ = std::make_unique<std::once_flag[]>(total);
    for (Part &part : parts) {
        const size_t base = result.face_.size();
        for (auto &m : part.made) {
            const size_t i = base + m.first;
            ShrunkFace &sf = m.second;
            std::call_once(result.once_[i], [&] { result.made_[i] = std::move(sf); });
        }
        result.face_.insert(result.face_.end(), part.face.begin(), part.face.end());
        result.area_.insert(result.area_.end(), part.area.begin(), part.area.end());
        result.centroid_.insert(result.centroid_.end(), part.centroid.begin(), part.centroid.end());
    }
    return result;
}

const ShrunkFace &ShrunkFaces::operator[](size_t i) const {
    std::call_once(once_[i], [this, i] {
        static thread_local FaceScratch scratch;
        std::optional<ShrunkFace> sf = shrink_face(*object_, face_[i], margin_, tol_, scratch);
        // The survey said it keeps room, by the same arithmetic.
        if (!sf) fail(FCG_E_INTERNAL, "pipeline: face " + std::to_string(face_[i]) + " lost its room for a finger");
        made_[i] = std::move(*sf);
    });
    return made_[i];
}

}  // namespace fcg::pipeline::detail
