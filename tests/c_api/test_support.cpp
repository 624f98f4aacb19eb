#include "test_support.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <clocale>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <locale>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace fcg::test {

std::vector<fcg_grasp> grasps_of(const fcg_plan_result *r) {
    size_t n = 0;
    fcg_plan_result_grasp_count(&n, r);
    std::vector<fcg_grasp> out(n);
    for (size_t i = 0; i < n; ++i) {
        std::memset(&out[i], 0, sizeof out[i]);
        out[i].struct_size = sizeof out[i];
        fcg_plan_result_grasp(&out[i], r, i);
    }
    return out;
}

void expect_same_grasps(const std::vector<fcg_grasp> &got, const std::vector<fcg_grasp> &want) {
    ASSERT_EQ(got.size(), want.size()) << fcg_last_error();
    for (size_t i = 0; i < got.size(); ++i) EXPECT_EQ(std::memcmp(&got[i], &want[i], sizeof got[i]), 0) << i;
}

fcg_object *from_mesh(const fcg::shapes::Mesh &m, fcg_status *status, const fcg_load_options *opts) {
    std::vector<double> v;
    std::vector<uint32_t> t;
    for (const auto &p : m.vertices) v.insert(v.end(), p.begin(), p.end());
    for (const auto &tri : m.triangles) t.insert(t.end(), tri.begin(), tri.end());
    fcg_object *obj = nullptr;
    const fcg_status st = fcg_object_create(&obj, v.data(), m.vertices.size(), t.data(), m.triangles.size(), opts);
    if (status) *status = st;
    return obj;
}

TempDir::TempDir() {
    char tmpl[] = "/tmp/fcg-test-XXXXXX";
    const char *d = mkdtemp(tmpl);
    dir_ = d ? d : "/tmp";
}

TempDir::~TempDir() {
    std::error_code ec;
    if (dir_ != "/tmp") std::filesystem::remove_all(dir_, ec);
}

std::string TempDir::write(const std::string &name, const std::string &content) const {
    const std::string p = path(name);
    std::ofstream(p, std::ios::binary) << content;
    return p;
}

CommaLocale::CommaLocale(const char *name, const char *source) {
    // gettext prefers LANGUAGE (often "en_US:en") to the locale's messages.
    if (const char *language = std::getenv("LANGUAGE")) {
        saved_language_ = language;
        had_language_ = true;
        unsetenv("LANGUAGE");
    }
    if (!std::setlocale(LC_ALL, name)) {
        const std::string command = std::string("localedef -i ") + source + " -f UTF-8 '" + dir_.path(name) + "' 2>&1";
        std::string said;
        int status = -1;
        if (std::FILE *p = popen(command.c_str(), "r")) {
            char buf[256];
            while (std::fgets(buf, sizeof buf, p)) said += buf;
            status = pclose(p);
        }
        setenv("LOCPATH", dir_.path("").c_str(), 1);
        set_locpath_ = true;
        if (!std::setlocale(LC_ALL, name)) {
            error_ = "no locale with a decimal comma: " + std::string(name) + " is not installed, and `" + command +
                     "` (exit status " + std::to_string(status) + ") did not make one: " + said +
                     "(localedef comes with libc-bin, the locale sources with the Debian package locales; "
                     "tools/setup.sh installs them)";
            return;
        }
    }
    if (std::strcmp(std::localeconv()->decimal_point, ",") != 0) {
        error_ = std::string(name) + " has the decimal point \"" + std::localeconv()->decimal_point + "\", not \",\"";
        return;
    }
    try {
        std::locale::global(std::locale(name));
    } catch (const std::runtime_error &e) {
        error_ = std::string("std::locale(\"") + name + "\"): " + e.what();
    }
}

CommaLocale::~CommaLocale() {
    std::locale::global(std::locale::classic());
    std::setlocale(LC_ALL, "C");
    if (set_locpath_) unsetenv("LOCPATH");  // with LOCPATH set, glibc does not look in its locale archive
    if (had_language_) setenv("LANGUAGE", saved_language_.c_str(), 1);
}

namespace {

// In this (forked, single-threaded) process: at most `extra` more threads.
// Returns how many could then start, or -1 (why says why).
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

}  // namespace

std::string in_child_with_few_threads(unsigned extra_threads, ThreadCap &cap, const std::function<std::string()> &fn) {
    int fds[2];
    if (pipe(fds) != 0) {
        cap.failure = std::string("pipe: ") + std::strerror(errno);
        return "";
    }
    const pid_t pid = fork();
    if (pid == 0) {  // the child: "started why\n" and fn's report into the pipe, then _exit
        close(fds[0]);
        std::string why;
        const int started = cap_threads(extra_threads, why);
        std::string out = std::to_string(started) + " " + why + "\n";
        if (started >= 0) out += fn();
        const bool written = write(fds[1], out.data(), out.size()) == static_cast<ssize_t>(out.size());
        _exit(written ? 0 : 1);
    }
    close(fds[1]);
    std::string out;
    char buf[4096];
    for (ssize_t n; pid > 0 && (n = read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, static_cast<size_t>(n));
    close(fds[0]);
    int status = 0;
    if (pid < 0 || waitpid(pid, &status, 0) != pid) {
        cap.failure = std::string("fork or waitpid: ") + std::strerror(errno);
        return "";
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        cap.failure = WIFSIGNALED(status) ? "the child died of signal " + std::to_string(WTERMSIG(status))
                                          : "the child exited with " + std::to_string(WEXITSTATUS(status));
        return "";
    }
    const size_t line = out.find('\n');
    cap.started = std::atoi(out.c_str());
    if (line == std::string::npos || cap.started < 0) {
        cap.failure = "the thread cap: " + out.substr(0, line);
        return "";
    }
    return out.substr(line + 1);
}

std::vector<std::string> warnings_of(const fcg_object *obj) {
    size_t n = 0;
    fcg_object_warning_count(&n, obj);
    std::vector<std::string> out;
    for (size_t i = 0; i < n; ++i) {
        const char *w = "";
        fcg_object_warning(&w, obj, i);
        out.emplace_back(w);
    }
    return out;
}

FaceData face_data(const fcg_object *obj, size_t f) {
    FaceData d{};
    fcg_object_face_normal(d.normal, obj, f);
    fcg_object_face_area(&d.area, obj, f);
    size_t nl = 0, np = 0, n = 0;
    fcg_object_face_loop_count(&nl, obj, f);
    for (size_t l = 0; l < nl; ++l) {
        fcg_object_face_loop(nullptr, &n, obj, f, l, 0);
        std::vector<double> pts(3 * n);
        fcg_object_face_loop(pts.data(), &n, obj, f, l, n);
        d.loops.push_back(pts);
    }
    fcg_object_face_piece_count(&np, obj, f);
    for (size_t p = 0; p < np; ++p) {
        fcg_object_face_piece(nullptr, &n, obj, f, p, 0);
        std::vector<double> pts(3 * n);
        fcg_object_face_piece(pts.data(), &n, obj, f, p, n);
        d.pieces.push_back(pts);
    }
    return d;
}

}  // namespace fcg::test
