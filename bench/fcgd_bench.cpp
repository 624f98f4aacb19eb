// fcgd-bench: what going through fcgd costs. Round-trip latency (median, 99th
// percentile) for a cached 26-face object (the rhombicuboctahedron, by path)
// and throughput with 1, 2 and 4 clients, against a baseline in the same run:
// the same request done by fcg_plan_grasps in this process (1, 2, 4 threads
// on one shared object). Not a CTest test: it prints figures.
//
// LCM traffic only inside a network namespace made for the run:
//   sh tools/in_netns.sh build/bench/fcgd-bench --fcgd build/daemon/fcgd
// The bench refuses to start when it sees a network interface other than lo.
#include <fcg/fcg.h>
#include <lcm/lcm.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "fcgmsg_daemon_status_t.h"
#include "fcgmsg_grasp_request_t.h"
#include "fcgmsg_grasp_response_t.h"
#include "grasp_response_decode.h"
#include "shapes.h"

extern char **environ;

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
    std::string fcgd, url = "udpm://239.255.76.67:7667?ttl=0";
    int latency_requests = 30, throughput_requests = 24, workers = 2;
    uint64_t max_face_sets = 200;
    double mu = 0.25;
};

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Summary {
    double median_ms, p99_ms;
};

Summary summarize(std::vector<double> s) {
    std::sort(s.begin(), s.end());
    const auto at = [&](double q) { return s[std::min(s.size() - 1, static_cast<size_t>(std::ceil(q * s.size())) - 1)]; };
    return {1e3 * at(0.5), 1e3 * at(0.99)};
}

bool only_loopback() {
    std::ifstream f("/proc/net/dev");
    std::string line;
    int n = 0;
    while (std::getline(f, line))
        if (++n > 2 && line.substr(0, line.find(':')).find_first_not_of(' ') != std::string::npos) {
            std::string name = line.substr(0, line.find(':'));
            name.erase(0, name.find_first_not_of(' '));
            if (name != "lo") return false;
        }
    return true;
}

// ---- baseline: the C API in this process -----------------------------------

fcg_plan_options plan_options(const Options &o) {
    fcg_plan_options p;
    fcg_plan_options_init(&p, sizeof p);
    p.mu = o.mu;
    p.threads = 1;  // as fcgd's workers plan
    p.max_face_sets = o.max_face_sets;
    return p;
}

double plan_once(const fcg_object *obj, const fcg_plan_options &p) {
    const auto t0 = Clock::now();
    fcg_plan_result *r = nullptr;
    if (fcg_plan_grasps(&r, obj, &p) != FCG_OK) {
        std::fprintf(stderr, "fcgd-bench: %s\n", fcg_last_error());
        std::exit(1);
    }
    fcg_plan_result_destroy(r);
    return seconds_since(t0);
}

// ---- through fcgd -----------------------------------------------------------

struct Client {
    lcm_t *lcm = nullptr;
    lcm_subscription_t *sub = nullptr;
    std::string reply, client_id;
    int64_t waiting = -1;
    int32_t status = -1;
    // Replies decoded with every length checked; one that does not decode is
    // said and ignored (the retry below asks again).
    static void on(const lcm_recv_buf_t *rbuf, const char *channel, void *u) {
        auto *c = static_cast<Client *>(u);
        fcgmsg::GraspResponse m;
        const fcgmsg::GraspResponseDecode d = fcgmsg::decode_grasp_response(rbuf->data, rbuf->data_size, &m);
        if (!d.ok) {
            std::fprintf(stderr, "fcgd-bench: ignored a message on %s: %s\n", channel, d.error.c_str());
            return;
        }
        if (m.request_id == c->waiting && c->client_id == m.client_id) {
            c->status = m.status;
            c->waiting = -1;
        }
    }
    Client(const Options &o, const std::string &name) : client_id(name) {
        lcm = lcm_create(o.url.c_str());
        reply = "BENCH_R_" + name;
        sub = lcm_subscribe(lcm, reply.c_str(), &Client::on, this);
    }
    ~Client() {
        lcm_unsubscribe(lcm, sub);
        lcm_destroy(lcm);
    }
    // One request, answered: its round-trip time.
    double ask(int64_t id, const std::string &path, const Options &o, const std::string &suffix) {
        fcgmsg_grasp_request_t q{};
        q.request_id = id;
        q.client_id = const_cast<char *>(client_id.c_str());
        q.reply_channel = const_cast<char *>(reply.c_str());
        q.mesh_path = const_cast<char *>(path.c_str());
        q.mu = o.mu;
        q.edge_margin = -1;
        q.max_face_sets = static_cast<int64_t>(o.max_face_sets);
        const std::string channel = "FCG_GRASP_REQUEST" + suffix;
        const auto t0 = Clock::now();
        waiting = id;
        fcgmsg_grasp_request_t_publish(lcm, channel.c_str(), &q);
        auto last_send = t0;
        while (waiting >= 0) {
            lcm_handle_timeout(lcm, 1000);
            if (waiting >= 0 && seconds_since(last_send) > 30) {  // lost on the way: retry, same id
                fcgmsg_grasp_request_t_publish(lcm, channel.c_str(), &q);
                last_send = Clock::now();
            }
        }
        if (status != FCGMSG_GRASP_RESPONSE_T_OK) {
            std::fprintf(stderr, "fcgd-bench: request %lld answered with status %d\n", static_cast<long long>(id),
                         status);
            std::exit(1);
        }
        return seconds_since(t0);
    }
};

