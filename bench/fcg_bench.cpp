// fcg-bench: how long fcg_plan_grasps takes on a corpus of generated solids,
// from 4 faces upward. Uses only the public C API (fcg/fcg.h) and the shape
// generators of tools/shapes, as any user program would.
//
// Every object is planned R times (--repeat) and the medians are printed. The
// search is O(F^4) in the face count F, so every run is capped by
// --max-face-sets and --time-budget; the "done" column says whether the search
// examined every face set. As a baseline the time of fcg_object_create (mesh ->
// polyhedron) is measured too.
#include <fcg/fcg.h>

#include "corpus.h"
#include "stats.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace {

using fcg::bench::Item;
using fcg::bench::corpus;
using fcg::bench::median;
using Clock = std::chrono::steady_clock;

struct Options {
    int repeat = 3;
    uint64_t max_face_sets = 20000;
    double time_budget_s = 5.0;
    double mu = 0.25;
    uint32_t threads = 0;  // fcg_plan_options.threads; 0: all cores
    bool json = false;
    bool quick = false;
    bool first = true;   // measure the time to the first verified grasp
    bool anytime = false;  // the best epsilon found after 1, 3, 10, ... face sets
    uint64_t anytime_limit = 20000;  // only objects whose complete search is at most this many sets
    bool repeat_given = false;
    std::vector<std::string> only;  // --only: these corpus objects, in corpus order
};

uint64_t choose4(uint64_t f) {
    return f < 4 ? 0 : f * (f - 1) / 2 * (f - 2) / 3 * (f - 3) / 4;
}

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Row {
    std::string name;
    std::string error;      // non-empty: the object could not be created / planned
    uint64_t faces = 0, vertices = 0, triangles = 0;
    uint64_t sets_total = 0;
    uint64_t faces_excluded = 0;   // too small for a finger inside the edge margin
    uint64_t sets_searched_total = 0;  // plan stats face_sets_total: C(F - excluded, 4)
    int runs = 0;
    int complete_runs = 0;  // runs that examined every face set
    std::string stop;       // "complete", "cap", "time", "mixed"
    double examined = 0, orientation_ok = 0, position_ok = 0, concurrent_ok = 0,
           verification_rejected = 0, grasps = 0;
    double evaluated = 0;          // face sets computed (the others: images under the object's rotations)
    uint32_t symmetry_order = 1;   // rotations the search used (first run)
    double best_quality = NAN;
    uint32_t best_type = 0;
    double create_s = NAN, t_orientation = NAN, t_position = NAN, t_quality = NAN,
           t_contacts = NAN, t_verification = NAN, t_total = NAN, t_wall = NAN;
    double sets_per_s = NAN;
    // Time to the first verified grasp: total time of the smallest run (face-set
    // cap doubled 1, 2, 4, ...) that returned a grasp, and that cap.
    std::string first_status;  // "found", "none" (no grasp within the caps), "skipped"
    double first_s = NAN;
    uint64_t first_cap = 0;
    // --anytime: capped searches against the complete one (the last entry).
    struct Anytime {
        uint64_t cap = 0;           // 0: no cap (the complete search)
        uint64_t examined = 0;
        double total_s = NAN;       // median plan time
        double top_epsilon = NAN;   // epsilon of the first grasp returned (the best by Q)
        double best_epsilon = NAN;  // largest epsilon among the grasps returned
    };
    std::vector<Anytime> anytime;
    std::string anytime_status;  // "", "done", "too-large", "none" (the complete search found no grasp)
};

