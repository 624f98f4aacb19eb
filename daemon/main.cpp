// fcgd: the libfcg grasp service over LCM (see daemon/README.md).
#include <signal.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <lcm/lcm.h>

#include "config.h"
#include "service.h"

namespace {

fcgd::Service *g_service = nullptr;

void on_signal(int) {
    if (g_service) g_service->request_stop();
}

// fcgd-load lives next to fcgd (build tree and install alike).
std::string default_loader() {
    char self[PATH_MAX];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0) return "fcgd-load";
    std::string p(self, static_cast<std::size_t>(n));
    return p.substr(0, p.rfind('/') + 1) + "fcgd-load";
}

}  // namespace

int main(int argc, char **argv) {
    fcgd::Config config;
    std::string error;
    switch (fcgd::parse_args(argc, argv, &config, &error)) {
        case fcgd::ParseResult::kExitOk: return 0;
        case fcgd::ParseResult::kBadUsage: std::fprintf(stderr, "fcgd: %s\n", error.c_str()); return 2;
        case fcgd::ParseResult::kRun: break;
    }
    const std::string loader = config.loader.empty() ? default_loader() : config.loader;
    if (access(loader.c_str(), X_OK) != 0) {
        std::fprintf(stderr, "fcgd: the mesh loader '%s' is not an executable file (--loader)\n", loader.c_str());
        return 2;
    }
    lcm_t *lcm = lcm_create(config.lcm_url.empty() ? nullptr : config.lcm_url.c_str());
    if (!lcm) {
        std::fprintf(stderr, "fcgd: lcm_create failed for URL '%s'\n",
                     config.lcm_url.empty() ? "(LCM default)" : config.lcm_url.c_str());
        return 2;
    }
    signal(SIGPIPE, SIG_IGN);
    auto *service = new fcgd::Service(config, lcm, loader);
    g_service = service;
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    const bool clean = service->run();
    std::fflush(stderr);
    if (!clean) std::_Exit(0);  // requests still running: leave without joining them
    g_service = nullptr;
    delete service;
    lcm_destroy(lcm);
    return 0;
}