pid_t start_fcgd(const Options &o, const std::string &suffix) {
    const std::string workers = std::to_string(o.workers);
    const char *argv[] = {o.fcgd.c_str(), "--lcm-url", o.url.c_str(), "--channel-suffix", suffix.c_str(),
                          "--workers", workers.c_str(), "--queue", "1000", "--log-level", "warn", nullptr};
    pid_t pid;
    if (posix_spawn(&pid, o.fcgd.c_str(), nullptr, nullptr, const_cast<char **>(argv), environ) != 0) {
        std::fprintf(stderr, "fcgd-bench: cannot start %s\n", o.fcgd.c_str());
        std::exit(1);
    }
    // Wait for its heartbeat.
    lcm_t *lcm = lcm_create(o.url.c_str());
    bool up = false;
    auto on_status = [](const lcm_recv_buf_t *, const char *, const fcgmsg_daemon_status_t *, void *u) {
        *static_cast<bool *>(u) = true;
    };
    auto *sub = fcgmsg_daemon_status_t_subscribe(lcm, ("FCG_DAEMON_STATUS" + suffix).c_str(), on_status, &up);
    const auto t0 = Clock::now();
    while (!up && seconds_since(t0) < 60) lcm_handle_timeout(lcm, 100);
    fcgmsg_daemon_status_t_unsubscribe(lcm, sub);
    lcm_destroy(lcm);
    if (!up) {
        std::fprintf(stderr, "fcgd-bench: no heartbeat from fcgd\n");
        kill(pid, SIGKILL);
        std::exit(1);
    }
    return pid;
}

double throughput_fcgd(const Options &o, const std::string &path, const std::string &suffix, int clients,
                       int64_t first_id) {
    std::vector<std::thread> threads;
    const int each = std::max(1, o.throughput_requests / clients);
    const auto t0 = Clock::now();
    for (int c = 0; c < clients; ++c)
        threads.emplace_back([&, c] {
            Client client(o, "c" + std::to_string(clients) + "_" + std::to_string(c));
            for (int i = 0; i < each; ++i) client.ask(first_id + c * 100000 + i, path, o, suffix);
        });
    for (auto &t : threads) t.join();
    return each * clients / seconds_since(t0);
}

double throughput_direct(const Options &o, const fcg_object *obj, int threads_n) {
    const auto p = plan_options(o);
    const int each = std::max(1, o.throughput_requests / threads_n);
    std::vector<std::thread> threads;
    const auto t0 = Clock::now();
    for (int c = 0; c < threads_n; ++c)
        threads.emplace_back([&] {
            for (int i = 0; i < each; ++i) plan_once(obj, p);
        });
    for (auto &t : threads) t.join();
    return each * threads_n / seconds_since(t0);
}

}  // namespace

