#include "mesh_loader.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <vector>

#include "fcgmsg_grasp_response_t.h"
#include "loader_protocol.h"
#include "number_text.h"

extern char **environ;

namespace fcgd {

ObjectPtr adopt_object(fcg_object *obj) {
    return ObjectPtr(obj, [](const fcg_object *o) { fcg_object_destroy(const_cast<fcg_object *>(o)); });
}

namespace {

using Clock = std::chrono::steady_clock;

// Reads the child's whole output until EOF, the deadline, or a size cap.
enum class ReadEnd { kEof, kTimeout, kTooLarge, kError };

ReadEnd read_output(int fd, Clock::time_point deadline, std::size_t cap, std::vector<uint8_t> *out) {
    uint8_t buf[65536];
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0) return ReadEnd::kTimeout;
        pollfd p{fd, POLLIN, 0};
        const int r = poll(&p, 1, static_cast<int>(left));
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) return ReadEnd::kError;
        if (r == 0) return ReadEnd::kTimeout;
        const ssize_t n = read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return ReadEnd::kError;
        if (n == 0) return ReadEnd::kEof;
        if (out->size() + static_cast<std::size_t>(n) > cap) return ReadEnd::kTooLarge;
        out->insert(out->end(), buf, buf + n);
    }
}

std::string describe_exit(int wstatus) {
    if (WIFSIGNALED(wstatus)) {
        const int s = WTERMSIG(wstatus);
        std::string m = "the mesh loader was killed by signal " + std::to_string(s) + " (" + strsignal(s) + ")";
        if (s == SIGXCPU) m += ": it exceeded its CPU limit";
        return m;
    }
    return "the mesh loader exited with status " + std::to_string(WEXITSTATUS(wstatus)) + " without an answer";
}

template <typename T>
T take(const std::vector<uint8_t> &b, std::size_t at) {
    T v;
    std::memcpy(&v, b.data() + at, sizeof v);
    return v;
}

}  // namespace

