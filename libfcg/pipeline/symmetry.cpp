// The object's rotation symmetries (declared in internal.h). Each is found
// by mapping one reference face, its normal and its farthest vertex, onto
// every face that could be its image, and kept when every face's outline
// lands on a face's outline and its shrunk pieces on that face's pieces;
// the set found is checked to be a group.
//
// Outlines (the polyhedron's face loops, made of mesh vertices) are matched
// at the tolerance; shrunk pieces only loosely (kLoose times it), since
// offsetting a thin face's edges amplifies a float mesh's rounding.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <Eigen/SVD>

#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Points = std::vector<Vector3d>;

// More rotations than this are not looked for (the group then reads as none).
constexpr size_t kMaxRotations = 256;
// Above this many faces no symmetry is looked for: the candidates' checks
// are O(F) each, and such meshes (scans, fine tessellations) need a time
// budget anyway.
constexpr size_t kMaxFaces = 1000;
// How much looser than the tolerance the first match (before R is fitted)
// and the match of shrunk pieces.
constexpr double kLoose = 100;
// Objects whose coordinates reach beyond this many times their size are
// not searched for symmetries (see rotation_symmetries).
constexpr double kMaxFarness = 100;

// Rotation-invariant description of a face, for its possible images.
struct FaceInfo {
    Vector3d c;          // mean of its outline's points, from c_m
    Vector3d n;          // unit normal
    double offset = 0;   // n . (x - c_m) on the face plane
    double area = 0;
    size_t points = 0;   // over all its loops
    const std::vector<Points> *loops = nullptr;
};

