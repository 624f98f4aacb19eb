// The object's rotation symmetries (symmetry.h). Each is found by mapping
// one reference face, its normal and its farthest vertex, onto every face
// that could be its image, and kept when every face's pieces land on a
// face's pieces; the set found is checked to be a group.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/SVD>

#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// More rotations than this are not looked for (|G| face maps are kept).
constexpr size_t kMaxRotations = 1024;
// Above this many faces the O(F^2) search for the reference face's images
// is not started: such meshes (scans, fine tessellations) are rarely
// symmetric to the tolerance anyway.
constexpr size_t kMaxFaces = 4000;
// How much looser than the tolerance the first match, before R is fitted.
constexpr double kLoose = 100;

// Rotation-invariant description of a face, for its possible images.
struct FaceInfo {
    Vector3d c;          // centroid, from c_m
    Vector3d n;          // unit outward normal
    double offset = 0;   // n . (x - c_m) on the face plane
    double area = 0;
    size_t points = 0;   // over all pieces
};

bool same_shape(const FaceInfo &a, const FaceInfo &b, double tol) {
    return a.points == b.points && std::abs(a.offset - b.offset) <= tol &&
           std::abs(a.c.norm() - b.c.norm()) <= tol && std::abs(a.area - b.area) <= 8 * tol * (std::sqrt(a.area) + tol);
}

Matrix3d frame_of(const Vector3d &a, const Vector3d &b) {
    Matrix3d f;
    f.col(0) = a.normalized();
    f.col(1) = (b - b.dot(f.col(0)) * f.col(0)).normalized();
    f.col(2) = f.col(0).cross(f.col(1));
    return f;
}

class Finder {
public:
    Finder(const polyhedron::Polyhedron &object, const std::vector<ShrunkFace> &shrunk, const Vector3d &com, double tol,
           std::chrono::steady_clock::time_point deadline)
        : shrunk_(shrunk), com_(com), tol_(tol), deadline_(deadline), info_(shrunk.size()) {
        for (size_t i = 0; i < shrunk.size(); ++i) {
            const polyhedron::Face &f = object.faces[shrunk[i].face];
            FaceInfo &fi = info_[i];
            fi.c = shrunk[i].centroid - com;
            fi.n = f.normal;
            fi.offset = f.offset - f.normal.dot(com);
            for (double a : shrunk[i].areas) fi.area += a;
            for (const auto &p : shrunk[i].pieces) fi.points += p.points.size();
        }
        by_x_.resize(shrunk.size());
        for (uint32_t i = 0; i < by_x_.size(); ++i) by_x_[i] = i;
        std::sort(by_x_.begin(), by_x_.end(), [this](uint32_t a, uint32_t b) { return info_[a].c.x() < info_[b].c.x(); });
    }

    std::vector<Rotation> find() {
        std::vector<Rotation> found;
        const size_t n = shrunk_.size();
        Rotation id;
        id.R.setIdentity();
        if (!try_rotation(id.R, id, tol_)) return {};  // cannot happen: the identity maps every face to itself
        found.push_back(std::move(id));
        if (n < 4 || n > kMaxFaces) return found;
        // Reference: the face with the fewest possible images (then the
        // largest), its frame from the normal and the farthest point of its
        // pieces from its centroid (the longest lever, the best-conditioned R).
        size_t ref = 0, fewest = std::numeric_limits<size_t>::max();
        for (size_t i = 0; i < n; ++i) {
            size_t count = 0;
            for (size_t j = 0; j < n; ++j) count += same_shape(info_[i], info_[j], tol_);
            if (count < fewest || (count == fewest && info_[i].area > info_[ref].area)) fewest = count, ref = i;
        }
        const Vector3d v_ref = farthest_point(ref) - com_ - info_[ref].c;
        if (v_ref.norm() <= 100 * tol_) return found;
        const Matrix3d from = frame_of(info_[ref].n, v_ref);
        for (size_t j = 0; j < n && found.size() < kMaxRotations; ++j) {
            if (!same_shape(info_[ref], info_[j], kLoose * tol_)) continue;
            if (std::chrono::steady_clock::now() > deadline_) return {found.front()};
            const double lever = v_ref.norm();
            for (const auto &piece : shrunk_[j].pieces)
                for (const Vector3d &w : piece.points) {
                    const Vector3d v = w - com_ - info_[j].c;
                    if (std::abs(v.norm() - lever) > kLoose * tol_) continue;
                    // The reference's frame fixes R only as well as one face
                    // (a float mesh's small face tilts it): match loosely, fit
                    // R to every point matched, then match at the tolerance.
                    Rotation r;
                    const Matrix3d rough = frame_of(info_[j].n, v) * from.transpose();
                    if (!try_rotation(rough, r, kLoose * tol_)) continue;
                    r.R = fitted(r, kLoose * tol_);
                    if (!try_rotation(r.R, r, tol_)) continue;
                    if (std::any_of(found.begin(), found.end(), [&r](const Rotation &g) { return g.face == r.face; }))
                        continue;
                    found.push_back(std::move(r));
                }
        }
        if (std::chrono::steady_clock::now() > deadline_ || !is_group(found)) found.resize(1);
        return found;
    }

private:
    Vector3d farthest_point(size_t i) const {
        Vector3d best = shrunk_[i].centroid;
        double d = -1;
        for (const auto &piece : shrunk_[i].pieces)
            for (const Vector3d &p : piece.points)
                if ((p - shrunk_[i].centroid).norm() > d) d = (p - shrunk_[i].centroid).norm(), best = p;
        return best;
    }

