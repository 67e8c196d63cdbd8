#include "image/png_queue.hpp"

#include <stdexcept>

#include "image/image_write.hpp"

namespace lambert {

PngQueue::PngQueue(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity), worker_([this] { work(); }) {}

PngQueue::~PngQueue() {
    {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return jobs_.empty() && !busy_; });
        stop_ = true;
    }
    changed_.notify_all();
    worker_.join();
}

void PngQueue::rethrow_locked() {
    if (error_) {
        std::exception_ptr e = error_;
        error_ = nullptr;
        std::rethrow_exception(e);
    }
}

void PngQueue::push(const FramePixels& image, std::filesystem::path path, const OutputSpec& spec) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return jobs_.size() < capacity_ || error_; });
    rethrow_locked();
    jobs_.push_back({image, std::move(path), spec});
    changed_.notify_all();
}

void PngQueue::wait_completed(uint64_t count) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return completed_ >= count || error_; });
    rethrow_locked();
}

void PngQueue::drain() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return (jobs_.empty() && !busy_) || error_; });
    rethrow_locked();
}

void PngQueue::work() {
    for (;;) {
        Job job;
        {
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [&] { return !jobs_.empty() || stop_; });
            if (jobs_.empty()) return;  // stop_ and nothing left
            job = std::move(jobs_.front());
            jobs_.pop_front();
            busy_ = true;
        }
        std::exception_ptr failure;
        try {
            write_image(job.path, job.image, job.spec);
        } catch (...) {
            failure = std::current_exception();
        }
        {
            std::lock_guard lock(mutex_);
            busy_ = false;
            ++completed_;
            if (failure && !error_) error_ = failure;
            if (failure) jobs_.clear();  // later frames are not written after a failure
        }
        changed_.notify_all();
    }
}

}  // namespace lambert