bool plan_once(const fcg_object *obj, const Options &o, double margin, uint64_t cap, fcg_plan_stats *st,
               size_t *count, double *wall, fcg_grasp *best, std::string *err) {
    fcg_plan_options po;
    fcg_plan_options_init(&po, sizeof po);
    po.mu = o.mu;
    po.max_face_sets = cap;
    po.edge_margin = margin;
    po.time_budget_s = o.time_budget_s;
    po.threads = o.threads;
    fcg_plan_result *res = nullptr;
    const auto t0 = Clock::now();
    const fcg_status s = fcg_plan_grasps(&res, obj, &po);
    *wall = seconds_since(t0);
    if (s != FCG_OK || !res) {
        *err = std::string("fcg_plan_grasps: ") + fcg_status_string(s) + ": " + fcg_last_error();
        return false;
    }
    std::memset(st, 0, sizeof *st);
    st->struct_size = sizeof *st;
    fcg_plan_result_stats(st, res);
    *count = 0;
    fcg_plan_result_grasp_count(count, res);
    if (best) {
        std::memset(best, 0, sizeof *best);
        best->struct_size = sizeof *best;
        if (*count > 0) fcg_plan_result_grasp(best, res, 0);
    }
    fcg_plan_result_destroy(res);
    return true;
}

// One plan with the given cap and no time budget: the epsilons of the
// grasps returned (grasps for the best face set, fcg_plan_options' default).
bool plan_anytime(const fcg_object *obj, const Options &o, double margin, uint64_t cap, Row::Anytime *a,
                  std::string *err) {
    fcg_plan_options po;
    fcg_plan_options_init(&po, sizeof po);
    po.mu = o.mu;
    po.max_face_sets = cap;
    po.edge_margin = margin;
    po.time_budget_s = 0;
    po.threads = o.threads;
    std::vector<double> times;
    for (int k = 0; k < o.repeat; ++k) {
        fcg_plan_result *res = nullptr;
        const fcg_status s = fcg_plan_grasps(&res, obj, &po);
        if (s != FCG_OK || !res) {
            *err = std::string("fcg_plan_grasps: ") + fcg_status_string(s) + ": " + fcg_last_error();
            return false;
        }
        fcg_plan_stats st;
        std::memset(&st, 0, sizeof st);
        st.struct_size = sizeof st;
        fcg_plan_result_stats(&st, res);
        times.push_back(st.time_total_s);
        if (k == 0) {
            // Results do not depend on timing (no budget), so one run's grasps stand for all.
            a->cap = cap;
            a->examined = st.face_sets_examined;
            size_t count = 0;
            fcg_plan_result_grasp_count(&count, res);
            for (size_t i = 0; i < count; ++i) {
                fcg_grasp g;
                std::memset(&g, 0, sizeof g);
                g.struct_size = sizeof g;
                fcg_plan_result_grasp(&g, res, i);
                if (i == 0) a->top_epsilon = g.epsilon;
                if (!(a->best_epsilon >= g.epsilon)) a->best_epsilon = g.epsilon;
            }
        }
        fcg_plan_result_destroy(res);
    }
    a->total_s = median(times);
    return true;
}