// Whether b may be a's image: as many outline points and loops, the same
// plane offset and distance from c_m (the outlines decide; an area test
// would only add rounding of its own).
bool same_shape(const FaceInfo &a, const FaceInfo &b, double tol) {
    return a.points == b.points && a.loops->size() == b.loops->size() && std::abs(a.offset - b.offset) <= tol &&
           std::abs(a.c.norm() - b.c.norm()) <= tol;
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
    Finder(const polyhedron::Polyhedron &object, const ShrunkFaces &shrunk, const Vector3d &com, double tol,
           uint64_t max_work)
        : shrunk_(shrunk), com_(com), tol_(tol), max_work_(max_work), info_(shrunk.size()) {
        for (size_t i = 0; i < shrunk.size(); ++i) {
            const polyhedron::Face &f = object.faces[shrunk.face(i)];
            FaceInfo &fi = info_[i];
            fi.loops = &f.loops;
            fi.c.setZero();
            for (const Points &loop : f.loops)
                for (const Vector3d &p : loop) fi.c += p, ++fi.points;
            fi.c = fi.points ? Vector3d(fi.c / double(fi.points) - com) : Vector3d::Zero();
            fi.n = f.normal;
            fi.offset = f.offset - f.normal.dot(com);
            fi.area = f.area;
        }
        by_x_.resize(shrunk.size());
        for (uint32_t i = 0; i < by_x_.size(); ++i) by_x_[i] = i;
        std::sort(by_x_.begin(), by_x_.end(), [this](uint32_t a, uint32_t b) { return info_[a].c.x() < info_[b].c.x(); });
    }

    // Just the identity: every face and piece to itself.
    std::vector<Rotation> identity() const {
        std::vector<Rotation> only(1);
        Rotation &id = only.front();
        id.R.setIdentity();
        id.face.resize(shrunk_.size());
        id.piece.resize(shrunk_.size());
        for (size_t i = 0; i < shrunk_.size(); ++i) {
            id.face[i] = static_cast<uint32_t>(i);
            for (size_t k = 0; k < shrunk_[i].pieces.size(); ++k) id.piece[i].push_back(static_cast<int>(k));
        }
        return only;
    }

    std::vector<Rotation> find() {
        const size_t n = shrunk_.size();
        std::vector<Rotation> found = identity();
        // The identity matches itself unless two faces lie within tol of each
        // other (or a face has no outline): then no other is looked for.
        Rotation check;
        if (n < 4 || n > kMaxFaces || !try_rotation(Matrix3d::Identity(), check, tol_, {}) ||
            check.face != found[0].face)
            return found;
        // Reference: the face with the fewest possible images (then the
        // largest), its frame from the normal and the farthest point of its
        // outline from its centre (the longest lever, the best-conditioned R).
        size_t ref = 0, fewest = std::numeric_limits<size_t>::max();
        work_ += n * n;
        for (size_t i = 0; i < n; ++i) {
            size_t count = 0;
            for (size_t j = 0; j < n; ++j) count += same_shape(info_[i], info_[j], tol_);
            if (count < fewest || (count == fewest && info_[i].area > info_[ref].area)) fewest = count, ref = i;
        }
        const Vector3d v_ref = farthest_point(ref) - com_ - info_[ref].c;
        const double lever = v_ref.norm();
        if (lever <= 4 * kLoose * tol_) return found;  // no lever to fix a frame with
        const Matrix3d from = frame_of(info_[ref].n, v_ref);
        for (size_t j = 0; j < n; ++j) {
            if (!same_shape(info_[ref], info_[j], kLoose * tol_)) continue;
            for (const Points &loop : *info_[j].loops)
                for (const Vector3d &w : loop) {
                    if (work_ > max_work_ || found.size() > kMaxRotations) return identity();
                    const Vector3d v = w - com_ - info_[j].c;
                    if (std::abs(v.norm() - lever) > kLoose * tol_) continue;
                    // The reference's frame fixes R only as well as one face
                    // (a float mesh's small face tilts it): match loosely, fit
                    // R to every outline point matched, then match at the
                    // tolerance. A face map already found (a turn about an axis
                    // that keeps every face in place) is not checked again.
                    Rotation r;
                    const Matrix3d rough = frame_of(info_[j].n, v) * from.transpose();
                    if (!try_rotation(rough, r, kLoose * tol_, found)) continue;
                    r.R = fitted(r, kLoose * tol_);
                    if (!try_rotation(r.R, r, tol_, found)) continue;
                    found.push_back(std::move(r));
                }
        }
        if (found.size() > kMaxRotations || !is_group(found)) return identity();
        return found;
    }

private:
    Vector3d farthest_point(size_t i) const {
        const Vector3d centre = info_[i].c + com_;
        Vector3d best = centre;
        for (const Points &loop : *info_[i].loops)
            for (const Vector3d &p : loop)
                if ((p - centre).norm() > (best - centre).norm()) best = p;
        return best;
    }

    // The face whose centre is R c_i (within tol) and whose normal is R n_i.
    int image_of(const Matrix3d &R, size_t i, double tol) {
        const Vector3d c = R * info_[i].c, nr = R * info_[i].n;
        auto lo = std::lower_bound(by_x_.begin(), by_x_.end(), c.x() - tol,
                                   [this](uint32_t a, double x) { return info_[a].c.x() < x; });
        for (auto it = lo; it != by_x_.end() && info_[*it].c.x() <= c.x() + tol; ++it) {
            ++work_;
            if ((info_[*it].c - c).norm() <= tol && info_[*it].n.dot(nr) > 1 - 1e-6) return static_cast<int>(*it);
        }
        return -1;
    }

    // Maps every face onto its image (face centres and normals), and when
    // that map is not among `known`, checks it: outer loop onto outer loop
    // and holes onto holes within tol, shrunk pieces onto pieces within
    // kLoose tol; fills r.R, r.face and r.piece.
    bool try_rotation(const Matrix3d &R, Rotation &r, double tol, const std::vector<Rotation> &known) {
        const size_t n = shrunk_.size();
        r.R = R;
        r.face.assign(n, 0);
        r.piece.assign(n, {});
        std::vector<char> taken(n, 0);
        for (size_t i = 0; i < n; ++i) {
            const int j = image_of(R, i, tol);
            if (j < 0 || taken[j] || !same_shape(info_[i], info_[j], tol)) return false;
            taken[j] = 1;
            r.face[i] = static_cast<uint32_t>(j);
        }
        if (std::any_of(known.begin(), known.end(), [&r](const Rotation &g) { return g.face == r.face; })) return false;
        for (size_t i = 0; i < n; ++i) {
            const size_t j = r.face[i];
            const std::vector<Points> &la = *info_[i].loops, &lb = *info_[j].loops;
            if (!match_all(R, pointers(la, 0, 1), pointers(lb, 0, 1), tol, nullptr) ||
                !match_all(R, pointers(la, 1, la.size()), pointers(lb, 1, lb.size()), tol, nullptr))
                return false;
            std::vector<const Points *> from, to;
            for (const auto &p : shrunk_[i].pieces) from.push_back(&p.points);
            for (const auto &p : shrunk_[j].pieces) to.push_back(&p.points);
            if (!match_all(R, from, to, kLoose * tol, &r.piece[i])) return false;
        }
        return true;
    }

    static std::vector<const Points *> pointers(const std::vector<Points> &loops, size_t from, size_t to) {
        std::vector<const Points *> p;
        for (size_t k = from; k < std::min(to, loops.size()); ++k) p.push_back(&loops[k]);
        return p;
    }

    // Each of a's point lists onto a distinct one of b's (cyclic_match),
    // the first that fits; `which` (optional) gets their indices in b.
    bool match_all(const Matrix3d &R, const std::vector<const Points *> &a, const std::vector<const Points *> &b,
                   double tol, std::vector<int> *which) {
        if (a.size() != b.size()) return false;
        std::vector<char> used(b.size(), 0);
        for (const Points *p : a) {
            int hit = -1;
            for (size_t q = 0; q < b.size() && hit < 0; ++q)
                if (!used[q] && cyclic_match(R, *p, *b[q], tol) >= 0) hit = static_cast<int>(q);
            if (hit < 0) return false;
            used[hit] = 1;
            if (which) which->push_back(hit);
        }
        return true;
    }

    // Where a's first point lands in b when a's points, turned by R, are
    // b's in the same cyclic order (a rotation keeps a loop's orientation
    // as seen from outside), within tol; -1 if not.
    int cyclic_match(const Matrix3d &R, const Points &a, const Points &b, double tol) {
        const size_t k = a.size();
        if (k == 0 || b.size() != k) return -1;
        work_ += 2 * k;
        auto turned = [&](size_t m) { return Vector3d(R * (a[m] - com_) + com_); };
        const Vector3d first = turned(0);
        size_t shift = 0;
        for (size_t s = 1; s < k; ++s)
            if ((b[s] - first).norm() < (b[shift] - first).norm()) shift = s;
        for (size_t m = 0; m < k; ++m)
            if ((b[(shift + m) % k] - turned(m)).norm() > tol) return -1;
        return static_cast<int>(shift);
    }

    // The rotation about c_m that best maps the outer loops of r's faces
    // onto their images' (least squares, Kabsch), point to point.
    Matrix3d fitted(const Rotation &r, double tol) {
        Matrix3d H = Matrix3d::Zero();
        for (size_t i = 0; i < shrunk_.size(); ++i) {
            const Points &from = info_[i].loops->front(), &to = info_[r.face[i]].loops->front();
            const size_t shift = static_cast<size_t>(std::max(0, cyclic_match(r.R, from, to, tol)));
            for (size_t m = 0; m < from.size(); ++m)
                H += (to[(shift + m) % to.size()] - com_) * (from[m] - com_).transpose();
        }
        const Eigen::JacobiSVD<Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Matrix3d d = Matrix3d::Identity();
        d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
        return svd.matrixU() * d * svd.matrixV().transpose();
    }

    // Closed under composition (the identity is first): within tolerances
    // a set of near-symmetries might not be, and orbits need a group of
    // face maps. O(|G|^2 F log |G|).
    bool is_group(const std::vector<Rotation> &g) {
        std::map<std::vector<uint32_t>, size_t> index;
        for (size_t k = 0; k < g.size(); ++k) index.emplace(g[k].face, k);
        std::vector<uint32_t> c;
        for (const Rotation &a : g)
            for (const Rotation &b : g) {
                c.resize(a.face.size());
                for (size_t i = 0; i < c.size(); ++i) c[i] = a.face[b.face[i]];
                work_ += c.size();
                if (!index.count(c)) return false;
            }
        return true;
    }

    const ShrunkFaces &shrunk_;
    const Vector3d com_;
    const double tol_;
    const uint64_t max_work_;
    uint64_t work_ = 0;  // points compared and the like, against max_work_
    std::vector<FaceInfo> info_;
    std::vector<uint32_t> by_x_;
};

}  // namespace

