// IndexLoop against std::vector<int> as the reference: the same operations
// on both, inline and on the heap, through copies and moves.
#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

#include "geometry/index_loop.h"

using fcg::geometry::IndexLoop;

namespace {

void expect_same(const IndexLoop &a, const std::vector<int> &b) {
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.empty(), b.empty());
    for (size_t i = 0; i < b.size(); ++i) EXPECT_EQ(a[i], b[i]) << "at " << i;
    EXPECT_EQ(std::vector<int>(a.begin(), a.end()), b);
    if (!b.empty()) {
        EXPECT_EQ(a.front(), b.front());
        EXPECT_EQ(a.back(), b.back());
    }
}

}  // namespace

TEST(IndexLoop, MatchesVectorThroughRandomOperations) {
    std::mt19937 rng(7);
    for (int round = 0; round < 200; ++round) {
        IndexLoop a;
        std::vector<int> b;
        for (int step = 0; step < 60; ++step) {
            const int op = static_cast<int>(rng() % 10);
            if (op < 6) {
                const int v = static_cast<int>(rng() % 1000) - 500;
                a.push_back(v);
                b.push_back(v);
            } else if (op == 6 && !b.empty()) {
                a.pop_back();
                b.pop_back();
            } else if (op == 7) {
                const size_t n = rng() % 30;
                a.resize(n);
                b.resize(n);
            } else if (op == 8) {
                IndexLoop c(a);  // copy, then move back through a temporary
                a = IndexLoop();
                a = std::move(c);
                EXPECT_TRUE(c.empty());
            } else {
                a.reserve(rng() % 40);
            }
            expect_same(a, b);
        }
    }
}

TEST(IndexLoop, CopiesAndMovesInlineAndHeapLoops) {
    for (size_t n : {size_t{0}, size_t{3}, size_t{IndexLoop::kInline}, size_t{IndexLoop::kInline + 1}, size_t{100}}) {
        std::vector<int> ref;
        for (size_t i = 0; i < n; ++i) ref.push_back(static_cast<int>(7 * i + 1));
        const IndexLoop a(ref);
        expect_same(a, ref);
        IndexLoop copy = a;
        EXPECT_TRUE(copy == a);
        copy.push_back(5);  // the copy owns its storage
        expect_same(a, ref);
        EXPECT_TRUE(copy != a);
        IndexLoop moved(std::move(copy));
        EXPECT_TRUE(copy.empty());
        EXPECT_EQ(moved.size(), n + 1);
        IndexLoop assigned{1, 2};
        assigned = a;
        expect_same(assigned, ref);
        assigned = std::move(moved);
        EXPECT_EQ(assigned.size(), n + 1);
        IndexLoop &alias = assigned;  // (an alias: compilers warn about x = x)
        assigned = alias;             // self-assignment keeps the contents
        EXPECT_EQ(assigned.size(), n + 1);
        assigned = std::move(alias);  // and so does self-move-assignment
        EXPECT_EQ(assigned.size(), n + 1);
    }
}

TEST(IndexLoop, EqualityLooksAtContentsOnly) {
    IndexLoop a{4, 5, 6}, b;
    for (int i = 0; i < 20; ++i) b.push_back(i);  // b goes to the heap
    b.resize(0);
    b.push_back(4);
    b.push_back(5);
    b.push_back(6);
    EXPECT_TRUE(a == b);
    b.pop_back();
    EXPECT_TRUE(a != b);
}
