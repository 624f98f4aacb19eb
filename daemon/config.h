// fcgd's settings: command-line options, their defaults and their checks.
#pragma once

#include <cstdint>
#include <string>

namespace fcgd {

enum class LogLevel { kError = 0, kWarn = 1, kInfo = 2, kDebug = 3 };

struct Config {
    std::string lcm_url;             // "": LCM's default (LCM_DEFAULT_URL or udpm)
    std::string channel_suffix;      // appended to every channel name
    std::string daemon_id;           // "": host:pid
    int workers = 2;                 // planning threads
    int queue = 64;                  // requests waiting for a worker before "busy"
    int cache = 16;                  // meshes by path kept loaded (LRU)
    int cache_mb = 512;              // ... and at most about this many MiB of them (mesh_cache.h)
    int reply_cache = 4096;          // answers kept for retries (LRU)
    int reply_cache_mb = 64;         // ... and at most this many MiB of them
    int64_t max_request_triangles = 100000;
    double max_time_budget_s = 60;   // every search stops after this long
    double shutdown_grace_s = 2;     // running requests get this long after SIGTERM
    double heartbeat_s = 1;
    double load_timeout_s = 20;      // wall clock for the mesh loader process
    int load_memory_mb = 2048;       // address-space limit of the loader process
    int load_cpu_s = 10;             // CPU limit of the loader process
    std::string loader;              // "": fcgd-load next to the fcgd executable
    LogLevel log_level = LogLevel::kInfo;

    std::string request_channel() const { return "FCG_GRASP_REQUEST" + channel_suffix; }
    std::string response_channel() const { return "FCG_GRASP_RESPONSE" + channel_suffix; }
    std::string status_channel() const { return "FCG_DAEMON_STATUS" + channel_suffix; }
    // The longest of the three names: FCG_GRASP_RESPONSE (18 characters) + suffix.
    std::string longest_channel() const { return response_channel(); }
};

enum class ParseResult { kRun, kExitOk, kBadUsage };

// Parses fcgd's arguments into *out. kExitOk: --help or --version was printed.
// kBadUsage: *error names the problem.
ParseResult parse_args(int argc, const char *const *argv, Config *out, std::string *error);

void print_usage();

}  // namespace fcgd
