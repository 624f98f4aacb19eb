#include "config.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>

#include <fcg/fcg.h>
#include <lcm/lcm.h>

namespace fcgd {
namespace {

bool parse_double(const std::string &flag, const std::string &text, double lo, double hi, double *out,
                  std::string *error) {
    char *end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v) || v < lo || v > hi) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s needs a number from %g to %g, got '%s'", flag.c_str(), lo, hi,
                      text.c_str());
        *error = buf;
        return false;
    }
    *out = v;
    return true;
}

template <typename Int>
bool parse_int(const std::string &flag, const std::string &text, double lo, double hi, Int *out,
               std::string *error) {
    double v;
    if (!parse_double(flag, text, lo, hi, &v, error)) return false;
    if (v != std::floor(v)) {
        *error = flag + " needs a whole number, got '" + text + "'";
        return false;
    }
    *out = static_cast<Int>(v);
    return true;
}

}  // namespace

void print_usage() {
    std::printf(
        "usage: fcgd [--lcm-url URL] [--channel-suffix S] [--workers N] [--queue N] [--cache N]\n"
        "            [--max-request-triangles N] [--log-level L] [more options below]\n"
        "  The libfcg grasp service: answers fcgmsg.grasp_request_t on FCG_GRASP_REQUEST<S> with\n"
        "  fcgmsg.grasp_response_t, and publishes fcgmsg.daemon_status_t on FCG_DAEMON_STATUS<S>\n"
        "  about once a second. SIGINT/SIGTERM: stop, answer queued requests SHUTTING_DOWN, give\n"
        "  running ones --shutdown-grace seconds, exit 0.\n"
        "  --lcm-url URL              LCM provider (default: LCM's own, $LCM_DEFAULT_URL or udpm)\n"
        "  --channel-suffix S         appended to every channel name (default none)\n"
        "  --daemon-id ID             name in heartbeats and responses (default host:pid)\n"
        "  --workers N                planning threads, 1..256 (default 2)\n"
        "  --queue N                  requests waiting for a worker before answering BUSY, 0..100000 (default 64)\n"
        "  --cache N                  meshes by path kept loaded, 0..10000 (default 16)\n"
        "  --cache-mb N               ... in at most about N MiB, 0..1048576 (default 512; 512 bytes a triangle)\n"
        "  --reply-cache N            answers kept for retries, 0..1000000 (default 4096)\n"
        "  --reply-cache-mb N         ... in at most N MiB, 0 (none)..1048576 (default 64); a larger answer is not kept\n"
        "  --max-request-triangles N  larger meshes are answered TOO_LARGE, 4..100000000 (default 100000)\n"
        "  --max-time-budget S        every search stops after S seconds, 0.001..86400 (default 60)\n"
        "  --shutdown-grace S         after SIGTERM running requests get S seconds, 0..3600 (default 2)\n"
        "  --heartbeat S              status period, 0.05..60 (default 1)\n"
        "  --loader PATH              mesh loader program (default fcgd-load next to fcgd)\n"
        "  --load-timeout S           wall-clock limit of one mesh load, 0.1..3600 (default 20)\n"
        "  --load-memory-mb N         address-space limit of the loader, 64..1048576 (default 2048)\n"
        "  --load-cpu-s N             CPU limit of the loader, 1..3600 (default 10)\n"
        "  --log-level L              error, warn, info or debug (default info), on stderr\n"
        "  --help, --version\n"
        "  Exit codes: 0 after a signal, 2 bad arguments or LCM could not be set up.\n");
}

