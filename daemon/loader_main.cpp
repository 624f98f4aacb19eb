// fcgd-load: loads one mesh file with libfcg in a process of its own, under
// resource limits, and writes the kept body's mesh to stdout for fcgd.
// assimp 5.2.5 has memory-safety bugs in some importers; a file from the
// network that trips one kills this process, not the daemon.
// usage: fcgd-load --memory-mb N --cpu-s N PATH
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <fcg/fcg.h>

#include "loader_protocol.h"

namespace {

bool write_all(const void *p, size_t n) {
    const char *c = static_cast<const char *>(p);
    while (n > 0) {
        const ssize_t w = write(1, c, n);
        if (w <= 0) return false;
        c += w;
        n -= static_cast<size_t>(w);
    }
    return true;
}

// soft_margin: the hard limit that much above the soft one. For the CPU
// limit the kernel sends SIGXCPU at the soft limit, which fcgd reports as
// "exceeded its CPU limit"; with the two equal it sent SIGKILL, reported as
// a bare "killed by signal 9".
void limit(int resource, rlim_t value, rlim_t soft_margin = 0) {
    struct rlimit r;
    r.rlim_cur = value;
    r.rlim_max = value + soft_margin;
    // Under a lower inherited hard limit (systemd's LimitCPU=, ulimit -H)
    // raising it fails and would leave no limit at all: keep within it.
    struct rlimit old;
    if (getrlimit(resource, &old) == 0 && old.rlim_max != RLIM_INFINITY && old.rlim_max < r.rlim_max) {
        r.rlim_max = old.rlim_max;
        if (r.rlim_cur > r.rlim_max) r.rlim_cur = r.rlim_max;
    }
    if (setrlimit(resource, &r) != 0) std::perror("fcgd-load: setrlimit");
}

int fail(fcg_status st, const std::string &message) {
    const uint32_t s = static_cast<uint32_t>(st), len = static_cast<uint32_t>(message.size());
    return write_all(fcgd::kLoaderMagic, 8) && write_all(&s, 4) && write_all(&len, 4) &&
                   write_all(message.data(), len)
               ? 0
               : 1;
}

}  // namespace

int main(int argc, char **argv) {
    if (argc != 6 || std::strcmp(argv[1], "--memory-mb") != 0 || std::strcmp(argv[3], "--cpu-s") != 0) {
        std::fprintf(stderr, "usage: fcgd-load --memory-mb N --cpu-s N PATH (run by fcgd)\n");
        return 2;
    }
    const long memory_mb = std::atol(argv[2]), cpu_s = std::atol(argv[4]);
#if !defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer reserves terabytes of shadow address space: no address
    // limit under it (the CPU and wall-clock limits still hold).
    if (memory_mb > 0) limit(RLIMIT_AS, static_cast<rlim_t>(memory_mb) << 20);
#else
    (void)memory_mb;
#endif
    if (cpu_s > 0) limit(RLIMIT_CPU, static_cast<rlim_t>(cpu_s), 1);
    limit(RLIMIT_FSIZE, 0);  // reads only
    limit(RLIMIT_CORE, 0);
    limit(RLIMIT_NOFILE, 64);

    fcg_object *obj = nullptr;
    const fcg_status st = fcg_object_load_file(&obj, argv[5], nullptr);
    if (st != FCG_OK) return fail(st, fcg_last_error());
    size_t nv = 0, nt = 0;
    fcg_object_mesh_vertices(nullptr, &nv, obj, 0);
    fcg_object_mesh_triangles(nullptr, &nt, obj, 0);
    std::vector<double> v(3 * nv);
    std::vector<uint32_t> t(3 * nt);
    if (fcg_object_mesh_vertices(v.data(), &nv, obj, nv) != FCG_OK ||
        fcg_object_mesh_triangles(t.data(), &nt, obj, nt) != FCG_OK)
        return fail(FCG_E_INTERNAL, fcg_object_last_error(obj));
    // The load's warnings, as many and as long as the protocol allows (a
    // longer one is cut, a cut list ends with one saying so).
    std::vector<std::string> warnings;
    size_t nw = 0;
    fcg_object_warning_count(&nw, obj);
    for (size_t i = 0; i < nw; ++i) {
        if (warnings.size() + 1 == fcgd::kLoaderMaxWarnings && nw > fcgd::kLoaderMaxWarnings) {
            warnings.push_back("... and " + std::to_string(nw - i) + " more warnings");
            break;
        }
        const char *w = "";
        fcg_object_warning(&w, obj, i);
        std::string text = w;
        if (text.size() > fcgd::kLoaderMaxWarningBytes) {
            size_t cut = fcgd::kLoaderMaxWarningBytes - 3;  // on a UTF-8 character's first byte
            while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
            text = text.substr(0, cut) + "...";
        }
        warnings.push_back(std::move(text));
    }
    fcg_object_destroy(obj);
    const uint32_t ok = FCG_OK;
    const uint64_t counts[2] = {nv, nt};
    bool written = write_all(fcgd::kLoaderMagic, 8) && write_all(&ok, 4) && write_all(counts, 16) &&
                   write_all(v.data(), v.size() * sizeof(double)) &&
                   write_all(t.data(), t.size() * sizeof(uint32_t));
    const uint32_t count = static_cast<uint32_t>(warnings.size());
    written = written && write_all(&count, 4);
    for (const std::string &w : warnings) {
        const uint32_t len = static_cast<uint32_t>(w.size());
        written = written && write_all(&len, 4) && write_all(w.data(), len);
    }
    return written ? 0 : 1;
}
