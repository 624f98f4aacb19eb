// Thread safety of the C API, shown by use: many threads plan on many objects
// at once, sharing objects (an fcg_object is immutable, so concurrent reads
// are allowed) and creating their own, loading from memory through assimp,
// and provoking errors whose text must stay per thread. Every answer must be
// bit-identical to the single-threaded one computed first. Built normally
// (threads.concurrent_plan) and under ThreadSanitizer (threads.tsan), where
// any data race aborts the run. Exit 0 when all is well.
//   concurrent_plan [THREADS [ROUNDS]]
#include <fcg/fcg.h>

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "shapes.h"

namespace {

namespace sh = fcg::shapes;

struct Job {
    const char *name;
    sh::Mesh mesh;
    double mu;
    uint32_t threads;  // fcg_plan_options.threads: 1, or 2 (the library's own workers too)
};

fcg_object *create(const sh::Mesh &m) {
    std::vector<double> v;
    std::vector<uint32_t> t;
    for (const auto &p : m.vertices) v.insert(v.end(), p.begin(), p.end());
    for (const auto &tri : m.triangles) t.insert(t.end(), tri.begin(), tri.end());
    fcg_object *obj = nullptr;
    if (fcg_object_create(&obj, v.data(), m.vertices.size(), t.data(), m.triangles.size(), nullptr) != FCG_OK)
        return nullptr;
    return obj;
}

std::string obj_text(const sh::Mesh &m) {
    std::string s;
    char line[128];
    for (const auto &p : m.vertices) {
        std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
        s += line;
    }
    for (const auto &t : m.triangles) {
        std::snprintf(line, sizeof line, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
        s += line;
    }
    return s;
}

void put_bits(std::string &s, const double *v, size_t n) {
    char buf[24];
    for (size_t i = 0; i < n; ++i) {
        uint64_t b;
        std::memcpy(&b, &v[i], sizeof b);
        std::snprintf(buf, sizeof buf, " %016" PRIx64, b);
        s += buf;
    }
}

// Everything a plan returns except the stage times, as text (doubles as bits).
std::string plan_fingerprint(const fcg_object *obj, const Job &job) {
    fcg_plan_options o;
    fcg_plan_options_init(&o, sizeof o);
    o.mu = job.mu;
    o.threads = job.threads;
    fcg_plan_result *r = nullptr;
    if (fcg_plan_grasps(&r, obj, &o) != FCG_OK) return std::string("plan failed: ") + fcg_last_error();
    std::string s;
    size_t n = 0;
    fcg_plan_result_grasp_count(&n, r);
    s += "grasps " + std::to_string(n) + " reason " + fcg_plan_result_reason(r) + "\n";
    for (size_t i = 0; i < n; ++i) {
        fcg_grasp g;
        std::memset(&g, 0, sizeof g);
        g.struct_size = sizeof g;
        fcg_plan_result_grasp(&g, r, i);
        s += "type " + std::to_string(g.type) + " fc " + std::to_string(g.force_closure) + " faces";
        for (uint32_t f : g.faces) s += " " + std::to_string(f);
        put_bits(s, &g.points[0][0], 12);
        put_bits(s, &g.normals[0][0], 12);
        put_bits(s, &g.force_directions[0][0], 12);
        put_bits(s, g.cone_half_angles, 4);
        put_bits(s, &g.quality, 1);
        put_bits(s, &g.q1, 1);
        put_bits(s, &g.q2, 1);
        put_bits(s, &g.q3, 1);
        put_bits(s, &g.epsilon, 1);
        put_bits(s, &g.regulus_offset, 1);
        s += "\n";
    }
    fcg_plan_stats st;
    std::memset(&st, 0, sizeof st);
    st.struct_size = sizeof st;
    fcg_plan_result_stats(&st, r);
    const uint64_t counts[] = {st.complete, st.face_sets_total, st.face_sets_examined, st.orientation_ok,
                               st.position_ok, st.concurrent_ok, st.verification_rejected, st.faces_excluded};
    for (uint64_t c : counts) s += " " + std::to_string(c);
    put_bits(s, &st.edge_margin, 1);
    put_bits(s, &st.torque_scale, 1);
    put_bits(s, st.center_of_mass, 3);
    fcg_plan_result_destroy(r);
    return s;
}

}  // namespace

int main(int argc, char **argv) {
    const int nthreads = argc > 1 ? std::atoi(argv[1]) : 8;
    const int rounds = argc > 2 ? std::atoi(argv[2]) : 2;
    std::vector<Job> jobs = {
        {"tetrahedron 1", sh::tetrahedron(1.0), 0.3, 1},
        {"tetrahedron 2.5 moved", sh::transformed(sh::tetrahedron(2.5), 1.0, {1, -2, 0.5}), 0.6, 2},
        {"cube 1", sh::cube(1.0), 0.25, 1},
        {"cube 3", sh::cube(3.0), 0.5, 2},
        {"box 3x2x1", sh::box({3, 2, 1}, {0, 0, 0}), 0.3, 1},
        {"box 1x2x4", sh::box({1, 2, 4}, {5, 5, 5}), 0.4, 1},
        {"octahedron 1", sh::octahedron(1.0), 0.5, 1},
        {"octahedron 2", sh::octahedron(2.0), 0.3, 2},
    };
    // Single-threaded reference, and the shared objects.
    std::vector<fcg_object *> shared;
    std::vector<std::string> reference, reference_loaded;
    for (const auto &j : jobs) {
        // Via assimp the vertices pass through single precision, and these
        // shapes' coordinates are not all exact in it: such objects have a
        // reference of their own, planned on an object loaded the same way.
        const std::string text = obj_text(j.mesh);
        fcg_object *loaded = nullptr;
        if (fcg_object_load_memory(&loaded, text.data(), text.size(), "obj", nullptr) != FCG_OK) {
            std::fprintf(stderr, "concurrent_plan: cannot load %s: %s\n", j.name, fcg_last_error());
            return 1;
        }
        reference_loaded.push_back(plan_fingerprint(loaded, j));
        fcg_object_destroy(loaded);
        shared.push_back(create(j.mesh));
        if (!shared.back()) {
            std::fprintf(stderr, "concurrent_plan: cannot create %s: %s\n", j.name, fcg_last_error());
            return 1;
        }
        reference.push_back(plan_fingerprint(shared.back(), j));
        if (reference.back().rfind("grasps 0", 0) == 0 || reference_loaded.back().rfind("grasps 0", 0) == 0) {
            std::fprintf(stderr, "concurrent_plan: no grasp on %s\n", j.name);
            return 1;
        }
    }

    std::vector<std::string> failures(nthreads);
    std::vector<int> checked(nthreads, 0);
    std::vector<std::thread> pool;
    for (int t = 0; t < nthreads; ++t)
        pool.emplace_back([&, t] {
            auto fail = [&](const std::string &what) {
                if (failures[t].empty()) failures[t] = what;
            };
            for (int round = 0; round < rounds; ++round)
                for (size_t k = 0; k < jobs.size(); ++k) {
                    const size_t i = (k + t) % jobs.size();  // threads start on different jobs
                    const Job &j = jobs[i];
                    // Alternate: the shared object, an own copy from arrays, an own copy via assimp.
                    fcg_object *own = nullptr;
                    const fcg_object *obj = shared[i];
                    const int how = (t + round + static_cast<int>(k)) % 3;
                    if (how == 1) {
                        own = create(j.mesh);
                    } else if (how == 2) {
                        const std::string text = obj_text(j.mesh);
                        if (fcg_object_load_memory(&own, text.data(), text.size(), "obj", nullptr) != FCG_OK)
                            fail(std::string("load_memory ") + j.name + ": " + fcg_last_error());
                    }
                    if (how != 0) {
                        if (!own) {
                            fail(std::string("no object for ") + j.name);
                            continue;
                        }
                        obj = own;
                    }
                    const std::string &want = how == 2 ? reference_loaded[i] : reference[i];
                    if (plan_fingerprint(obj, j) != want)
                        fail(std::string("different answer on ") + j.name + " (thread " + std::to_string(t) +
                             (how == 2 ? ", loaded via assimp)" : ")"));
                    // An error on this thread, with its own text.
                    double n3[3];
                    const size_t bad = 1000 + static_cast<size_t>(t);
                    if (fcg_object_face_normal(n3, obj, bad) != FCG_E_OUT_OF_RANGE ||
                        std::string(fcg_last_error()).find("face " + std::to_string(bad)) == std::string::npos ||
                        std::string(fcg_object_last_error(obj)).find("face " + std::to_string(bad)) == std::string::npos)
                        fail("error text not per thread: " + std::string(fcg_last_error()));
                    fcg_object_destroy(own);
                    ++checked[t];
                }
        });
    for (auto &th : pool) th.join();

    int bad = 0, total = 0;
    for (int t = 0; t < nthreads; ++t) {
        total += checked[t];
        if (!failures[t].empty()) {
            std::fprintf(stderr, "concurrent_plan: thread %d: %s\n", t, failures[t].c_str());
            ++bad;
        }
    }
    for (fcg_object *o : shared) fcg_object_destroy(o);
    std::printf("concurrent_plan: %d threads x %d rounds x %zu objects: %d plans, %s\n", nthreads, rounds,
                jobs.size(), total, bad ? "DIFFERENCES" : "all identical to the single-threaded answers");
    return bad ? 1 : 0;
}