Row bench_one(const Item &it, const Options &o) {
    Row r;
    r.name = it.name;
    r.vertices = it.mesh.vertices.size();
    r.triangles = it.mesh.triangles.size();
    std::vector<double> verts;
    for (const auto &p : it.mesh.vertices) verts.insert(verts.end(), p.begin(), p.end());
    std::vector<uint32_t> tris;
    for (const auto &t : it.mesh.triangles) tris.insert(tris.end(), t.begin(), t.end());

    // Baseline: mesh -> polyhedron, R times; keep the last object for planning.
    fcg_object *obj = nullptr;
    std::vector<double> create;
    for (int k = 0; k < o.repeat; ++k) {
        fcg_object_destroy(obj);
        obj = nullptr;
        const auto t0 = Clock::now();
        const fcg_status s = fcg_object_create(&obj, verts.data(), it.mesh.vertices.size(),
                                               tris.data(), it.mesh.triangles.size(), nullptr);
        create.push_back(seconds_since(t0));
        if (s != FCG_OK) {
            r.error = std::string("fcg_object_create: ") + fcg_status_string(s) + ": " +
                      fcg_last_error();
            return r;
        }
    }
    r.create_s = median(create);
    size_t faces = 0;
    fcg_object_face_count(&faces, obj);
    r.faces = faces;
    r.sets_total = choose4(faces);

    std::vector<double> ex, ev, oo, po, co, vr, gr, to, tp, tq, tc, tv, tt, tw, rate;
    int at_cap = 0;
    for (int k = 0; k < o.repeat; ++k) {
        fcg_plan_stats st;
        size_t count = 0;
        double wall = 0;
        fcg_grasp best;
        if (!plan_once(obj, o, it.edge_margin, o.max_face_sets, &st, &count, &wall, k == 0 ? &best : nullptr,
                       &r.error)) {
            fcg_object_destroy(obj);
            return r;
        }
        if (k == 0) {
            r.faces_excluded = st.faces_excluded;
            r.sets_searched_total = st.face_sets_total;
            r.symmetry_order = st.symmetry_order;
        }
        if (k == 0 && count > 0) {
            r.best_quality = best.quality;
            r.best_type = best.type;
        }
        ++r.runs;
        if (st.complete) ++r.complete_runs;
        else if (o.max_face_sets && st.face_sets_examined >= o.max_face_sets) ++at_cap;
        ex.push_back(double(st.face_sets_examined));
        ev.push_back(double(st.face_sets_evaluated));
        oo.push_back(double(st.orientation_ok));
        po.push_back(double(st.position_ok));
        co.push_back(double(st.concurrent_ok));
        vr.push_back(double(st.verification_rejected));
        gr.push_back(double(count));
        to.push_back(st.time_orientation_s);
        tp.push_back(st.time_position_s);
        tq.push_back(st.time_quality_s);
        tc.push_back(st.time_contacts_s);
        tv.push_back(st.time_verification_s);
        tt.push_back(st.time_total_s);
        tw.push_back(wall);
        rate.push_back(st.time_total_s > 0 ? st.face_sets_examined / st.time_total_s : NAN);
    }
    r.examined = median(ex);
    r.evaluated = median(ev);
    r.orientation_ok = median(oo);
    r.position_ok = median(po);
    r.concurrent_ok = median(co);
    r.verification_rejected = median(vr);
    r.grasps = median(gr);
    r.t_orientation = median(to);
    r.t_position = median(tp);
    r.t_quality = median(tq);
    r.t_contacts = median(tc);
    r.t_verification = median(tv);
    r.t_total = median(tt);
    r.t_wall = median(tw);
    r.sets_per_s = median(rate);
    if (r.complete_runs == r.runs) r.stop = "complete";
    else if (at_cap == r.runs) r.stop = "cap";
    else if (r.complete_runs == 0 && at_cap == 0) r.stop = "time";
    else r.stop = "mixed";

    // Time to the first verified grasp (one measurement, not a median).
    if (!o.first) {
        r.first_status = "skipped";
    } else if (r.grasps == 0) {
        // The capped runs above found none; smaller caps will not either.
        r.first_status = "none";
    } else {
        r.first_status = "none";
        const uint64_t limit = o.max_face_sets ? o.max_face_sets : r.sets_total;
        for (uint64_t cap = 1;; cap *= 2) {
            const uint64_t c = std::min(cap, limit);
            fcg_plan_stats st;
            size_t count = 0;
            double wall = 0;
            std::string err;
            if (!plan_once(obj, o, it.edge_margin, c, &st, &count, &wall, nullptr, &err)) break;
            if (count > 0) {
                r.first_status = "found";
                r.first_s = st.time_total_s;
                r.first_cap = c;
                break;
            }
            // Stop when the search ended for another reason than this cap.
            if (st.complete || st.face_sets_examined < c || c >= limit) break;
        }
    }

    // How close a capped search gets to the complete one: caps 1, 3, 10, 30, ...
    if (o.anytime) {
        const uint64_t total = r.sets_searched_total;
        if (total > o.anytime_limit) {
            r.anytime_status = "too-large";
        } else {
            Row::Anytime full;
            std::string err;
            if (!plan_anytime(obj, o, it.edge_margin, 0, &full, &err)) {
                r.anytime_status = "error: " + err;
            } else if (std::isnan(full.best_epsilon)) {
                r.anytime_status = "none";
            } else {
                r.anytime_status = "done";
                for (uint64_t decade = 1; decade < total && r.anytime_status == "done"; decade *= 10)
                    for (uint64_t cap : {decade, 3 * decade}) {
                        if (cap >= total) break;
                        Row::Anytime a;
                        if (!plan_anytime(obj, o, it.edge_margin, cap, &a, &err)) {
                            // Reported, not dropped: the row says what failed and has no runs.
                            r.anytime_status = "error: " + err;
                            r.anytime.clear();
                            break;
                        }
                        r.anytime.push_back(a);
                    }
                if (r.anytime_status == "done") r.anytime.push_back(full);
            }
        }
    }
    fcg_object_destroy(obj);
    return r;
}