ParseResult parse_args(int argc, const char *const *argv, Config *out, std::string *error) {
    Config c;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            print_usage();
            return ParseResult::kExitOk;
        }
        if (a == "--version") {
            std::printf("fcgd %s (libfcg %s, ABI %d)\n", FCG_VERSION_STRING, fcg_version_string(), fcg_abi_version());
            return ParseResult::kExitOk;
        }
        if (a.rfind("--", 0) != 0) {
            *error = "unexpected argument '" + a + "' (see fcgd --help)";
            return ParseResult::kBadUsage;
        }
        // Every option takes a value; an unknown one is named as unknown
        // even when it comes last.
        static const char *const kOptions[] = {
            "--lcm-url",   "--channel-suffix",        "--daemon-id",       "--workers",        "--queue",
            "--cache",     "--cache-mb",              "--reply-cache",           "--reply-cache-mb",  "--max-request-triangles", "--max-time-budget",
            "--shutdown-grace", "--heartbeat",        "--loader",          "--load-timeout",   "--load-memory-mb",
            "--load-cpu-s", "--log-level"};
        if (std::find(std::begin(kOptions), std::end(kOptions), a) == std::end(kOptions)) {
            *error = "unknown option '" + a + "' (see fcgd --help)";
            return ParseResult::kBadUsage;
        }
        if (i + 1 >= argc) {
            *error = a + " needs a value (see fcgd --help)";
            return ParseResult::kBadUsage;
        }
        const std::string v = argv[++i];
        bool ok = true;
        if (a == "--lcm-url") c.lcm_url = v;
        else if (a == "--channel-suffix") {
            c.channel_suffix = v;
            // The longest of its channels, the fallback reply channel, must fit.
            if (c.longest_channel().size() > LCM_MAX_CHANNEL_NAME_LENGTH) {
                *error = "--channel-suffix '" + v + "' makes channel names longer than LCM's limit of 63";
                ok = false;
            }
        } else if (a == "--daemon-id") c.daemon_id = v;
        else if (a == "--workers") ok = parse_int(a, v, 1, 256, &c.workers, error);
        else if (a == "--queue") ok = parse_int(a, v, 0, 100000, &c.queue, error);
        else if (a == "--cache") ok = parse_int(a, v, 0, 10000, &c.cache, error);
        else if (a == "--cache-mb") ok = parse_int(a, v, 0, 1048576, &c.cache_mb, error);
        else if (a == "--reply-cache") ok = parse_int(a, v, 0, 1000000, &c.reply_cache, error);
        else if (a == "--reply-cache-mb") ok = parse_int(a, v, 0, 1048576, &c.reply_cache_mb, error);
        else if (a == "--max-request-triangles") ok = parse_int(a, v, 4, 1e8, &c.max_request_triangles, error);
        else if (a == "--max-time-budget") ok = parse_double(a, v, 0.001, 86400, &c.max_time_budget_s, error);
        else if (a == "--shutdown-grace") ok = parse_double(a, v, 0, 3600, &c.shutdown_grace_s, error);
        else if (a == "--heartbeat") ok = parse_double(a, v, 0.05, 60, &c.heartbeat_s, error);
        else if (a == "--loader") c.loader = v;
        else if (a == "--load-timeout") ok = parse_double(a, v, 0.1, 3600, &c.load_timeout_s, error);
        else if (a == "--load-memory-mb") ok = parse_int(a, v, 64, 1048576, &c.load_memory_mb, error);
        else if (a == "--load-cpu-s") ok = parse_int(a, v, 1, 3600, &c.load_cpu_s, error);
        else if (a == "--log-level") {
            if (v == "error") c.log_level = LogLevel::kError;
            else if (v == "warn") c.log_level = LogLevel::kWarn;
            else if (v == "info") c.log_level = LogLevel::kInfo;
            else if (v == "debug") c.log_level = LogLevel::kDebug;
            else {
                *error = "--log-level must be error, warn, info or debug, got '" + v + "'";
                ok = false;
            }
        } else {
            *error = "unknown option '" + a + "' (see fcgd --help)";
            ok = false;
        }
        if (!ok) return ParseResult::kBadUsage;
    }
    *out = c;
    return ParseResult::kRun;
}

}  // namespace fcgd
