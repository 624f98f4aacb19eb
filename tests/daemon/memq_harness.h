// An fcgd Service on memq:// in this process, and a client on the same LCM
// handle: requests go in, decoded responses and heartbeats come out.
#pragma once

#include <lcm/lcm.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "fcgmsg_daemon_status_t.h"
#include "fcgmsg_grasp_request_t.h"
#include "fcgmsg_grasp_response_t.h"
#include "grasp_response_decode.h"
#include "service.h"
#include "shapes.h"

namespace fcgd::test {

// A response, decoded with the clients' bounds-checked decoder, with its raw
// bytes. A message that does not decode keeps the defaults and says why.
struct Reply {
    std::string channel;
    std::vector<uint8_t> bytes;
    std::string decode_error;  // empty when it decoded
    int64_t request_id = 0;
    int32_t status = -1;
    std::string client_id, status_message, no_grasp_reason;
    int32_t num_faces = 0;
    double mesh_time_s = 0;
    int64_t face_sets_examined = 0;
    bool search_complete = false;
    std::vector<fcgmsg_grasp_t> grasps;
    std::vector<std::string> warnings;
};

// An inline mesh request (the arrays of shape m), or a path request when
// m is null. Fields not given keep the request defaults: mu 0.5, margin -1.
class RequestBuilder {
public:
    explicit RequestBuilder(int64_t id, const std::string &client = "test");
    RequestBuilder &mesh(const fcg::shapes::Mesh &m);
    RequestBuilder &path(const std::string &p);
    fcgmsg_grasp_request_t msg{};
    std::string client_id, reply_channel, mesh_path;
    std::vector<double> vertices;     // flat
    std::vector<int32_t> triangles;   // flat
    std::vector<uint8_t> encode();

private:
    std::vector<double *> vrows_;
    std::vector<int32_t *> trows_;
};

class MemqDaemon {
public:
    explicit MemqDaemon(fcgd::Config config = default_config());
    ~MemqDaemon();  // stops the service if still running, joins
    static fcgd::Config default_config();

    void send(RequestBuilder &r) { publish(r.encode()); }
    void publish(const std::vector<uint8_t> &bytes, const std::string &channel = "FCG_GRASP_REQUEST");
    // Waits (bounded, generous) until n replies have arrived on any channel; returns them all so far.
    std::vector<Reply> wait_replies(std::size_t n);
    Reply request(RequestBuilder &r);  // send and wait for the reply with its id
    // The first heartbeat for which pred holds (or the last one, after a
    // generous bound). Its strings live as long as this object.
    fcgmsg_daemon_status_t wait_status(const std::function<bool(const fcgmsg_daemon_status_t &)> &pred);
    // request_stop() and the run()'s return value.
    bool stop();
    void listen(const std::string &channel);  // also collect replies there

    fcgd::Service &service() { return *service_; }

private:
    static void on_reply(const lcm_recv_buf_t *rbuf, const char *channel, void *self);
    static void on_status(const lcm_recv_buf_t *rbuf, const char *channel, void *self);
    lcm_t *lcm_;
    std::unique_ptr<fcgd::Service> service_;
    std::thread thread_;
    bool stopped_ = false, clean_ = true;
    std::mutex mu_;
    std::condition_variable cv_;
    std::vector<Reply> replies_;
    std::vector<fcgmsg_daemon_status_t> statuses_;
};

}  // namespace fcgd::test