std::vector<Rotation> rotation_symmetries(const polyhedron::Polyhedron &object, const ShrunkFaces &shrunk,
                                          const Eigen::Vector3d &com, double largest, uint64_t max_work) {
    // Far from its origin (beyond kMaxFarness sizes) an object's tolerance
    // would grow towards its own size: no symmetry is looked for there.
    const double tol = 1e-6 * std::max(object.length_scale, largest);
    if (!(largest <= kMaxFarness * object.length_scale)) return Finder(object, shrunk, com, tol, max_work).identity();
    return Finder(object, shrunk, com, tol, max_work).find();
}

SetOrbits::SetOrbits(const std::vector<Rotation> &rotations, const std::vector<uint32_t> &search_order) {
    const size_t n = search_order.size();
    std::vector<uint32_t> position(n);
    for (uint32_t p = 0; p < n; ++p) position[search_order[p]] = p;
    for (const Rotation &r : rotations) {
        std::vector<uint32_t> m(n);
        for (uint32_t p = 0; p < n; ++p) m[p] = position[r.face[search_order[p]]];
        maps_.push_back(std::move(m));
    }
}

uint64_t SetOrbits::rank(const std::array<uint32_t, 4> &p) {
    return choose(p[0], 1) + choose(p[1], 2) + choose(p[2], 3) + choose(p[3], 4);
}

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
