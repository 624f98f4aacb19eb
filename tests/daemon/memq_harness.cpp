#include "memq_harness.h"

#include <gtest/gtest.h>

namespace fcgd::test {

RequestBuilder::RequestBuilder(int64_t id, const std::string &client) : client_id(client) {
    msg.request_id = id;
    msg.mu = 0.5;
    msg.edge_margin = -1;
}

RequestBuilder &RequestBuilder::mesh(const fcg::shapes::Mesh &m) {
    for (const auto &p : m.vertices) vertices.insert(vertices.end(), p.begin(), p.end());
    for (const auto &t : m.triangles)
        for (uint32_t i : t) triangles.push_back(static_cast<int32_t>(i));
    return *this;
}

RequestBuilder &RequestBuilder::path(const std::string &p) {
    mesh_path = p;
    return *this;
}

std::vector<uint8_t> RequestBuilder::encode() {
    msg.client_id = const_cast<char *>(client_id.c_str());
    msg.reply_channel = const_cast<char *>(reply_channel.c_str());
    msg.mesh_path = const_cast<char *>(mesh_path.c_str());
    vrows_.clear();
    trows_.clear();
    for (std::size_t i = 0; i + 3 <= vertices.size(); i += 3) vrows_.push_back(&vertices[i]);
    for (std::size_t i = 0; i + 3 <= triangles.size(); i += 3) trows_.push_back(&triangles[i]);
    msg.num_vertices = static_cast<int32_t>(vrows_.size());
    msg.vertices = vrows_.data();
    msg.num_triangles = static_cast<int32_t>(trows_.size());
    msg.triangles = trows_.data();
    std::vector<uint8_t> out(static_cast<std::size_t>(fcgmsg_grasp_request_t_encoded_size(&msg)));
    fcgmsg_grasp_request_t_encode(out.data(), 0, static_cast<int>(out.size()), &msg);
    return out;
}

fcgd::Config MemqDaemon::default_config() {
    fcgd::Config c;
    c.workers = 2;
    c.queue = 16;
    c.cache = 4;
    c.heartbeat_s = 0.05;
    c.shutdown_grace_s = 30;
    c.loader = FCGD_LOADER;
    c.log_level = fcgd::LogLevel::kError;
    c.daemon_id = "memq-test";
    return c;
}

MemqDaemon::MemqDaemon(fcgd::Config config) {
    lcm_ = lcm_create("memq://");
    EXPECT_NE(lcm_, nullptr);
    lcm_subscribe(lcm_, config.response_channel().c_str(), &MemqDaemon::on_reply, this);
    lcm_subscribe(lcm_, config.status_channel().c_str(), &MemqDaemon::on_status, this);
    service_ = std::make_unique<fcgd::Service>(config, lcm_, config.loader);
    thread_ = std::thread([this] { clean_ = service_->run(); });
}

MemqDaemon::~MemqDaemon() {
    if (!stopped_) stop();
    service_.reset();
    for (auto &s : statuses_) fcgmsg_daemon_status_t_decode_cleanup(&s);
    lcm_destroy(lcm_);
}

bool MemqDaemon::stop() {
    service_->request_stop();
    thread_.join();
    stopped_ = true;
    // memq delivers on lcm_handle(): what the service published last is
    // handed to this client's subscriptions here.
    while (lcm_handle_timeout(lcm_, 0) > 0) {
    }
    return clean_;
}

void MemqDaemon::listen(const std::string &channel) {
    lcm_subscribe(lcm_, channel.c_str(), &MemqDaemon::on_reply, this);
}

void MemqDaemon::publish(const std::vector<uint8_t> &bytes, const std::string &channel) {
    lcm_publish(lcm_, channel.c_str(), bytes.data(), static_cast<unsigned>(bytes.size()));
}

void MemqDaemon::on_reply(const lcm_recv_buf_t *rbuf, const char *channel, void *self) {
    auto *d = static_cast<MemqDaemon *>(self);
    Reply r;
    r.channel = channel;
    const auto *p = static_cast<const uint8_t *>(rbuf->data);
    r.bytes.assign(p, p + rbuf->data_size);
    fcgmsg::GraspResponse m;
    const fcgmsg::GraspResponseDecode dec = fcgmsg::decode_grasp_response(rbuf->data, rbuf->data_size, &m);
    if (dec.ok) {
        r.request_id = m.request_id;
        r.status = m.status;
        r.client_id = m.client_id;
        r.status_message = m.status_message;
        r.no_grasp_reason = m.no_grasp_reason;
        r.num_faces = m.num_faces;
        r.mesh_time_s = m.mesh_time_s;
        r.face_sets_examined = m.face_sets_examined;
        r.search_complete = m.search_complete;
        r.grasps = std::move(m.grasps);
        r.warnings = std::move(m.warnings);
    } else {
        r.decode_error = dec.error;
    }
    std::lock_guard<std::mutex> lock(d->mu_);
    d->replies_.push_back(std::move(r));
    d->cv_.notify_all();
}

void MemqDaemon::on_status(const lcm_recv_buf_t *rbuf, const char *, void *self) {
    auto *d = static_cast<MemqDaemon *>(self);
    fcgmsg_daemon_status_t s;
    if (fcgmsg_daemon_status_t_decode(rbuf->data, 0, static_cast<int>(rbuf->data_size), &s) < 0) return;
    std::lock_guard<std::mutex> lock(d->mu_);
    d->statuses_.push_back(s);
    d->cv_.notify_all();
}

std::vector<Reply> MemqDaemon::wait_replies(std::size_t n) {
    std::unique_lock<std::mutex> lock(mu_);
    // The bound only turns a hang into a failure; nothing depends on its length.
    cv_.wait_for(lock, std::chrono::seconds(120), [&] { return replies_.size() >= n; });
    return replies_;
}

Reply MemqDaemon::request(RequestBuilder &r) {
    const std::size_t before = [&] {
        std::lock_guard<std::mutex> lock(mu_);
        return replies_.size();
    }();
    send(r);
    std::unique_lock<std::mutex> lock(mu_);
    const int64_t id = r.msg.request_id;
    Reply found;
    cv_.wait_for(lock, std::chrono::seconds(120), [&] {
        for (std::size_t i = before; i < replies_.size(); ++i)
            if (replies_[i].request_id == id) {
                found = replies_[i];
                return true;
            }
        return false;
    });
    return found;
}

fcgmsg_daemon_status_t MemqDaemon::wait_status(const std::function<bool(const fcgmsg_daemon_status_t &)> &pred) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, std::chrono::seconds(120), [&] { return !statuses_.empty() && pred(statuses_.back()); });
    return statuses_.empty() ? fcgmsg_daemon_status_t{} : statuses_.back();
}

}  // namespace fcgd::test