// ---- output -----------------------------------------------------------------

std::string fmt(const char *f, double v) {
    if (std::isnan(v)) return "-";
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

std::string ms(double s) { return fmt("%.3f", s * 1e3); }

std::string type_name(uint32_t t) {
    switch (t) {
    case FCG_GRASP_CONCURRENT: return "concurrent";
    case FCG_GRASP_FLAT_PENCIL: return "flat-pencil";
    case FCG_GRASP_REGULUS: return "regulus";
    default: return "";
    }
}

std::string load_average() {
    std::ifstream f("/proc/loadavg");
    std::string a, b, c;
    if (f >> a >> b >> c) return a + " " + b + " " + c;
    return "";
}

unsigned core_count() {
    const long n = sysconf(_SC_NPROCESSORS_ONLN);
    if (n > 0) return unsigned(n);
    return std::thread::hardware_concurrency();
}

void print_anytime(const std::vector<Row> &rows, const Options &o) {
    std::printf("\nanytime (searches capped at 1, 3, 10, 30, ... face sets against the complete search;"
                " no time budget; grasps for the best face set)\n");
    std::printf("%-20s %4s %8s %9s %10s %11s %12s %10s\n", "object", "F", "cap", "examined", "total ms",
                "top eps", "best eps", "of complete");
    for (const Row &r : rows) {
        if (!r.error.empty()) continue;
        if (r.anytime_status != "done") {
            std::printf("%-20s %4llu %s\n", r.name.c_str(), (unsigned long long)r.faces,
                        r.anytime_status == "too-large"
                            ? ("skipped: " + std::to_string(r.sets_searched_total) + " face sets > --anytime-limit " +
                               std::to_string(o.anytime_limit)).c_str()
                            : r.anytime_status == "none" ? "the complete search finds no grasp"
                                                         : r.anytime_status.c_str());
            continue;
        }
        const double ref = r.anytime.back().best_epsilon;
        for (const Row::Anytime &a : r.anytime)
            std::printf("%-20s %4llu %8s %9llu %10s %11s %12s %10s\n", r.name.c_str(), (unsigned long long)r.faces,
                        a.cap ? std::to_string(a.cap).c_str() : "all", (unsigned long long)a.examined,
                        ms(a.total_s).c_str(), fmt("%.5f", a.top_epsilon).c_str(), fmt("%.5f", a.best_epsilon).c_str(),
                        ref > 0 ? fmt("%.3f", a.best_epsilon / ref).c_str() : "-");
    }
    std::printf("top eps = epsilon of the first grasp returned (the best by Q among the sets examined);"
                " best eps = the largest epsilon among the grasps returned; of complete = best eps / the"
                " complete search's best eps. Q itself is not compared: it is relative to the sets examined.\n");
}

void print_table(const std::vector<Row> &rows, const Options &o) {
    std::printf("fcg-bench  libfcg %s  cores %u  load %s\n", fcg_version_string(), core_count(),
                load_average().c_str());
    std::printf("mu %g  repeat %d (medians)  max-face-sets %llu  time-budget %g s per run  "
                "threads %u%s\n\n",
                o.mu, o.repeat, (unsigned long long)o.max_face_sets, o.time_budget_s, o.threads,
                o.threads ? "" : " (all cores)");
    std::printf("%-20s %4s %4s %11s %8s %-8s %8s %7s %6s %9s %9s %9s %9s %9s %9s %10s %10s %9s %10s\n",
                "object", "F", "excl", "C(F,4)", "examined", "stop", "orient", "valid", "grasps",
                "create", "orient", "position", "quality", "contacts", "verify", "total",
                "sets/s", "first", "first@sets");
    std::printf("%-20s %4s %4s %11s %8s %-8s %8s %7s %6s %9s %9s %9s %9s %9s %9s %10s %10s %9s %10s\n",
                "", "", "", "", "", "", "ok", "", "", "ms", "ms", "ms", "ms", "ms", "ms", "ms", "",
                "ms", "");
    for (const Row &r : rows) {
        if (!r.error.empty()) {
            std::printf("%-20s %4llu  ERROR %s\n", r.name.c_str(), (unsigned long long)r.faces,
                        r.error.c_str());
            continue;
        }
        std::string first = r.first_status == "found" ? ms(r.first_s) : r.first_status;
        std::string first_at = r.first_status == "found" ? std::to_string(r.first_cap) : "-";
        std::printf("%-20s %4llu %4llu %11llu %8.0f %-8s %8.0f %7.0f %6.0f %9s %9s %9s %9s %9s %9s "
                    "%10s %10s %9s %10s\n",
                    r.name.c_str(), (unsigned long long)r.faces,
                    (unsigned long long)r.faces_excluded, (unsigned long long)r.sets_total,
                    r.examined, r.stop.c_str(), r.orientation_ok, r.position_ok, r.grasps,
                    ms(r.create_s).c_str(), ms(r.t_orientation).c_str(),
                    ms(r.t_position).c_str(), ms(r.t_quality).c_str(),
                    ms(r.t_contacts).c_str(), ms(r.t_verification).c_str(),
                    ms(r.t_total).c_str(), fmt("%.0f", r.sets_per_s).c_str(), first.c_str(),
                    first_at.c_str());
    }
    std::printf("\nstop: complete = every face set examined; cap = stopped at --max-face-sets;"
                " time = stopped by --time-budget.\n"
                "uv-sphere-*: planned with edge_margin 0.005 (the default, 2%% of the object's size, excludes 100 of uv-sphere-500's faces and 320 of uv-sphere-1000's); geosphere-* and scanned-* with 0.001.\n"
                "excl = faces too small to hold a finger inside the edge margin (plan stats"
                " faces_excluded); the search runs over C(F - excl, 4) sets, so complete may"
                " come with examined < C(F,4).\n"
                "Stage times are as fcg_plan_stats reports them: with several worker threads"
                " they may be summed over the threads (CPU time) while total is wall time.\n"
                "orient ok / valid = face sets passing the orientation / position test"
                " (plan stats orientation_ok / position_ok).\n"
                "first = total plan time of the smallest run whose face-set cap (1, 2, 4, ...)"
                " returned a grasp, measured once; first@sets = that cap (the first grasp lies"
                " in (cap/2, cap]).\n");

    std::printf("\nscaling (face sets per second vs face count; rot = rotations of the object the search"
                " used, evaluated = face sets computed, the others being their images, us/eval = total"
                " time per set computed)\n");
    std::printf("%-20s %4s %10s %10s %12s %12s %10s %5s %10s %10s\n", "object", "F", "sets/s", "us/set",
                "valid frac", "ms/valid", "wall ms", "rot", "evaluated", "us/eval");
    std::vector<const Row *> sorted;
    for (const Row &r : rows)
        if (r.error.empty()) sorted.push_back(&r);
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const Row *a, const Row *b) { return a->faces < b->faces; });
    for (const Row *r : sorted) {
        const double us = r->examined > 0 ? r->t_total / r->examined * 1e6 : NAN;
        const double frac = r->examined > 0 ? r->position_ok / r->examined : NAN;
        const double per_valid = r->position_ok > 0 ? r->t_total / r->position_ok * 1e3 : NAN;
        const double per_eval = r->evaluated > 0 ? r->t_total / r->evaluated * 1e6 : NAN;
        std::printf("%-20s %4llu %10s %10s %12s %12s %10s %5u %10.0f %10s\n", r->name.c_str(),
                    (unsigned long long)r->faces, fmt("%.0f", r->sets_per_s).c_str(),
                    fmt("%.2f", us).c_str(), fmt("%.4f", frac).c_str(),
                    fmt("%.3f", per_valid).c_str(), ms(r->t_wall).c_str(), r->symmetry_order, r->evaluated,
                    fmt("%.2f", per_eval).c_str());
    }
    if (o.anytime) print_anytime(rows, o);
}