std::shared_ptr<const LoadedMesh> load_mesh_isolated(const LoaderLimits &limits, const std::string &path,
                                                     LoadFailure *why) {
    why->status = FCGMSG_GRASP_RESPONSE_T_MESH_ERROR;
    int pipefd[2];
    if (pipe2(pipefd, O_CLOEXEC) != 0) {
        why->status = FCGMSG_GRASP_RESPONSE_T_INTERNAL;
        why->message = std::string("pipe: ") + std::strerror(errno);
        return nullptr;
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&fa, pipefd[1], 1);
    const std::string mem = std::to_string(limits.memory_mb), cpu = std::to_string(limits.cpu_s);
    const char *argv[] = {limits.program.c_str(), "--memory-mb", mem.c_str(), "--cpu-s", cpu.c_str(), path.c_str(),
                          nullptr};
    pid_t pid = -1;
    const int sr = posix_spawn(&pid, limits.program.c_str(), &fa, nullptr, const_cast<char **>(argv), environ);
    posix_spawn_file_actions_destroy(&fa);
    close(pipefd[1]);
    if (sr != 0) {
        close(pipefd[0]);
        why->status = FCGMSG_GRASP_RESPONSE_T_INTERNAL;
        why->message = "cannot start the mesh loader " + limits.program + ": " + std::strerror(sr);
        return nullptr;
    }
    // Largest answer a mesh within the limit can give: its vertices are at most
    // three per triangle; then the warnings.
    const std::size_t cap = 64 + 4096 + static_cast<std::size_t>(limits.max_triangles) * (9 * 8 + 3 * 4) +
                            kLoaderMaxWarnings * (4 + kLoaderMaxWarningBytes);
    std::vector<uint8_t> out;
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.timeout_s));
    const ReadEnd end = read_output(pipefd[0], deadline, cap, &out);
    close(pipefd[0]);
    if (end != ReadEnd::kEof) kill(pid, SIGKILL);
    int wstatus = 0;
    while (waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
    }
    if (end == ReadEnd::kTimeout) {
        why->message = "loading the mesh took longer than " + number_text(limits.timeout_s) + " s";
        return nullptr;
    }
    if (end == ReadEnd::kTooLarge) {
        why->status = FCGMSG_GRASP_RESPONSE_T_TOO_LARGE;
        why->message = "the mesh has more than " + std::to_string(limits.max_triangles) +
                       " triangles, this daemon's limit (--max-request-triangles)";
        return nullptr;
    }
    if (end == ReadEnd::kError || out.size() < 12 || std::memcmp(out.data(), kLoaderMagic, 8) != 0) {
        why->message = describe_exit(wstatus);
        return nullptr;
    }
    const uint32_t st = take<uint32_t>(out, 8);
    if (st != FCG_OK) {
        const uint32_t len = out.size() >= 16 ? take<uint32_t>(out, 12) : 0;
        if (out.size() < 16 || out.size() - 16 < len) {
            why->message = describe_exit(wstatus);
            return nullptr;
        }
        if (st == FCG_E_OUT_OF_MEMORY) why->status = FCGMSG_GRASP_RESPONSE_T_TOO_LARGE;
        why->message = std::string(reinterpret_cast<const char *>(out.data() + 16), len) + " (" +
                       fcg_status_string(static_cast<int>(st)) + ")";
        return nullptr;
    }
    if (out.size() < 28) {
        why->message = describe_exit(wstatus);
        return nullptr;
    }
    const uint64_t nv = take<uint64_t>(out, 12), nt = take<uint64_t>(out, 20);
    if (nt > static_cast<uint64_t>(limits.max_triangles)) {
        why->status = FCGMSG_GRASP_RESPONSE_T_TOO_LARGE;
        why->message = "the mesh has " + std::to_string(nt) + " triangles; this daemon takes at most " +
                       std::to_string(limits.max_triangles) + " (--max-request-triangles)";
        return nullptr;
    }
    auto inconsistent = [&] {
        why->status = FCGMSG_GRASP_RESPONSE_T_INTERNAL;
        why->message = "the mesh loader's answer is inconsistent (" + std::to_string(out.size()) + " bytes)";
        return nullptr;
    };
    // The arrays, then the warnings: a count and that many (length, bytes).
    if (nv > 3 * nt || out.size() < 28 + nv * 24 + nt * 12 + 4) return inconsistent();
    auto mesh = std::make_shared<LoadedMesh>();
    std::size_t at = 28 + nv * 24 + nt * 12;
    const uint32_t nw = take<uint32_t>(out, at);
    at += 4;
    if (nw > kLoaderMaxWarnings) return inconsistent();
    for (uint32_t i = 0; i < nw; ++i) {
        if (out.size() - at < 4) return inconsistent();
        const uint32_t len = take<uint32_t>(out, at);
        at += 4;
        if (len > kLoaderMaxWarningBytes || out.size() - at < len) return inconsistent();
        mesh->warnings.emplace_back(reinterpret_cast<const char *>(out.data() + at), len);
        at += len;
    }
    if (at != out.size()) return inconsistent();
    std::vector<double> v(3 * nv);
    std::vector<uint32_t> t(3 * nt);
    std::memcpy(v.data(), out.data() + 28, v.size() * sizeof(double));
    std::memcpy(t.data(), out.data() + 28 + v.size() * sizeof(double), t.size() * sizeof(uint32_t));
    fcg_object *obj = nullptr;
    const fcg_status cs = fcg_object_create(&obj, v.data(), nv, t.data(), nt, nullptr);
    if (cs != FCG_OK) {
        why->message = std::string("rebuilding the loaded mesh failed: ") + fcg_last_error();
        return nullptr;
    }
    mesh->object = adopt_object(obj);
    return mesh;
}

}  // namespace fcgd
