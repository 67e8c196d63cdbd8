// First touch of fresh memory on a second core. Writing a page for the first time costs a page
// fault in which the kernel clears it, and on the virtual machines lambert is measured on that
// is the largest part of filling a large mesh (docs/performance.md#preparation). PagesAhead
// populates ranges that the caller is about to fill from their start (MADV_POPULATE_WRITE),
// on a thread of its own, from their end backwards in 2 MiB steps: the two meet somewhere in
// the middle, and the clearing is shared by two cores. The contents are not read or written (a
// page the caller wrote first is left as it is); where the kernel lacks MADV_POPULATE_WRITE
// (Linux < 5.14) the pages come at first touch as before.
#pragma once

#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace lambert {

class PagesAhead {
public:
    struct Range {
        const void* data;  // the memory is not accessed through it
        std::size_t bytes;
    };
    // Ranges below kMinBytes in all are not worth a thread: nothing is started.
    static constexpr std::size_t kMinBytes = std::size_t(8) << 20;

    PagesAhead() = default;
    explicit PagesAhead(std::vector<Range> ranges);
    // Stops after the step in progress and joins.
    ~PagesAhead();
    PagesAhead(const PagesAhead&) = delete;
    PagesAhead& operator=(const PagesAhead&) = delete;

private:
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

}  // namespace lambert
