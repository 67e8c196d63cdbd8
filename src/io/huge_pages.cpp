#include "io/huge_pages.hpp"

#include <cstdint>

#include <sys/mman.h>

namespace lambert {

void advise_huge_pages(void* data, std::size_t bytes) {
    if (!data || bytes < kHugePageAdviceBytes) return;
    constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1), last = (begin + bytes) & ~(kHuge - 1);
    if (last > first) (void)::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

}  // namespace lambert
