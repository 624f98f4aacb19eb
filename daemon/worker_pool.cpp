#include "worker_pool.h"

#include <sys/eventfd.h>
#include <unistd.h>

#include <stdexcept>

namespace fcgd {

WorkerPool::WorkerPool(int workers, std::size_t capacity, Work work) : capacity_(capacity), work_(std::move(work)) {
    event_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    if (event_fd_ < 0) throw std::runtime_error("eventfd failed");
    for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { loop(); });
}

WorkerPool::~WorkerPool() {
    stop();
    for (auto &t : threads_) t.join();
    close(event_fd_);
}

bool WorkerPool::try_push(Job job) {
    {
        std::lock_guard<std::mutex> lock(mu_);
        // A job waits only when every worker is busy: capacity counts waiting jobs.
        if (stopping_ || queue_.size() + static_cast<std::size_t>(running_) >= capacity_ + threads_.size())
            return false;
        queue_.push_back(std::move(job));
    }
    cv_.notify_one();
    return true;
}

std::vector<Job> WorkerPool::take_queued() {
    std::lock_guard<std::mutex> lock(mu_);
    std::vector<Job> out(std::make_move_iterator(queue_.begin()), std::make_move_iterator(queue_.end()));
    queue_.clear();
    return out;
}

std::vector<Answer> WorkerPool::take_answers() {
    uint64_t n;
    if (read(event_fd_, &n, sizeof n) < 0) {
        // EAGAIN: nothing signalled since the last call
    }
    std::lock_guard<std::mutex> lock(mu_);
    std::vector<Answer> out;
    out.swap(answers_);
    return out;
}

void WorkerPool::stop() {
    {
        std::lock_guard<std::mutex> lock(mu_);
        stopping_ = true;
    }
    cv_.notify_all();
}

std::size_t WorkerPool::queued() const {
    std::lock_guard<std::mutex> lock(mu_);
    return queue_.size();
}

int WorkerPool::running() const {
    std::lock_guard<std::mutex> lock(mu_);
    return running_;
}

void WorkerPool::loop() {
    for (;;) {
        Job job;
        {
            std::unique_lock<std::mutex> lock(mu_);
            cv_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
            if (stopping_) return;  // queued jobs are answered by the LCM thread
            job = std::move(queue_.front());
            queue_.pop_front();
            ++running_;
        }
        Answer a = work_(job);
        {
            std::lock_guard<std::mutex> lock(mu_);
            answers_.push_back(std::move(a));
            --running_;
        }
        const uint64_t one = 1;
        if (write(event_fd_, &one, sizeof one) < 0) {
            // the counter cannot overflow in practice; the LCM thread polls anyway
        }
    }
}

}  // namespace fcgd