std::string jnum(double v) {
    if (!std::isfinite(v)) return "null";
    char b[64];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}

std::string jstr(const std::string &s) {
    std::string o = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') { o += '\\'; o += char(c); }
        else if (c < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); o += b; }
        else o += char(c);
    }
    return o + "\"";
}

void print_json(const std::vector<Row> &rows, const Options &o) {
    std::printf("{\n  \"program\": \"fcg-bench\",\n  \"libfcg_version\": %s,\n",
                jstr(fcg_version_string()).c_str());
    std::printf("  \"cores\": %u,\n  \"load_average\": %s,\n", core_count(),
                jstr(load_average()).c_str());
    std::string only = "null";  // --only's names, or null for the whole corpus
    if (!o.only.empty()) {
        only = "[";
        for (size_t i = 0; i < o.only.size(); ++i) only += (i ? ", " : "") + jstr(o.only[i]);
        only += "]";
    }
    std::printf("  \"options\": {\"mu\": %s, \"repeat\": %d, \"max_face_sets\": %llu, "
                "\"time_budget_s\": %s, \"threads\": %u, \"quick\": %s, \"only\": %s},\n",
                jnum(o.mu).c_str(), o.repeat, (unsigned long long)o.max_face_sets,
                jnum(o.time_budget_s).c_str(), o.threads, o.quick ? "true" : "false", only.c_str());
    std::printf("  \"statistic\": \"median\",\n  \"objects\": [");
    for (size_t i = 0; i < rows.size(); ++i) {
        const Row &r = rows[i];
        std::printf("%s\n    {\"name\": %s, ", i ? "," : "", jstr(r.name).c_str());
        if (!r.error.empty()) {
            std::printf("\"error\": %s}", jstr(r.error).c_str());
            continue;
        }
        std::printf("\"faces\": %llu, \"mesh_vertices\": %llu, \"mesh_triangles\": %llu, "
                    "\"faces_excluded\": %llu, \"face_sets_total\": %llu, \"face_sets_searchable\": %llu, \"runs\": %d, \"complete\": %s, \"stop\": %s,\n"
                    "     \"face_sets_examined\": %s, \"face_sets_evaluated\": %s, \"symmetry_order\": %u, \"orientation_ok\": %s, "
                    "\"position_ok\": %s, \"concurrent_ok\": %s, \"verification_rejected\": %s, "
                    "\"grasps\": %s, \"best_quality\": %s, \"best_type\": %s,\n"
                    "     \"time_create_s\": %s, \"time_orientation_s\": %s, "
                    "\"time_position_s\": %s, \"time_quality_s\": %s, \"time_contacts_s\": %s, "
                    "\"time_verification_s\": %s, \"time_total_s\": %s, \"time_wall_s\": %s, "
                    "\"face_sets_per_s\": %s,\n"
                    "     \"first_grasp\": {\"status\": %s, \"time_s\": %s, \"face_set_cap\": %s}",
                    (unsigned long long)r.faces, (unsigned long long)r.vertices,
                    (unsigned long long)r.triangles, (unsigned long long)r.faces_excluded,
                    (unsigned long long)r.sets_total, (unsigned long long)r.sets_searched_total,
                    r.runs,
                    r.complete_runs == r.runs ? "true" : "false", jstr(r.stop).c_str(),
                    jnum(r.examined).c_str(), jnum(r.evaluated).c_str(), r.symmetry_order, jnum(r.orientation_ok).c_str(),
                    jnum(r.position_ok).c_str(), jnum(r.concurrent_ok).c_str(),
                    jnum(r.verification_rejected).c_str(), jnum(r.grasps).c_str(),
                    jnum(r.best_quality).c_str(),
                    r.best_type ? jstr(type_name(r.best_type)).c_str() : "null",
                    jnum(r.create_s).c_str(), jnum(r.t_orientation).c_str(),
                    jnum(r.t_position).c_str(), jnum(r.t_quality).c_str(),
                    jnum(r.t_contacts).c_str(), jnum(r.t_verification).c_str(),
                    jnum(r.t_total).c_str(), jnum(r.t_wall).c_str(),
                    jnum(r.sets_per_s).c_str(), jstr(r.first_status).c_str(),
                    jnum(r.first_s).c_str(),
                    r.first_status == "found" ? std::to_string(r.first_cap).c_str() : "null");
        if (o.anytime) {
            std::printf(",\n     \"anytime\": {\"status\": %s, \"runs\": [", jstr(r.anytime_status).c_str());
            for (size_t k = 0; k < r.anytime.size(); ++k) {
                const Row::Anytime &a = r.anytime[k];
                std::printf("%s{\"face_set_cap\": %s, \"face_sets_examined\": %llu, \"time_total_s\": %s, "
                            "\"top_epsilon\": %s, \"best_epsilon\": %s}",
                            k ? ", " : "", a.cap ? std::to_string(a.cap).c_str() : "null",
                            (unsigned long long)a.examined, jnum(a.total_s).c_str(), jnum(a.top_epsilon).c_str(),
                            jnum(a.best_epsilon).c_str());
            }
            std::printf("]}");
        }
        std::printf("}");
    }
    std::printf("\n  ]\n}\n");
}

