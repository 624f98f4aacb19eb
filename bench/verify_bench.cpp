// fcg-verify-bench: what the wrench-space test costs per grasp, and what its
// nearest-facet search (libfcg/verify/origin_depth) saves against building
// qhull's whole 6-D hull, on the grasps fcg_plan_grasps returns for the
// benchmark corpus, at several friction-cone edge counts.
//
// Grasps come from the public C API; the timings call the verification layer
// directly, since the full-hull path is what the search replaces and no public
// call runs it alone. Every time is the minimum of --repeat calls (the VM's
// noise only adds), and the medians over an object's grasps are printed.
#include <fcg/fcg.h>

#include "corpus.h"
#include "stats.h"
#include "verify/hull_margin.h"
#include "verify/origin_depth.h"
#include "verify/wrench_check.h"
#include "verify/wrenches.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
namespace verify = fcg::verify;
using fcg::bench::median;

struct Grasps {
    std::vector<std::vector<verify::Contact>> contacts;
    verify::WrenchOptions options;  // mu, centre and torque scale of the plan
};

// The grasps of a capped plan: the best 3 face sets' grasps of the first
// 2,000 sets (or all, if fewer).
Grasps plan(const fcg::bench::Item &it, double mu) {
    Grasps out;
    std::vector<double> verts;
    for (const auto &p : it.mesh.vertices) verts.insert(verts.end(), p.begin(), p.end());
    std::vector<uint32_t> tris;
    for (const auto &t : it.mesh.triangles) tris.insert(tris.end(), t.begin(), t.end());
    fcg_object *obj = nullptr;
    if (fcg_object_create(&obj, verts.data(), it.mesh.vertices.size(), tris.data(), it.mesh.triangles.size(),
                          nullptr) != FCG_OK)
        return out;
    fcg_plan_options po;
    fcg_plan_options_init(&po, sizeof po);
    po.mu = mu;
    po.max_face_sets = 2000;
    po.max_face_sets_returned = 3;
    if (it.edge_margin >= 0) po.edge_margin = it.edge_margin;
    fcg_plan_result *res = nullptr;
    if (fcg_plan_grasps(&res, obj, &po) == FCG_OK) {
        fcg_plan_stats st;
        std::memset(&st, 0, sizeof st);
        st.struct_size = sizeof st;
        fcg_plan_result_stats(&st, res);
        out.options.mu = mu;
        out.options.torque_scale = st.torque_scale;
        out.options.center = Eigen::Vector3d(st.center_of_mass[0], st.center_of_mass[1], st.center_of_mass[2]);
        size_t n = 0;
        fcg_plan_result_grasp_count(&n, res);
        for (size_t k = 0; k < n; ++k) {
            fcg_grasp g;
            std::memset(&g, 0, sizeof g);
            g.struct_size = sizeof g;
            fcg_plan_result_grasp(&g, res, k);
            std::vector<verify::Contact> c;
            for (int i = 0; i < 4; ++i)
                c.push_back({Eigen::Vector3d(g.points[i][0], g.points[i][1], g.points[i][2]),
                             Eigen::Vector3d(g.normals[i][0], g.normals[i][1], g.normals[i][2])});
            out.contacts.push_back(c);
        }
    }
    fcg_plan_result_destroy(res);
    fcg_object_destroy(obj);
    return out;
}

template <class F>
double min_time(int repeat, F &&f) {
    double best = INFINITY;
    for (int r = 0; r < repeat; ++r) {
        const auto t0 = Clock::now();
        f();
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    return best;
}

void usage(std::FILE *to) {
    std::fprintf(to,
                 "usage: fcg-verify-bench [--repeat R] [--quick] [--mu M]\n"
                 "  --repeat R  calls per grasp and path, the minimum is kept (default 5)\n"
                 "  --quick     only objects up to 26 faces, edge counts 4 and 8\n"
                 "  --mu M      friction coefficient of the plans and the test (default 0.25)\n");
}

}  // namespace

int main(int argc, char **argv) {
    int repeat = 5;
    bool quick = false;
    double mu = 0.25;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) {
            repeat = std::atoi(argv[++i]);
        } else if (!std::strcmp(argv[i], "--quick")) {
            quick = true;
        } else if (!std::strcmp(argv[i], "--mu") && i + 1 < argc) {
            mu = std::strtod(argv[++i], nullptr);
        } else if (!std::strcmp(argv[i], "--help")) {
            usage(stdout);
            return 0;
        } else {
            usage(stderr);
            return 2;
        }
    }
    if (repeat < 1 || !(mu > 0) || !std::isfinite(mu)) {
        usage(stderr);
        return 2;
    }
    std::vector<int> edge_counts = {4, 8, 12, 16};
    if (quick) edge_counts = {4, 8};

    std::printf("fcg-verify-bench  libfcg %s  mu %g  min of %d calls per grasp\n\n", fcg_version_string(), mu,
                repeat);
    std::printf("%-20s %5s %6s %8s %9s %10s %9s %10s %9s %10s\n", "object", "edges", "grasps", "answered",
                "nearest", "full hull", "speedup", "check", "facets", "max |diff|");
    std::printf("%-20s %5s %6s %8s %9s %10s %9s %10s %9s %10s\n", "", "", "", "", "us", "us", "", "us",
                "partial/all", "");
    for (const fcg::bench::Item &it : fcg::bench::corpus(quick)) {
        const Grasps gs = plan(it, mu);
        if (gs.contacts.empty()) {
            std::printf("%-20s  no grasps\n", it.name.c_str());
            continue;
        }
        for (const int edges : edge_counts) {
            verify::WrenchOptions o = gs.options;
            o.cone_edges = edges;
            std::vector<double> t_near, t_full, t_check, facet_ratio;
            int answered = 0;
            double max_diff = 0;
            for (const auto &c : gs.contacts) {
                const Eigen::MatrixXd w = verify::contact_wrenches(c, o);
                std::optional<verify::OriginDepth> d;
                verify::HullMargin h;
                t_near.push_back(min_time(repeat, [&] { d = verify::certified_origin_depth(w, 2e-9); }));
                t_full.push_back(min_time(repeat, [&] { h = verify::origin_margin(w, o.tolerance); }));
                t_check.push_back(min_time(repeat, [&] { verify::check_wrench_space(c, o); }));
                if (d) {
                    ++answered;
                    max_diff = std::max(max_diff, std::abs(d->depth - h.margin));
                    facet_ratio.push_back(double(d->facets) / std::max(1, h.facets));
                }
            }
            std::printf("%-20s %5d %6zu %8d %9.1f %10.1f %8.1fx %10.1f %9.2f %10.1e\n", it.name.c_str(), edges,
                        gs.contacts.size(), answered, 1e6 * median(t_near), 1e6 * median(t_full),
                        median(t_full) / median(t_near), 1e6 * median(t_check), median(facet_ratio), max_diff);
        }
    }
    std::printf(
        "\nanswered = grasps the nearest-facet search certified (the others go to qhull: origin near\n"
        "the boundary or outside, e.g. a 4-edge cone losing closure). nearest / full hull / check =\n"
        "median over the grasps of the nearest-facet search, qhull's whole hull (origin_margin), and\n"
        "the wrench test the library runs (check_wrench_space: the search, then qhull only if it\n"
        "declines). facets = the search's partial hull over qhull's (median); max |diff| = the largest\n"
        "difference between the two epsilons.\n");
    return 0;
}
