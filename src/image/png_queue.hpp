// PngQueue: image encoding (PNG or OpenEXR, image/image_write.hpp) on a worker thread, so that a capture loop can render frame k+1 while
// frame k is compressed. The queue holds at most `capacity` jobs: push() blocks when it is full,
// which bounds memory to the caller's images. Jobs are encoded in order.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "image/image.hpp"
#include "image/output_format.hpp"

namespace lambert {

class PngQueue {
public:
    explicit PngQueue(std::size_t capacity);
    ~PngQueue();  // drains the queue, then joins the worker
    PngQueue(const PngQueue&) = delete;
    PngQueue& operator=(const PngQueue&) = delete;

    // Queues `image` for writing to `path` with write_image as `spec` says. The pixels must stay
    // valid and unchanged until the job has completed (see wait_completed). Rethrows, on the
    // caller's thread, the first error of an earlier job; after an error, queued jobs are dropped.
    void push(const FramePixels& image, std::filesystem::path path, const OutputSpec& spec = {});
    // Waits until at least `count` jobs (counted from the first push) have completed; rethrows
    // the first error.
    void wait_completed(uint64_t count);
    // Waits until every queued job has completed; rethrows the first error.
    void drain();

private:
    struct Job {
        FramePixels image;
        std::filesystem::path path;
        OutputSpec spec;
    };
    void work();
    void rethrow_locked();

    const std::size_t capacity_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Job> jobs_;
    bool busy_ = false;
    bool stop_ = false;
    uint64_t completed_ = 0;
    std::exception_ptr error_;
    std::thread worker_;
};

}  // namespace lambert
