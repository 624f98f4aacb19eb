// The faces' order for the search. Sets are enumerated by their last
// position in it, then the one before, and so on (the planner's loop), so
// that the sets of the first k faces all come before any set with a later
// one: what comes first decides how soon a capped or time-budgeted search
// meets valid sets. A complete search examines the same sets in any order,
// which then only breaks ties between equal Q.
//
// The faces come in tiers by how nearly they face the centre of mass c_m,
// each tier in its own farthest-point order of normals (SpreadOrder):
//   tier 0, the faces whose polygon holds c_m's foot on their plane, so
//   that a line through c_m along the face's normal meets it;
//   then those whose polygon comes within r h of that foot, h being c_m's
//   height over the plane, for r = 1/32, 1/16, 1/8, 1/4, 1/2 in turn
//   (a line through c_m tilted from the normal by atan r meets them);
//   last, the others and the faces with c_m on their outer side, unless
//   a piece holds the foot (a torus's inner wall about c_m in the hole:
//   their lines of action through c_m serve a concurrent grasp as well;
//   putting them last, 4 of the 5 scanned tori it changed, among 100
//   scan-like meshes, came to their first grasp later).
// The first tiers are taken together, in one spread order, until the
// normals of their first dozen faces span R^3 (a cone's side faces that
// face c_m all point downwards: no four of them pass orientation).
// Four faces of the first tiers with spread normals have lines of action
// that can meet near c_m: a concurrent grasp, with d_c near 0, which q1
// favours. On a convex solid whose every face faces c_m (the Platonic
// solids, prisms, spheres, the example) the order is the spread order of
// every face. On a scan of a box, whose sides come as hundreds of small
// faces with normals in six bundles, the spread order alone met the first
// valid set after 131,072 sets of a 1,200-face box (5.5 s); the noise tilts
// the small faces so that often only a few of one side hold the foot, and
// the tiers bring those nearly facing it from every side into the first
// few dozen positions.
#include "pipeline/search_order.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "pipeline/internal.h"

namespace fcg::pipeline::detail {

namespace {

// The tiers' bounds on (distance from c_m's foot to the face) / (c_m's height).
constexpr double kTierRatio[] = {1.0 / 32, 1.0 / 16, 1.0 / 8, 1.0 / 4, 1.0 / 2};
// The last tier: past every bound.
constexpr unsigned char kLastTier = std::size(kTierRatio) + 1;

// The face's tier about c (the comment above), in one pass over its
// pieces' edges: c's foot on the plane lies in a piece when it is inside
// every edge of it to within eps (so that the faces of a symmetric
// tessellation meeting at the foot are judged alike), and otherwise its
// distance to the nearest piece outline over c's height (on the inner side)
// picks the tier.
unsigned char tier_of(const polyhedron::Face &f, const Eigen::Vector3d &c, double eps) {
    const double h = f.normal.dot(c) - f.offset;  // the normal points inward
    const Eigen::Vector3d foot = c - h * f.normal;
    double d2 = std::numeric_limits<double>::infinity();
    for (const polyhedron::Polygon3 &q : f.pieces) {
        bool in = true;
        for (size_t k = 0, m = q.size(); k < m; ++k) {
            const Eigen::Vector3d e = q[(k + 1) % m] - q[k], to_foot = foot - q[k];
            // Pieces run counter-clockwise seen from outside (normal inward):
            // the foot is inside an edge when (e x (foot - q_k)) . n <= 0.
            in = in && e.cross(to_foot).dot(f.normal) <= eps * e.norm();
            const double len2 = e.squaredNorm();
            const double t = len2 > 0 ? std::clamp(e.dot(to_foot) / len2, 0.0, 1.0) : 0.0;
            d2 = std::min(d2, (q[k] + t * e - foot).squaredNorm());
        }
        if (in) return 0;
    }
    if (!(h > 0)) return kLastTier;  // c on the outer side
    const double r = std::sqrt(d2) / h;
    unsigned char t = 1;
    for (double bound : kTierRatio) {
        if (r <= bound) return t;
        ++t;
    }
    return t;
}

// Whether the unit vectors positively span R^3: the origin strictly inside
// their convex hull (by 1e-9), every facet found by brute force over the
// triples (for the dozen vectors it is asked about); a flat set (fewer than
// four vectors, or all in one plane) has no facet and does not span.
bool spans(const std::vector<Eigen::Vector3d> &v) {
    const size_t n = v.size();
    bool facet = false;
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j)
            for (size_t k = j + 1; k < n; ++k) {
                Eigen::Vector3d w = (v[j] - v[i]).cross(v[k] - v[i]);
                const double len = w.norm();
                if (!(len > 1e-12)) continue;
                w /= len;
                double lo = 0, hi = 0;
                for (size_t l = 0; l < n; ++l) {
                    const double s = w.dot(v[l] - v[i]);
                    lo = std::min(lo, s), hi = std::max(hi, s);
                }
                if (hi > 1e-12 && lo < -1e-12) continue;   // not a facet
                if (hi <= 1e-12 && lo >= -1e-12) continue;  // every vector in its plane: no volume here
                if (hi > 1e-12) w = -w;                    // outward
                facet = true;
                if (!(w.dot(v[i]) > 1e-9)) return false;  // the origin is not strictly inside this facet
            }
    return facet;
}

// How many of a group's first faces in spread order are asked whether they
// span (the spread order's first dozen cover the directions it has).
constexpr size_t kSpanProbe = 12;

}  // namespace

