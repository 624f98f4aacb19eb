// Planning through the C API: options, result accessors, statistics.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "test_support.h"

namespace {

TEST(Plan, CubeThroughTheCApi) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::cube(2));
    ASSERT_NE(obj, nullptr);
    fcg_plan_options o;
    ASSERT_EQ(fcg_plan_options_init(&o, sizeof o), FCG_OK);
    fcg_plan_result *r = nullptr;
    EXPECT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_E_INVALID_ARGUMENT);  // mu has no default
    EXPECT_CONTAINS(fcg_last_error(), "mu is not set");
    EXPECT_EQ(r, nullptr);
    o.mu = 0.25;
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_OK) << fcg_last_error();
    size_t n = 0;
    ASSERT_EQ(fcg_plan_result_grasp_count(&n, r), FCG_OK);
    EXPECT_EQ(n, 3u);  // concurrent, flat-pencil and regulus on the best set
    EXPECT_STREQ(fcg_plan_result_reason(r), "");
    fcg_plan_stats s{};
    s.struct_size = sizeof s;
    ASSERT_EQ(fcg_plan_result_stats(&s, r), FCG_OK);
    EXPECT_EQ(s.complete, 1u);
    EXPECT_EQ(s.face_sets_total, 15u);
    EXPECT_EQ(s.orientation_ok, 15u);
    EXPECT_NEAR(s.torque_scale, std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(s.edge_margin, 0.02 * 2 * std::sqrt(3.0), 1e-12);
    for (size_t i = 0; i < n; ++i) {
        fcg_grasp g{};
        g.struct_size = sizeof g;
        ASSERT_EQ(fcg_plan_result_grasp(&g, r, i), FCG_OK);
        EXPECT_EQ(g.force_closure, 1u);
        EXPECT_GT(g.epsilon, 0);
        EXPECT_GE(g.quality, 0);
        EXPECT_LE(g.quality, 1);
        // Re-score the returned contacts through the public scoring entry point.
        fcg_score_options so;
        fcg_score_options_init(&so, sizeof so);
        so.mu = 0.25;
        fcg_contact_score cs{};
        cs.struct_size = sizeof cs;
        ASSERT_EQ(fcg_score_contacts_on_object(&cs, nullptr, obj, &g.points[0][0], &so), FCG_OK);
        EXPECT_EQ(cs.force_closure, 1u);
        EXPECT_NEAR(cs.epsilon, g.epsilon, 1e-9);
    }
    fcg_grasp g{};
    g.struct_size = sizeof g;
    EXPECT_EQ(fcg_plan_result_grasp(&g, r, n), FCG_E_OUT_OF_RANGE);
    EXPECT_CONTAINS(fcg_plan_result_last_error(r), "does not exist");
    fcg_plan_result_destroy(r);
    fcg_plan_result_destroy(nullptr);

    o.mu = 0;
    ASSERT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_OK);
    fcg_plan_result_grasp_count(&n, r);
    EXPECT_EQ(n, 0u);
    EXPECT_STREQ(fcg_plan_result_reason(r), "no face set passed orientation");
    fcg_plan_result_destroy(r);
    o.mu = -1;
    EXPECT_EQ(fcg_plan_grasps(&r, obj, &o), FCG_E_INVALID_ARGUMENT);
    fcg_object_destroy(obj);
}

// In this (forked, single-threaded) process, let at most `extra` more threads
// start: RLIMIT_NPROC counts the tasks of the real user, and binds root
// only once it is some other user, so root first becomes an unused uid;
// another user's own processes count as well, so it may start none. Returns
// how many threads could then start (probed), or -1 (`why` says why).
int cap_threads(rlim_t extra, std::string &why) {
    rlimit limit{1, 1};
    if (geteuid() == 0) {
        const uid_t uid = 2000000000u + static_cast<uid_t>(getpid()) % 1000000u;
        if (setgid(uid) != 0 || setuid(uid) != 0) {
            why = std::string("cannot become an unprivileged user: ") + std::strerror(errno);
            return -1;
        }
        limit = {1 + extra, 1 + extra};
    }
    if (setrlimit(RLIMIT_NPROC, &limit) != 0) {
        why = std::string("setrlimit(RLIMIT_NPROC): ") + std::strerror(errno);
        return -1;
    }
    std::atomic<bool> go{false};
    std::vector<std::thread> probe;
    try {
        for (int i = 0; i < 1000; ++i)
            probe.emplace_back([&] {
                while (!go) std::this_thread::yield();
            });
    } catch (const std::system_error &) {
    }
    go = true;
    for (auto &t : probe) t.join();
    return static_cast<int>(probe.size());
}