    // The face whose centroid is R c_i (within tol) and whose normal is R n_i.
    int image_of(const Matrix3d &R, size_t i, double tol) const {
        const Vector3d c = R * info_[i].c, nr = R * info_[i].n;
        auto lo = std::lower_bound(by_x_.begin(), by_x_.end(), c.x() - tol,
                                   [this](uint32_t a, double x) { return info_[a].c.x() < x; });
        for (auto it = lo; it != by_x_.end() && info_[*it].c.x() <= c.x() + tol; ++it)
            if ((info_[*it].c - c).norm() <= tol && info_[*it].n.dot(nr) > 1 - 1e-6) return static_cast<int>(*it);
        return -1;
    }

    // Maps every face's pieces onto its image's (point sets equal within
    // tol); fills r.R, r.face and r.piece.
    bool try_rotation(const Matrix3d &R, Rotation &r, double tol) const {
        const size_t n = shrunk_.size();
        r.R = R;
        r.face.assign(n, 0);
        r.piece.assign(n, {});
        std::vector<char> taken(n, 0);
        for (size_t i = 0; i < n; ++i) {
            const int j = image_of(R, i, tol);
            if (j < 0 || taken[j] || !same_shape(info_[i], info_[j], tol)) return false;
            const auto &from = shrunk_[i].pieces, &to = shrunk_[j].pieces;
            if (from.size() != to.size()) return false;
            std::vector<char> used(to.size(), 0);
            for (const auto &p : from) {
                int hit = -1;
                for (size_t q = 0; q < to.size() && hit < 0; ++q)
                    if (!used[q] && same_points(R, p, to[q], tol)) hit = static_cast<int>(q);
                if (hit < 0) return false;
                used[hit] = 1;
                r.piece[i].push_back(hit);
            }
            taken[j] = 1;
            r.face[i] = static_cast<uint32_t>(j);
        }
        return true;
    }

    // Where a's first point lands in b when a's points, turned by R, are
    // b's in the same cyclic order (a rotation keeps a piece's
    // counter-clockwise order as seen from outside), within tol; -1 if not.
    int cyclic_match(const Matrix3d &R, const geometry::Polygon3 &a, const geometry::Polygon3 &b, double tol) const {
        const size_t k = a.points.size();
        if (k == 0 || b.points.size() != k) return -1;
        auto turned = [&](size_t m) { return Vector3d(R * (a.points[m] - com_) + com_); };
        const Vector3d first = turned(0);
        size_t shift = 0;
        for (size_t s = 1; s < k; ++s)
            if ((b.points[s] - first).norm() < (b.points[shift] - first).norm()) shift = s;
        for (size_t m = 0; m < k; ++m)
            if ((b.points[(shift + m) % k] - turned(m)).norm() > tol) return -1;
        return static_cast<int>(shift);
    }

    bool same_points(const Matrix3d &R, const geometry::Polygon3 &a, const geometry::Polygon3 &b, double tol) const {
        return cyclic_match(R, a, b, tol) >= 0;
    }

    // The rotation about c_m that best maps the points of r's faces onto
    // their images (least squares, Kabsch), point to point as r matched them.
    Matrix3d fitted(const Rotation &r, double tol) const {
        Matrix3d H = Matrix3d::Zero();
        for (size_t i = 0; i < shrunk_.size(); ++i)
            for (size_t k = 0; k < shrunk_[i].pieces.size(); ++k) {
                const geometry::Polygon3 &from = shrunk_[i].pieces[k], &to = shrunk_[r.face[i]].pieces[r.piece[i][k]];
                const size_t shift = static_cast<size_t>(std::max(0, cyclic_match(r.R, from, to, tol)));
                for (size_t m = 0; m < from.points.size(); ++m)
                    H += (to.points[(shift + m) % to.points.size()] - com_) * (from.points[m] - com_).transpose();
            }
        const Eigen::JacobiSVD<Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Matrix3d d = Matrix3d::Identity();
        d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
        return svd.matrixU() * d * svd.matrixV().transpose();
    }