SearchOrder::SearchOrder(const std::vector<Eigen::Vector3d> &normals, const std::vector<unsigned char> &tier,
                         const std::vector<double> &area, std::unique_ptr<SpreadOrder> group0)
    : size_(normals.size()) {
    unsigned char top = 0;
    for (unsigned char t : tier) top = std::max(top, t);
    group_.resize(size_t{top} + 1);
    for (uint32_t i = 0; i < size_; ++i) group_[tier[i]].push_back(i);
    start_.push_back(0);
    for (const std::vector<uint32_t> &members : group_) {
        if (group0 && order_.empty() && group0->size() == members.size()) {
            order_.push_back(std::move(group0));
            start_.push_back(start_.back() + members.size());
            continue;
        }
        std::vector<Eigen::Vector3d> n;
        n.reserve(members.size());
        size_t first = 0;
        double largest = -1;
        for (size_t k = 0; k < members.size(); ++k) {
            n.push_back(normals[members[k]]);
            if (area[members[k]] > largest) largest = area[members[k]], first = k;
        }
        order_.push_back(std::make_unique<SpreadOrder>(n, first));
        start_.push_back(start_.back() + members.size());
    }
}

const std::vector<uint32_t> &SearchOrder::all() const {
    std::call_once(all_once_, [this] {
        all_.reserve(size_);
        for (size_t p = 0; p < size_; ++p) all_.push_back((*this)[p]);
    });
    return all_;
}

std::unique_ptr<SearchOrder> search_order(const polyhedron::Polyhedron &object, const ShrunkFaces &shrunk,
                                          const std::vector<double> &area, const Eigen::Vector3d &com, double eps,
                                          unsigned threads) {
    const size_t n = shrunk.size();
    std::vector<Eigen::Vector3d> normals(n);
    std::vector<unsigned char> tier(n);
    // Each face's tier on its own: worker w takes [n w / workers, n (w + 1) / workers).
    const unsigned workers = face_workers(n, threads);
    run_workers(workers, [&](unsigned w) {
        for (size_t i = n * w / workers; i < n * (w + 1) / workers; ++i) {
            const polyhedron::Face &f = object.faces[shrunk.face(i)];
            normals[i] = f.normal;
            tier[i] = tier_of(f, com, eps);
        }
    });
    unsigned char top = 0;
    for (unsigned char t : tier) top = std::max(top, t);
    // The first tiers are taken together, in one spread order, until their
    // first faces' normals span R^3: the faces of a cone's side that face
    // its centre of mass all point downwards, and every set of them failed
    // orientation (C(70, 4) sets of a 4,700-face cone). The spread order
    // of the tiers taken together is group 0's (the same faces, in
    // ascending index, from the same largest face): SearchOrder keeps it.
    std::unique_ptr<SpreadOrder> group0;
    for (unsigned char t = 0; t < top; ++t) {
        std::vector<Eigen::Vector3d> members;
        std::vector<double> member_area;
        for (size_t i = 0; i < n; ++i)
            if (tier[i] <= t) members.push_back(normals[i]), member_area.push_back(area[i]);
        if (members.empty()) continue;
        const size_t first = static_cast<size_t>(std::max_element(member_area.begin(), member_area.end()) -
                                                 member_area.begin());
        auto spread = std::make_unique<SpreadOrder>(members, first);
        std::vector<Eigen::Vector3d> probe;
        for (size_t p = 0; p < std::min(members.size(), kSpanProbe); ++p) probe.push_back(members[(*spread)[p]]);
        if (spans(probe)) {
            for (unsigned char &x : tier) x = x <= t ? 0 : x;
            group0 = std::move(spread);
            break;
        }
    }
    return std::make_unique<SearchOrder>(normals, tier, area, std::move(group0));
}

}  // namespace fcg::pipeline::detail
