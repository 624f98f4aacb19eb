// fcgd's LCM side: one thread owns the LCM handle. It decodes requests,
// answers from the reply cache or queues them for the workers, publishes
// finished answers and the heartbeat, and runs the shutdown.
#pragma once

#include <lcm/lcm.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "config.h"
#include "lru.h"
#include "mesh_cache.h"
#include "worker_pool.h"

namespace fcgd {

struct Counters {
    int64_t requests_received = 0, answered_ok = 0, answered_error = 0, answered_from_cache = 0;
    int64_t malformed_requests = 0, dropped_undecodable = 0;
};

class Service {
public:
    // lcm stays the caller's; only run() may touch it while it runs.
    Service(const Config &config, lcm_t *lcm, std::string loader_program);
    ~Service();

    // Serves until request_stop(). Returns true when every running request
    // was answered (searches still running after --shutdown-grace are cut
    // short and answered with what they found); false when some were
    // abandoned (the caller must then _exit without destroying the Service).
    bool run();
    // Async-signal-safe and thread-safe.
    void request_stop();

    const std::string &daemon_id() const { return daemon_id_; }

private:
    using ReplyKey = std::pair<std::string, int64_t>;
    static void on_request(const lcm_recv_buf_t *rbuf, const char *channel, void *self);
    void handle_request(const void *data, std::size_t size);
    void publish_answer(Answer a, bool cache);
    void publish_error(int64_t request_id, const std::string &client_id, const std::string &channel, int32_t status,
                       const std::string &message, bool cache);
    void publish_status();
    void drain_answers();
    void count(int32_t status);

    Config config_;
    lcm_t *lcm_;
    std::string daemon_id_;
    int stop_fd_ = -1;
    std::atomic<bool> stopping_{false};
    std::atomic<bool> cut_searches_{false};  // PlanContext::cut_searches
    std::chrono::steady_clock::time_point started_;
    MeshCache meshes_;
    Lru<ReplyKey, Answer> replies_;
    std::set<ReplyKey> in_flight_;
    Counters counters_;
    std::unique_ptr<WorkerPool> pool_;
    lcm_subscription_t *subscription_ = nullptr;
};

}  // namespace fcgd