    // Closed under composition (the identity is first); within tolerances
    // a set of near-symmetries might not be, and orbits need a group.
    static bool is_group(const std::vector<Rotation> &g) {
        std::vector<uint32_t> c;
        for (const Rotation &a : g)
            for (const Rotation &b : g) {
                c.resize(a.face.size());
                for (size_t i = 0; i < c.size(); ++i) c[i] = a.face[b.face[i]];
                if (std::none_of(g.begin(), g.end(), [&c](const Rotation &x) { return x.face == c; })) return false;
            }
        return true;
    }

    const std::vector<ShrunkFace> &shrunk_;
    const Vector3d com_;
    const double tol_;
    const std::chrono::steady_clock::time_point deadline_;
    std::vector<FaceInfo> info_;
    std::vector<uint32_t> by_x_;
};

uint64_t choose(uint64_t n, int k) {
    if (n < static_cast<uint64_t>(k)) return 0;
    uint64_t r = 1;
    for (int i = 0; i < k; ++i) r = r * (n - i) / (i + 1);
    return r;
}

}  // namespace

std::vector<Rotation> rotation_symmetries(const polyhedron::Polyhedron &object, const std::vector<ShrunkFace> &shrunk,
                                          const Eigen::Vector3d &com, std::chrono::steady_clock::time_point deadline) {
    double largest = 0;
    for (const Eigen::Vector3d &v : object.vertices) largest = std::max(largest, v.cwiseAbs().maxCoeff());
    return Finder(object, shrunk, com, 1e-6 * std::max(object.length_scale, largest), deadline).find();
}

SetOrbits::SetOrbits(const std::vector<Rotation> &rotations, const std::vector<uint32_t> &search_order)
    : n_(static_cast<uint32_t>(search_order.size())) {
    std::vector<uint32_t> position(n_);
    for (uint32_t p = 0; p < n_; ++p) position[search_order[p]] = p;
    for (const Rotation &r : rotations) {
        std::vector<uint32_t> m(n_);
        for (uint32_t p = 0; p < n_; ++p) m[p] = position[r.face[search_order[p]]];
        maps_.push_back(std::move(m));
    }
    orbit_min_.resize(n_);
    for (uint32_t p = 0; p < n_; ++p) {
        orbit_min_[p] = p;
        for (const auto &m : maps_) orbit_min_[p] = std::min(orbit_min_[p], m[p]);
    }
    // Sets before (a, b, c, d): those with a smaller first position, then
    // with the same first and a smaller second, and so on.
    before_a_.assign(n_ + 1, 0);
    before_b_.assign(n_ + 1, 0);
    before_c_.assign(n_ + 1, 0);
    for (uint32_t x = 0; x < n_; ++x) {
        before_a_[x + 1] = before_a_[x] + choose(n_ - 1 - x, 3);
        before_b_[x + 1] = before_b_[x] + choose(n_ - 1 - x, 2);
        before_c_[x + 1] = before_c_[x] + choose(n_ - 1 - x, 1);
    }
}

uint64_t SetOrbits::rank(const std::array<uint32_t, 4> &p) const {
    return before_a_[p[0]] + (before_b_[p[1]] - before_b_[p[0] + 1]) + (before_c_[p[2]] - before_c_[p[1] + 1]) +
           (p[3] - p[2] - 1);
}

uint64_t SetOrbits::sets_from(uint32_t a) const { return choose(n_ - 1 - a, 3); }

std::array<uint32_t, 4> SetOrbits::image(size_t g, const std::array<uint32_t, 4> &p) const {
    std::array<uint32_t, 4> q{maps_[g][p[0]], maps_[g][p[1]], maps_[g][p[2]], maps_[g][p[3]]};
    std::sort(q.begin(), q.end());
    return q;
}

bool SetOrbits::leads(const std::array<uint32_t, 4> &p, uint64_t rank_p) const {
    for (size_t g = 1; g < maps_.size(); ++g)
        if (rank(image(g, p)) < rank_p) return false;
    return true;
}

void SetOrbits::images(const std::array<uint32_t, 4> &p, uint64_t limit, std::vector<Image> &out) const {
    out.clear();
    for (size_t g = 0; g < maps_.size(); ++g) {
        const uint64_t r = rank(image(g, p));
        if (r < limit) out.push_back({r, g});
    }
    std::sort(out.begin(), out.end(), [](const Image &a, const Image &b) {
        return a.rank != b.rank ? a.rank < b.rank : a.rotation < b.rotation;
    });
    out.erase(std::unique(out.begin(), out.end(), [](const Image &a, const Image &b) { return a.rank == b.rank; }),
              out.end());
}

Candidate rotated(const Candidate &c, const Rotation &r, uint64_t rank) {
    Candidate m = c;
    for (int i = 0; i < 4; ++i) {
        m.slots[i] = r.face[c.slots[i]];
        m.piece[i] = r.piece[c.slots[i]][c.piece[i]];
        m.n_f[i] = r.R * c.n_f[i];
    }
    m.order = rank;
    return m;
}

}  // namespace fcg::pipeline::detail