void usage(FILE *f) {
    std::fprintf(f,
                 "usage: fcg-bench [--repeat R] [--max-face-sets N] [--time-budget S] [--mu M]\n"
                 "                 [--threads T] [--json] [--quick] [--no-first] [--anytime [--anytime-limit N]]\n"
                 "  --repeat R         runs per object, medians reported (default 3; 1 with --quick)\n"
                 "  --max-face-sets N  cap on face sets examined per run, 0 = none (default 20000)\n"
                 "  --time-budget S    time budget per run in seconds, 0 = none (default 5)\n"
                 "  --mu M             friction coefficient (default 0.25)\n"
                 "  --threads T        fcg_plan_options.threads, 0 = all cores (default 0)\n"
                 "  --json             one JSON document instead of the table\n"
                 "  --quick            only objects up to 26 faces, 1 repeat (smoke run)\n"
                 "  --no-first         do not measure the time to the first grasp\n"
                 "  --anytime          also run searches capped at 1, 3, 10, 30, ... face sets and compare\n"
                 "                     their grasps' epsilon with the complete search's (no time budget)\n"
                 "  --anytime-limit N  ... on objects of at most N searchable face sets (default 20000)\n"
                 "  --only A,B,...     only the corpus objects of these names (an unknown name is an error)\n");
}

