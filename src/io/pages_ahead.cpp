#include "io/pages_ahead.hpp"

#include <algorithm>
#include <cstdint>
#include <system_error>
#include <utility>

#include <sys/mman.h>
#include <unistd.h>

namespace lambert {
PagesAhead::PagesAhead(std::vector<Range> ranges) {
#ifdef MADV_POPULATE_WRITE
    std::size_t total = 0;
    for (const Range& r : ranges)
        if (r.data) total += r.bytes;
    if (total < kMinBytes) return;
    // Each range as [begin, end) of whole pages; one 2 MiB step of each in turn, from the ends (the
    // caller fills them side by side, e.g. a mesh's positions, normals and indices).
    const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    std::vector<std::pair<std::uintptr_t, std::uintptr_t>> spans;
    for (const Range& r : ranges) {
        if (!r.data) continue;
        const auto at = reinterpret_cast<std::uintptr_t>(r.data);
        const std::uintptr_t begin = (at + page - 1) & ~(page - 1), end = (at + r.bytes) & ~(page - 1);
        if (end > begin) spans.emplace_back(begin, end);
    }
    // Only a hint: where no thread can be started (a process limit), the pages come at first touch.
    try {
        thread_ = std::thread([this, spans = std::move(spans)]() mutable {
            constexpr std::uintptr_t kStep = std::uintptr_t(2) << 20;
            for (bool more = true; more && !stop_.load(std::memory_order_relaxed);) {
                more = false;
                for (auto& [begin, end] : spans) {
                    if (end <= begin) continue;
                    // The step starts on a 2 MiB boundary: one huge page per step where there are huge pages.
                    const std::uintptr_t from = end - begin > kStep ? std::max(begin, (end - 1) & ~(kStep - 1)) : begin;
                    if (::madvise(reinterpret_cast<void*>(from), end - from, MADV_POPULATE_WRITE) != 0) return;  // EINVAL: not supported
                    end = from;
                    more = more || end > begin;
                }
            }
        });
    } catch (const std::system_error&) {
    }
#else
    (void)ranges;
#endif
}

PagesAhead::~PagesAhead() {
    stop_.store(true, std::memory_order_relaxed);
    if (thread_.joinable()) thread_.join();
}

}  // namespace lambert