struct PlanOutcome {
    fcg_status status = FCG_OK;
    uint64_t counts[7] = {};  // complete, examined, evaluated, orientation_ok, position_ok, concurrent_ok, rejected
    std::vector<fcg_grasp> grasps;
};

PlanOutcome plan(const fcg_object *obj, uint32_t threads) {
    fcg_plan_options o;
    fcg_plan_options_init(&o, sizeof o);
    o.mu = 0.5;
    o.threads = threads;
    o.use_symmetry = 0;
    o.max_face_sets = 2048;  // 32 search workers
    PlanOutcome out;
    fcg_plan_result *r = nullptr;
    out.status = fcg_plan_grasps(&r, obj, &o);
    if (out.status != FCG_OK) return out;
    fcg_plan_stats s{};
    s.struct_size = sizeof s;
    fcg_plan_result_stats(&s, r);
    const uint64_t c[7] = {s.complete, s.face_sets_examined, s.face_sets_evaluated, s.orientation_ok,
                           s.position_ok, s.concurrent_ok, s.verification_rejected};
    std::memcpy(out.counts, c, sizeof c);
    out.grasps = fcg::test::grasps_of(r);
    fcg_plan_result_destroy(r);
    return out;
}

// Far more threads asked for than can start: the search and the
// verifications run on those that do and on the calling thread, and the
// result is the one-thread result (neither std::terminate nor an error).
TEST(Plan, ThreadsThatCannotStartLeaveTheResultUnchanged) {
    fcg_object *obj = fcg::test::from_mesh(fcg::shapes::prism(fcg::shapes::regular_polygon(40), 0, 1));
    ASSERT_NE(obj, nullptr) << fcg_last_error();
    const PlanOutcome want = plan(obj, 1);
    ASSERT_EQ(want.status, FCG_OK) << fcg_last_error();
    ASSERT_FALSE(want.grasps.empty());

    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {  // the child reports through the pipe and leaves by _exit
        close(fds[0]);
        std::string why;
        const int started = cap_threads(4, why);
        std::string report = std::to_string(started) + " " + why + "\n";
        if (started >= 0) {
            const PlanOutcome got = plan(obj, 100000);
            report += std::to_string(got.status) + " " + fcg_last_error() + "\n";
            report.append(reinterpret_cast<const char *>(got.counts), sizeof got.counts);
            report.append(reinterpret_cast<const char *>(got.grasps.data()), got.grasps.size() * sizeof(fcg_grasp));
        }
        const bool written = write(fds[1], report.data(), report.size()) == static_cast<ssize_t>(report.size());
        _exit(written ? 0 : 1);
    }
    close(fds[1]);
    std::string report;
    char buf[4096];
    for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) report.append(buf, static_cast<size_t>(n));
    close(fds[0]);
    int wstatus = 0;
    ASSERT_EQ(waitpid(pid, &wstatus, 0), pid);
    fcg_object_destroy(obj);
    ASSERT_TRUE(WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0)
        << "the child died (signal " << (WIFSIGNALED(wstatus) ? WTERMSIG(wstatus) : 0) << ")";

    const size_t line1 = report.find('\n');
    ASSERT_NE(line1, std::string::npos);
    const int started = std::stoi(report.substr(0, line1));
    ASSERT_GE(started, 0) << report.substr(0, line1);
    EXPECT_LE(started, 4) << "the thread cap did not bind";
    const size_t line2 = report.find('\n', line1 + 1);
    ASSERT_NE(line2, std::string::npos);
    const std::string status_line = report.substr(line1 + 1, line2 - line1 - 1);
    ASSERT_EQ(std::stoi(status_line), FCG_OK) << status_line;
    const std::string data = report.substr(line2 + 1);
    ASSERT_GE(data.size(), sizeof want.counts);
    EXPECT_EQ(std::memcmp(data.data(), want.counts, sizeof want.counts), 0) << "the statistics differ";
    ASSERT_EQ((data.size() - sizeof want.counts) % sizeof(fcg_grasp), 0u);
    std::vector<fcg_grasp> got((data.size() - sizeof want.counts) / sizeof(fcg_grasp));
    std::memcpy(got.data(), data.data() + sizeof want.counts, got.size() * sizeof(fcg_grasp));
    fcg::test::expect_same_grasps(got, want.grasps);
}

}  // namespace
