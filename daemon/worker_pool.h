// The planning threads: a bounded queue of requests in, finished answers out.
// The LCM thread is told of finished answers through an eventfd it polls
// together with the LCM file descriptor.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "request.h"

namespace fcgd {

struct Job {
    Request request;
    std::string channel;  // where the answer goes
};

struct Answer {
    std::string client_id;
    int64_t request_id = 0;
    std::string channel;
    int32_t status = 0;
    std::vector<uint8_t> bytes;  // an encoded grasp_response_t
};

class WorkerPool {
public:
    using Work = std::function<Answer(const Job &)>;
    WorkerPool(int workers, std::size_t capacity, Work work);
    ~WorkerPool();  // stops and joins: waits for running jobs
    WorkerPool(const WorkerPool &) = delete;
    WorkerPool &operator=(const WorkerPool &) = delete;

    bool try_push(Job job);             // false when the queue is full
    std::vector<Job> take_queued();     // jobs not yet started (shutdown)
    std::vector<Answer> take_answers(); // finished; resets the eventfd
    void stop();                        // workers exit after their current job
    int event_fd() const { return event_fd_; }
    std::size_t queued() const;
    int running() const;
    int workers() const { return static_cast<int>(threads_.size()); }
    std::size_t capacity() const { return capacity_; }

private:
    void loop();
    const std::size_t capacity_;
    const Work work_;
    int event_fd_ = -1;
    mutable std::mutex mu_;
    std::condition_variable cv_;
    std::deque<Job> queue_;
    std::vector<Answer> answers_;
    int running_ = 0;
    bool stopping_ = false;
    std::vector<std::thread> threads_;
};

}  // namespace fcgd
