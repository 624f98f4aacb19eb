#include "service.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fcg/fcg.h>

#include "fcgmsg_daemon_status_t.h"
#include "plan_job.h"

namespace fcgd {
namespace {

using Clock = std::chrono::steady_clock;

LogLevel g_level = LogLevel::kInfo;

void log(LogLevel level, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void log(LogLevel level, const char *fmt, ...) {
    if (level > g_level) return;
    static const char *names[] = {"error", "warn", "info", "debug"};
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    std::fprintf(stderr, "fcgd: %s: %s\n", names[static_cast<int>(level)], buf);
}

std::string default_daemon_id() {
    char host[256] = "localhost";
    gethostname(host, sizeof host - 1);
    return std::string(host) + ":" + std::to_string(getpid());
}

bool valid_channel(const std::string &c) { return !c.empty() && c.size() <= LCM_MAX_CHANNEL_NAME_LENGTH; }

Clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

Service::Service(const Config &config, lcm_t *lcm, std::string loader_program)
    : config_(config),
      lcm_(lcm),
      daemon_id_(config.daemon_id.empty() ? default_daemon_id() : config.daemon_id),
      started_(Clock::now()),
      meshes_(static_cast<std::size_t>(config.cache), static_cast<std::size_t>(config.cache_mb) << 20,
              LoaderLimits{std::move(loader_program), config.load_timeout_s, config.load_memory_mb, config.load_cpu_s,
                           config.max_request_triangles}),
      replies_(static_cast<std::size_t>(config.reply_cache), static_cast<std::size_t>(config.reply_cache_mb) << 20) {
    g_level = config.log_level;
    stop_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    PlanContext ctx{&config_, &meshes_, daemon_id_, &cut_searches_};
    pool_ = std::make_unique<WorkerPool>(config.workers, static_cast<std::size_t>(config.queue),
                                         [ctx](const Job &job) {
                                             Response r = plan_request(job.request, ctx);
                                             Answer a;
                                             a.client_id = job.request.client_id;
                                             a.request_id = job.request.request_id;
                                             a.channel = job.channel;
                                             a.status = r.msg.status;
                                             a.bytes = r.encode();
                                             return a;
                                         });
    // Subscribed here, not in run(): nothing published after construction is missed.
    subscription_ = lcm_subscribe(lcm_, config_.request_channel().c_str(), &Service::on_request, this);
    if (!subscription_) throw std::runtime_error("cannot subscribe to " + config_.request_channel());
    // LCM's default of 30 queued messages would drop bursts from several clients.
    lcm_subscription_set_queue_capacity(subscription_, 10000);
}

Service::~Service() {
    pool_.reset();
    if (subscription_) lcm_unsubscribe(lcm_, subscription_);
    close(stop_fd_);
}

void Service::request_stop() {
    stopping_.store(true);
    const uint64_t one = 1;
    if (write(stop_fd_, &one, sizeof one) < 0) {
        // nothing safe to do in a signal handler
    }
}

void Service::on_request(const lcm_recv_buf_t *rbuf, const char *, void *self) {
    static_cast<Service *>(self)->handle_request(rbuf->data, rbuf->data_size);
}

void Service::count(int32_t status) {
    if (status == FCGMSG_GRASP_RESPONSE_T_OK) ++counters_.answered_ok;
    else ++counters_.answered_error;
}

void Service::publish_answer(Answer a, bool cache) {
    if (lcm_publish(lcm_, a.channel.c_str(), a.bytes.data(), static_cast<unsigned>(a.bytes.size())) != 0)
        log(LogLevel::kWarn, "publishing the answer to %s/%lld on %s failed", a.client_id.c_str(),
            static_cast<long long>(a.request_id), a.channel.c_str());
    count(a.status);
    log(LogLevel::kDebug, "answered %s/%lld: status %d", a.client_id.c_str(), static_cast<long long>(a.request_id),
        a.status);
    // Busy and shutting-down answers ask for a retry: they are not kept.
    if (cache && a.status != FCGMSG_GRASP_RESPONSE_T_BUSY && a.status != FCGMSG_GRASP_RESPONSE_T_SHUTTING_DOWN) {
        ReplyKey key{a.client_id, a.request_id};
        // What the entry holds: the encoded answer, the client id three times
        // (the map's key, the list's key, the answer), the channel, the nodes.
        const std::size_t bytes = a.bytes.size() + 3 * a.client_id.size() + a.channel.size() + 256;
        replies_.put(key, std::move(a), bytes);
    }
}

void Service::publish_error(int64_t request_id, const std::string &client_id, const std::string &channel,
                            int32_t status, const std::string &message, bool cache) {
    Answer a;
    a.client_id = client_id;
    a.request_id = request_id;
    a.channel = channel;
    a.status = status;
    a.bytes = Response::error(request_id, client_id, daemon_id_, status, message).encode();
    publish_answer(std::move(a), cache);
}

void Service::handle_request(const void *data, std::size_t size) {
    Request req;
    const DecodeResult d = decode_request(data, size, &req);
    if (d.kind == DecodeResult::kUndecodable) {
        ++counters_.dropped_undecodable;
        log(LogLevel::kDebug, "dropped a message of %zu bytes: %s", size, d.error.c_str());
        return;
    }
    // The daemon's own channels are no place for answers.
    const bool own = req.reply_channel == config_.request_channel() || req.reply_channel == config_.status_channel();
    const bool usable = d.have_reply_channel && !req.reply_channel.empty() && valid_channel(req.reply_channel) && !own;
    const std::string channel = usable ? req.reply_channel : config_.response_channel();
    if (d.kind == DecodeResult::kMalformed) {
        ++counters_.malformed_requests;
        log(LogLevel::kInfo, "request %lld: %s", static_cast<long long>(req.request_id), d.error.c_str());
        publish_error(req.request_id, req.client_id, channel, FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST, d.error, false);
        return;
    }
    ++counters_.requests_received;
    const ReplyKey key{req.client_id, req.request_id};
    if (Answer *cached = replies_.find(key)) {
        ++counters_.answered_from_cache;
        Answer again = *cached;
        again.channel = channel;
        publish_answer(std::move(again), false);
        return;
    }
    if (in_flight_.count(key)) return;  // a retry of a request still being computed: answered once, when done
    if (!req.reply_channel.empty() && !usable) {
        publish_error(req.request_id, req.client_id, channel, FCGMSG_GRASP_RESPONSE_T_BAD_REQUEST,
                      own ? "reply_channel must not be one of the daemon's own channels"
                          : "reply_channel is longer than LCM's limit of 63 characters",
                      true);
        return;
    }
    if (stopping_.load()) {
        publish_error(req.request_id, req.client_id, channel, FCGMSG_GRASP_RESPONSE_T_SHUTTING_DOWN,
                      "the daemon is shutting down", false);
        return;
    }
    Job job{std::move(req), channel};
    if (!pool_->try_push(std::move(job))) {
        publish_error(key.second, key.first, channel, FCGMSG_GRASP_RESPONSE_T_BUSY,
                      "the queue is full (" + std::to_string(pool_->capacity()) + " waiting): try again later",
                      false);
        return;
    }
    in_flight_.insert(key);
}

void Service::drain_answers() {
    for (Answer &a : pool_->take_answers()) {
        in_flight_.erase({a.client_id, a.request_id});
        publish_answer(std::move(a), true);
    }
}

void Service::publish_status() {
    fcgmsg_daemon_status_t s{};
    const std::string version = fcg_version_string();
    s.utime = now_utime();
    s.daemon_id = const_cast<char *>(daemon_id_.c_str());
    s.version = const_cast<char *>(version.c_str());
    s.uptime_s = std::chrono::duration<double>(Clock::now() - started_).count();
    s.queue_depth = static_cast<int32_t>(pool_->queued());
    s.queue_capacity = static_cast<int32_t>(pool_->capacity());
    s.workers = pool_->workers();
    s.busy_workers = pool_->running();
    s.requests_received = counters_.requests_received;
    s.answered_ok = counters_.answered_ok;
    s.answered_error = counters_.answered_error;
    s.answered_from_cache = counters_.answered_from_cache;
    s.malformed_requests = counters_.malformed_requests;
    s.dropped_undecodable = counters_.dropped_undecodable;
    s.mesh_cache_entries = static_cast<int32_t>(meshes_.size());
    s.mesh_cache_capacity = static_cast<int32_t>(meshes_.capacity());
    fcgmsg_daemon_status_t_publish(lcm_, config_.status_channel().c_str(), &s);
}

bool Service::run() {
    log(LogLevel::kInfo, "%s serving %s with %d workers", daemon_id_.c_str(), config_.request_channel().c_str(),
        config_.workers);
    const int lcm_fd = lcm_get_fileno(lcm_);
    auto next_status = Clock::now();
    Clock::time_point deadline{};
    bool draining = false;
    for (;;) {
        const auto now = Clock::now();
        if (now >= next_status) {
            publish_status();
            next_status = now + seconds(config_.heartbeat_s);
        }
        if (stopping_.load() && !draining) {
            draining = true;
            deadline = now + seconds(config_.shutdown_grace_s);
            pool_->stop();
            const auto queued = pool_->take_queued();
            log(LogLevel::kInfo, "stopping: %zu queued requests answered SHUTTING_DOWN, %d running",
                queued.size(), pool_->running());
            for (const Job &j : queued) {
                in_flight_.erase({j.request.client_id, j.request.request_id});
                publish_error(j.request.request_id, j.request.client_id, j.channel,
                              FCGMSG_GRASP_RESPONSE_T_SHUTTING_DOWN, "the daemon is shutting down", false);
            }
        }
        if (draining) {
            drain_answers();
            if (pool_->running() == 0) {
                drain_answers();
                publish_status();
                log(LogLevel::kInfo, "stopped");
                return true;
            }
            if (now >= deadline && !cut_searches_.load()) {
                // Grace is over: running searches stop where they are and
                // are answered with what they found (complete = false); they
                // notice within 0.05 s plus one face set, then rank, build
                // and verify their grasps. Whatever is not done 0.8 s later
                // (a mesh still loading, a long verification) is abandoned,
                // within the documented bound of grace + 1 s.
                cut_searches_.store(true);
                deadline = now + std::chrono::milliseconds(800);
                log(LogLevel::kInfo, "grace period over: cutting %d running requests short", pool_->running());
            } else if (now >= deadline) {
                publish_status();
                log(LogLevel::kWarn, "stopped with %d requests still running (unanswered)", pool_->running());
                return false;
            }
        }
        auto until = draining ? std::min(next_status, deadline) : next_status;
        const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(until - now).count() + 1;
        pollfd fds[3] = {{lcm_fd, POLLIN, 0}, {pool_->event_fd(), POLLIN, 0}, {stop_fd_, POLLIN, 0}};
        const int r = poll(fds, 3, static_cast<int>(std::max<long long>(wait_ms, 0)));
        if (r < 0 && errno != EINTR) {
            log(LogLevel::kError, "poll: %s", std::strerror(errno));
            request_stop();
            continue;
        }
        if (r <= 0) continue;
        if (fds[0].revents & POLLIN) lcm_handle(lcm_);
        if (fds[1].revents & POLLIN) drain_answers();
        if (fds[2].revents & POLLIN) {
            uint64_t n;
            if (read(stop_fd_, &n, sizeof n) < 0) {
                // already reset
            }
        }
    }
}

}  // namespace fcgd