int main(int argc, char **argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool has = i + 1 < argc;
        if (a == "--fcgd" && has) o.fcgd = argv[++i];
        else if (a == "--lcm-url" && has) o.url = argv[++i];
        else if (a == "--latency-requests" && has) o.latency_requests = std::max(1, std::atoi(argv[++i]));
        else if (a == "--throughput-requests" && has) o.throughput_requests = std::max(4, std::atoi(argv[++i]));
        else if (a == "--workers" && has) o.workers = std::max(1, std::atoi(argv[++i]));
        else if (a == "--max-face-sets" && has) o.max_face_sets = std::strtoull(argv[++i], nullptr, 10);
        else {
            std::puts("usage: fcgd-bench --fcgd PATH [--lcm-url URL] [--latency-requests N] [--throughput-requests N]\n"
                      "                  [--workers N] [--max-face-sets N (0: full search; default 200)]\n"
                      "  Run it inside a network namespace: sh tools/in_netns.sh fcgd-bench --fcgd build/daemon/fcgd");
            return a == "--help" ? 0 : 2;
        }
    }
    if (o.fcgd.empty()) {
        std::fprintf(stderr, "fcgd-bench: --fcgd PATH is required\n");
        return 2;
    }
    if (o.url.rfind("memq://", 0) != 0 && !only_loopback()) {
        std::fprintf(stderr, "fcgd-bench: network interfaces other than lo are visible: run me inside a network "
                             "namespace (sh tools/in_netns.sh ...)\n");
        return 2;
    }
    char dir_t[] = "/tmp/fcgd-bench-XXXXXX";
    const std::string dir = mkdtemp(dir_t);
    const std::string path = dir + "/rhombicuboctahedron.stl";
    fcg::shapes::write_stl_binary(fcg::shapes::rhombicuboctahedron(1.0), path);

    fcg_object *obj = nullptr;
    if (fcg_object_load_file(&obj, path.c_str(), nullptr) != FCG_OK) {
        std::fprintf(stderr, "fcgd-bench: %s\n", fcg_last_error());
        return 1;
    }
    size_t faces = 0;
    fcg_object_face_count(&faces, obj);
    std::printf("object: rhombicuboctahedron (%zu faces), by path, cached by fcgd after the first request\n", faces);
    std::printf("request: mu %.2f, max_face_sets %llu%s, plan threads 1; fcgd --workers %d; %u cores\n", o.mu,
                static_cast<unsigned long long>(o.max_face_sets), o.max_face_sets ? "" : " (full search)", o.workers,
                std::thread::hardware_concurrency());

    const std::string suffix = "_BENCH" + std::to_string(getpid());
    const pid_t daemon = start_fcgd(o, suffix);
    int64_t id = 1;
    {
        Client c(o, "latency");
        c.ask(id++, path, o, suffix);  // loads and caches the mesh
        // Two requests: the one above, and one face set only (almost all overhead).
        // Direct and fcgd requests alternate, so both see the same machine load.
        for (uint64_t cap : {o.max_face_sets, uint64_t{1}}) {
            Options oc = o;
            oc.max_face_sets = cap;
            const auto p = plan_options(oc);
            plan_once(obj, p);  // warm-up
            std::vector<double> direct, remote;
            for (int i = 0; i < o.latency_requests; ++i) {
                direct.push_back(plan_once(obj, p));
                remote.push_back(c.ask(id++, path, oc, suffix));
            }
            const Summary d = summarize(direct), r = summarize(remote);
            std::printf("\nlatency, max_face_sets %llu (%d requests)  median ms    p99 ms\n",
                        static_cast<unsigned long long>(cap), o.latency_requests);
            std::printf("  direct C API            %9.2f %9.2f\n", d.median_ms, d.p99_ms);
            std::printf("  fcgd round trip         %9.2f %9.2f\n", r.median_ms, r.p99_ms);
            std::printf("  fcgd overhead (median)  %9.2f\n", r.median_ms - d.median_ms);
        }
    }

    std::printf("\nthroughput (%d requests)   direct req/s  fcgd req/s\n", o.throughput_requests);
    id = 1000000;
    for (int clients : {1, 2, 4}) {
        const double dt = throughput_direct(o, obj, clients);
        const double ft = throughput_fcgd(o, path, suffix, clients, id);
        id += 1000000;
        std::printf("  %d client%s               %10.2f  %10.2f\n", clients, clients > 1 ? "s" : " ", dt, ft);
    }
    kill(daemon, SIGTERM);
    int ws = 0;
    waitpid(daemon, &ws, 0);
    std::printf("\nfcgd exit status %d\n", WIFEXITED(ws) ? WEXITSTATUS(ws) : -1);
    fcg_object_destroy(obj);
    std::remove(path.c_str());
    rmdir(dir.c_str());
    return 0;
}