bool parse_args(int argc, char **argv, Options &o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&](const char *&v) {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "fcg-bench: %s needs a value\n", a.c_str());
                return false;
            }
            v = argv[++i];
            return true;
        };
        const char *v = nullptr;
        char *end = nullptr;
        if (a == "--json") o.json = true;
        else if (a == "--quick") o.quick = true;
        else if (a == "--no-first") o.first = false;
        else if (a == "--anytime") o.anytime = true;
        else if (a == "--anytime-limit") {
            if (!value(v)) return false;
            if (*v == '-') { std::fprintf(stderr, "fcg-bench: bad --anytime-limit %s\n", v); return false; }
            const unsigned long long n = std::strtoull(v, &end, 10);
            if (*end || !*v) { std::fprintf(stderr, "fcg-bench: bad --anytime-limit %s\n", v); return false; }
            o.anytime_limit = n;
        }
        else if (a == "-h" || a == "--help") { usage(stdout); std::exit(0); }
        else if (a == "--only") {
            if (!value(v)) return false;
            std::string list = v;
            for (size_t at = 0; at <= list.size();) {
                const size_t comma = std::min(list.find(',', at), list.size());
                if (comma == at) { std::fprintf(stderr, "fcg-bench: bad --only %s\n", v); return false; }
                o.only.push_back(list.substr(at, comma - at));
                at = comma + 1;
            }
        }
        else if (a == "--repeat") {
            if (!value(v)) return false;
            const long n = std::strtol(v, &end, 10);
            if (*end || n < 1 || n > 1000) { std::fprintf(stderr, "fcg-bench: bad --repeat %s\n", v); return false; }
            o.repeat = int(n);
            o.repeat_given = true;
        } else if (a == "--max-face-sets") {
            if (!value(v)) return false;
            if (*v == '-') { std::fprintf(stderr, "fcg-bench: bad --max-face-sets %s\n", v); return false; }
            const unsigned long long n = std::strtoull(v, &end, 10);
            if (*end || !*v) { std::fprintf(stderr, "fcg-bench: bad --max-face-sets %s\n", v); return false; }
            o.max_face_sets = n;
        } else if (a == "--time-budget") {
            if (!value(v)) return false;
            const double s = std::strtod(v, &end);
            if (*end || !*v || !(s >= 0) || !std::isfinite(s)) { std::fprintf(stderr, "fcg-bench: bad --time-budget %s\n", v); return false; }
            o.time_budget_s = s;
        } else if (a == "--threads") {
            if (!value(v)) return false;
            const long n = std::strtol(v, &end, 10);
            if (*end || !*v || n < 0 || n > 1024) { std::fprintf(stderr, "fcg-bench: bad --threads %s\n", v); return false; }
            o.threads = uint32_t(n);
        } else if (a == "--mu") {
            if (!value(v)) return false;
            const double m = std::strtod(v, &end);
            if (*end || !*v || !(m >= 0) || !std::isfinite(m)) { std::fprintf(stderr, "fcg-bench: bad --mu %s\n", v); return false; }
            o.mu = m;
        } else {
            std::fprintf(stderr, "fcg-bench: unknown argument %s\n", a.c_str());
            usage(stderr);
            return false;
        }
    }
    if (o.quick && !o.repeat_given) o.repeat = 1;
    return true;
}

}  // namespace

int main(int argc, char **argv) {
    Options o;
    if (!parse_args(argc, argv, o)) return 2;
    std::vector<Item> items = corpus(o.quick);
    if (!o.only.empty()) {
        for (const std::string &name : o.only)
            if (std::none_of(items.begin(), items.end(), [&](const Item &it) { return it.name == name; })) {
                std::fprintf(stderr, "fcg-bench: --only: no object %s in the%s corpus\n", name.c_str(),
                             o.quick ? " quick" : "");
                return 2;
            }
        items.erase(std::remove_if(items.begin(), items.end(),
                                   [&](const Item &it) {
                                       return std::find(o.only.begin(), o.only.end(), it.name) == o.only.end();
                                   }),
                    items.end());
    }
    std::vector<Row> rows;
    bool failed = false;
    for (const Item &it : items) {
        if (!o.json) std::fprintf(stderr, "fcg-bench: %s ...\n", it.name.c_str());
        rows.push_back(bench_one(it, o));
        failed |= !rows.back().error.empty();
    }
    if (o.json) print_json(rows, o);
    else print_table(rows, o);
    return failed ? 1 : 0;
}
