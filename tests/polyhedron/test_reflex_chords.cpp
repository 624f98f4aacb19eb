// The convex split of faces with holes or reflex corners
// (polyhedron/reflex_chords.h): known splits, the cells' properties on
// random polygons with holes (convex, counter-clockwise, tiling the polygon
// once, checked at sample points; ear clipping's pieces too where chords
// cross), that a turned, moved polygon whose loops start elsewhere and whose
// holes come in another order gets the same cells, turned and moved, and
// that crossing chords (a plate with four holes) leave the face to ear
// clipping, which keeps large pieces.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "polyhedron/polygon2d.h"
#include "polyhedron/reflex_chords.h"

using fcg::polyhedron::convex_decomposition;
using fcg::polyhedron::Loop2;
using fcg::polyhedron::reflex_chord_split;
using fcg::polyhedron::twice_signed_area;
using V2 = Eigen::Vector2d;

namespace {

constexpr double kTol = 1e-9;

Loop2 loop(std::initializer_list<std::array<double, 2>> pts) {
    Loop2 l;
    for (const auto &p : pts) l.emplace_back(p[0], p[1]);
    return l;
}

std::vector<Loop2> split(const Loop2 &outer, const std::vector<Loop2> &holes = {}) {
    const auto cells = reflex_chord_split(outer, holes, kTol);
    EXPECT_TRUE(cells.has_value());
    return cells ? *cells : std::vector<Loop2>{};
}

std::vector<double> areas(const std::vector<Loop2> &cells) {
    std::vector<double> a;
    for (const Loop2 &c : cells) a.push_back(twice_signed_area(c) / 2);
    return a;
}

// Whether the cell (convex, counter-clockwise) holds p more than m inside
// (1), less than m from its boundary (0), or not (-1).
int holds(const Loop2 &c, const V2 &p, double m) {
    int r = 1;
    for (size_t i = 0; i < c.size(); ++i) {
        const V2 e = c[(i + 1) % c.size()] - c[i], w = p - c[i];
        const double d = (e.x() * w.y() - e.y() * w.x()) / e.norm();
        if (d < -m) return -1;
        if (d < m) r = 0;
    }
    return r;
}

bool in_loop(const Loop2 &l, const V2 &p) {  // even-odd
    bool in = false;
    for (size_t i = 0, j = l.size() - 1; i < l.size(); j = i++)
        if ((l[i].y() > p.y()) != (l[j].y() > p.y()) &&
            p.x() < (l[j].x() - l[i].x()) * (p.y() - l[i].y()) / (l[j].y() - l[i].y()) + l[i].x())
            in = !in;
    return in;
}

// Cells convex and counter-clockwise, their areas adding up to the
// polygon's, and every sample point inside the polygon in exactly one cell,
// every point outside in none (points within 1e-7 of a cell's side skipped).
void expect_tiling(const Loop2 &outer, const std::vector<Loop2> &holes, const std::vector<Loop2> &cells,
                   std::mt19937 &rng, const std::string &what) {
    double area = twice_signed_area(outer), sum = 0;
    for (const Loop2 &h : holes) area += twice_signed_area(h);
    for (const Loop2 &c : cells) {
        ASSERT_GE(c.size(), 3u) << what;
        sum += twice_signed_area(c);
        for (size_t i = 0; i < c.size(); ++i) {
            const V2 &a = c[i], &b = c[(i + 1) % c.size()], &d = c[(i + 2) % c.size()];
            const V2 e1 = b - a, e2 = d - b;
            EXPECT_GT(e1.x() * e2.y() - e1.y() * e2.x(), -1e-9 * e1.norm() * e2.norm()) << what << ": a right turn";
        }
    }
    EXPECT_NEAR(sum, area, 1e-9 * std::abs(area)) << what;
    V2 lo = outer[0], hi = outer[0];
    for (const V2 &p : outer) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
    int checked = 0;
    for (int k = 0; k < 3000; ++k) {
        const V2 p(ux(rng), uy(rng));
        bool inside = in_loop(outer, p);
        for (const Loop2 &h : holes) inside = inside && !in_loop(h, p);
        int count = 0;
        bool near = false;
        for (const Loop2 &c : cells) {
            const int h = holds(c, p, 1e-7);
            near |= h == 0;
            count += h == 1;
        }
        if (near) continue;
        ++checked;
        ASSERT_EQ(count, inside ? 1 : 0) << what << ": point (" << p.x() << ", " << p.y() << ")";
    }
    EXPECT_GT(checked, 2000) << what;
}

// A star-shaped outline around the origin with `holes` small convex holes.
void random_polygon(std::mt19937 &rng, int corners, int holes, Loop2 &outer, std::vector<Loop2> &hv) {
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> angle;
    for (int i = 0; i < corners; ++i) angle.push_back(2 * M_PI * (i + 0.8 * u(rng)) / corners);
    outer.clear();
    for (double a : angle) {
        const double r = 0.7 + 0.8 * u(rng);
        outer.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    hv.clear();
    std::vector<std::pair<V2, double>> placed;
    for (int tries = 0; static_cast<int>(hv.size()) < holes && tries < 1000; ++tries) {
        const V2 c(0.9 * u(rng) - 0.45, 0.9 * u(rng) - 0.45);
        const double r = 0.05 + 0.1 * u(rng);
        bool free = in_loop(outer, c);
        for (size_t i = 0; i < outer.size() && free; ++i) {  // clear of the outline
            const V2 &a = outer[i], e = outer[(i + 1) % outer.size()] - a;
            const double s = std::clamp((c - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
            free = (a + s * e - c).norm() > r + 0.02;
        }
        for (const auto &[pc, pr] : placed) free = free && (pc - c).norm() > pr + r + 0.02;
        if (!free) continue;
        placed.emplace_back(c, r);
        const int m = 3 + static_cast<int>(u(rng) * 6);
        const double phase = u(rng);
        Loop2 h;
        for (int i = m - 1; i >= 0; --i) {  // clockwise
            const double a = 2 * M_PI * (i + phase) / m;
            h.push_back(c + r * V2(std::cos(a), std::sin(a)));
        }
        hv.push_back(h);
    }
}

}  // namespace

TEST(ReflexChords, AnLSplitsIntoTwoRectangles) {
    const auto cells = split(loop({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}));
    ASSERT_EQ(cells.size(), 2u);
    EXPECT_EQ(areas(cells), (std::vector<double>{2.0, 1.0}));
    EXPECT_EQ(cells[0], loop({{0, 0}, {2, 0}, {2, 1}, {0, 1}}));  // the chord from (1, 1) ends at (0, 1)
    EXPECT_EQ(cells[1], loop({{0, 1}, {1, 1}, {1, 2}, {0, 2}}));
}

TEST(ReflexChords, ASquareFrameSplitsIntoFourEqualPieces) {
    const Loop2 outer = loop({{0, 0}, {3, 0}, {3, 3}, {0, 3}});
    const Loop2 hole = loop({{1, 1}, {1, 2}, {2, 2}, {2, 1}});  // clockwise
    const auto cells = split(outer, {hole});
    ASSERT_EQ(cells.size(), 4u);
    for (double a : areas(cells)) EXPECT_NEAR(a, 2.0, 1e-12);
    for (const Loop2 &c : cells) EXPECT_EQ(c.size(), 4u);  // a pinwheel of trapezoids
    std::mt19937 rng(1);
    expect_tiling(outer, {hole}, cells, rng, "frame");
}

TEST(ReflexChords, AStarSplitsIntoItsPentagonAndFiveTips) {
    Loop2 star;
    for (int i = 0; i < 10; ++i) {
        const double r = i % 2 ? 0.45 : 1.0, a = M_PI / 2 + i * M_PI / 5;
        star.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    const auto cells = split(star);
    ASSERT_EQ(cells.size(), 6u);
    EXPECT_EQ(cells[0].size(), 5u);
    for (size_t i = 1; i < 6; ++i) {
        EXPECT_EQ(cells[i].size(), 3u);
        EXPECT_NEAR(twice_signed_area(cells[i]), twice_signed_area(cells[1]), 1e-12);
    }
    std::mt19937 rng(2);
    expect_tiling(star, {}, cells, rng, "star");
}

TEST(ReflexChords, APlusSplitsIntoItsCentreAndFourArms) {
    const Loop2 plus = loop({{1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {2, 2}, {2, 3}, {1, 3}, {1, 2}, {0, 2}, {0, 1}, {1, 1}});
    const auto cells = split(plus);
    ASSERT_EQ(cells.size(), 5u);
    for (double a : areas(cells)) EXPECT_NEAR(a, 1.0, 1e-12);
}

// Star-shaped outlines of 5 to 24 corners with up to three holes. Where
// chords cross there is no chord split, and convex_decomposition's ear
// clipping is checked the same way. Ear clipping finds no triangulation of
// a few polygons with several holes (no ear left after bridging); the
// planner then has the mesh's own triangles, which these polygons lack, so
// those are counted, not checked.
TEST(ReflexChords, RandomPolygonsWithHolesAreTiledByConvexCells) {
    std::mt19937 rng(20261216);
    int split_by_chords = 0, crossing = 0, ear_clipping_failed = 0;
    for (int k = 0; k < 300; ++k) {
        Loop2 outer;
        std::vector<Loop2> holes;
        random_polygon(rng, 5 + k % 20, k % 3 == 0 ? 0 : k % 4, outer, holes);
        const std::string what = "polygon " + std::to_string(k);
        const auto cells = reflex_chord_split(outer, holes, kTol);
        if (cells) {
            ++split_by_chords;
            expect_tiling(outer, holes, *cells, rng, what);
        } else {
            ++crossing;
            const auto pieces = convex_decomposition(outer, holes, kTol, {}, {});
            if (pieces.empty()) {
                EXPECT_GE(holes.size(), 2u) << what;
                ++ear_clipping_failed;
                continue;
            }
            expect_tiling(outer, holes, pieces, rng, what + " (ear clipping)");
        }
    }
    EXPECT_GT(split_by_chords, 50);
    EXPECT_GT(crossing, 50);
    EXPECT_LE(ear_clipping_failed, 10) << "of " << crossing;
    std::printf("chord splits %d, crossing chords %d, ear clipping found nothing for %d\n", split_by_chords, crossing,
                ear_clipping_failed);
}

TEST(ReflexChords, TurnedMovedAndRenumberedPolygonsGetTheSameCells) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    int compared = 0;
    for (int k = 0; k < 200; ++k) {
        Loop2 outer;
        std::vector<Loop2> holes;
        random_polygon(rng, 6 + k % 15, k % 3 == 0 ? 0 : k % 4, outer, holes);
        const double a = 2 * M_PI * u(rng);
        const Eigen::Rotation2Dd R(a);
        const V2 t(10 * u(rng) - 5, 10 * u(rng) - 5);
        auto moved = [&](const Loop2 &l) {
            Loop2 m;
            for (const V2 &p : l) m.push_back(R * p + t);
            std::rotate(m.begin(), m.begin() + static_cast<long>(rng() % m.size()), m.end());
            return m;
        };
        Loop2 outer2 = moved(outer);
        std::vector<Loop2> holes2;
        for (const Loop2 &h : holes) holes2.push_back(moved(h));
        std::reverse(holes2.begin(), holes2.end());
        const auto c1 = reflex_chord_split(outer, holes, kTol), c2 = reflex_chord_split(outer2, holes2, kTol);
        ASSERT_EQ(c1.has_value(), c2.has_value()) << "polygon " << k << ": chords cross in one pose only";
        if (!c1) continue;
        ++compared;
        ASSERT_EQ(c1->size(), c2->size()) << "polygon " << k;
        std::vector<bool> used(c2->size(), false);
        for (const Loop2 &c : *c1) {
            bool found = false;
            for (size_t j = 0; j < c2->size() && !found; ++j) {
                const Loop2 &d = (*c2)[j];
                if (used[j] || d.size() != c.size()) continue;
                for (size_t s = 0; s < d.size() && !found; ++s) {
                    bool same = true;
                    for (size_t i = 0; i < c.size() && same; ++i) same = (R * c[i] + t - d[(i + s) % d.size()]).norm() < 1e-9;
                    if (same) found = used[j] = true;
                }
            }
            EXPECT_TRUE(found) << "polygon " << k << ": a cell has no turned copy";
        }
    }
    EXPECT_GT(compared, 50);
}

// Should the chords come out inconsistent (here: a "hole" outside the
// outline, whose corners' rays meet nothing), another split gives the pieces.
TEST(ReflexChords, AnInconsistentArrangementFallsBackToAnotherSplit) {
    const Loop2 outer = loop({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
    const Loop2 far_hole = loop({{10, 10}, {10, 11}, {11, 11}, {11, 10}});
    EXPECT_FALSE(reflex_chord_split(outer, {far_hole}, kTol).has_value());
    const std::vector<V2> pts = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    const std::vector<std::array<uint32_t, 3>> tris = {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {3, 4, 5}};
    const auto pieces = convex_decomposition(outer, {far_hole}, kTol, pts, tris);
    std::mt19937 rng(3);
    expect_tiling(outer, {}, pieces, rng, "fallback");
    EXPECT_LE(pieces.size(), 3u);
}

TEST(ReflexChords, CrossingChordsLeaveAPlateWithHolesToEarClipping) {
    const Loop2 outer = loop({{0, 0}, {100, 0}, {100, 60}, {0, 60}});
    std::vector<Loop2> holes;
    for (const V2 &c : {V2(20, 15), V2(80, 15), V2(20, 45), V2(80, 45)}) {
        Loop2 h;
        for (int i = 31; i >= 0; --i) h.push_back(c + 4 * V2(std::cos(2 * M_PI * i / 32), std::sin(2 * M_PI * i / 32)));
        holes.push_back(h);
    }
    EXPECT_FALSE(reflex_chord_split(outer, holes, kTol).has_value());  // its chords' cells: 787, the largest 39
    const auto pieces = convex_decomposition(outer, holes, kTol, {}, {});
    std::mt19937 rng(4);
    expect_tiling(outer, holes, pieces, rng, "plate");
    double largest = 0;
    for (double a : areas(pieces)) largest = std::max(largest, a);
    EXPECT_GT(largest, 500.0);  // of 5800
}
